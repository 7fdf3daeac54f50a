// shadekit build --scene: scene.toml -> one specialized program per distinct material, per
// target: generated, validated (glslang, Mesa when given, SPIR-V for core targets), reflected,
// timed next to the uber-program, and written atomically with scene-manifest.json,
// scene-report.md and the figures cache. Nothing is written on error.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "build/package_build.h"
#include "render/shading_state.h"
#include "scene/plan.h"
#include "scene/scene.h"

namespace sk {

struct UniformInfo {
  std::string name, type;  // from glslang reflection
};

struct ProgramFigures {
  std::size_t flat_bytes = 0;  // vertex + fragment flattened sizes
  std::size_t uniforms = 0;    // active uniforms
  long spirv_instructions = -1;  // both stages; -1 when no core target
  long nir_instructions = -1;    // both stages, Mesa's NIR (ST_DEBUG=nir); -1 when not counted
  double ns_per_pixel = -1;      // sphere draw; -1 when not measured
};

struct SceneProgramBuild {
  std::size_t plan_index = 0;
  ProgramBuild build;                // stages, checks, SPIR-V for this target
  std::vector<UniformInfo> uniforms; // active, sorted by name
  std::vector<UniformInfo> varyings, uber_varyings;  // read by the fragment stage, sorted by name
  ProgramFigures fig, uber;          // this program, the uber-program for the same material
};

struct SceneBuildOptions {
  std::filesystem::path root;   // the package root (glsl/, tests/functions/)
  std::filesystem::path out;    // DIR: the cache lives in DIR/.shadekit-cache/
  bool bake_constants = false;
  bool measure_programs = true; // time specialized and uber programs (report)
  MesaValidator* mesa = nullptr;  // made with MesaOptions::count_nir for the NIR counts
  CostMeasure cost = CostMeasure::Auto;  // how formulations' costs are measured
  std::filesystem::path shadekit;        // the CLI callgrind runs; empty: no callgrind
  std::uint64_t seed = 7;
  int figure_size = 128;
};

struct SceneBuild {
  Scene scene;
  ScenePlan plan;
  std::vector<SceneProgramBuild> programs;  // plan order x target order
  std::vector<Diagnostic> diags;
  std::string cache_json;                   // the figures cache to write
  std::size_t cache_hits = 0, cache_misses = 0;
  bool ok() const { return !has_errors(diags); }
};

// Loads the scene (InputError becomes a diagnostic), chooses, plans, builds. Writes nothing.
SceneBuild build_scene(const std::filesystem::path& scene_file, const SceneBuildOptions& o);

// Writes every output atomically (nothing when the build has errors).
bool write_scene(const SceneBuild& b, const std::filesystem::path& out, std::string* err);

// The scene's lights (w = 0 directional, 1 point; a little ambient) and a camera 3.2 units from
// a unit sphere at the origin: the state the program timings and render tests draw with.
ShadingState scene_state(const Scene& scene);

// Sets the material's parameter uniforms (mid-range values) and, for the uber-program, the
// selectors, on `s` - only those in `active`.
void set_material_uniforms(const SceneMaterial& m, const std::vector<UniformInfo>& active, ShadingState* s);

// SPIR-V instructions in a module (header skipped).
long spirv_instruction_count(const std::vector<std::uint32_t>& words);

// The active uniforms of a linked program with their GLSL types (glslang reflection).
std::vector<UniformInfo> reflect_uniforms(const Target& t, const std::vector<Variant>& stages);

// The varyings a fragment stage reads (glslang reflection of the stage alone), built-ins left out.
std::vector<UniformInfo> reflect_varyings(const Target& t, const Variant& fragment);

}  // namespace sk
