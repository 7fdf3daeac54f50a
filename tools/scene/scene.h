// scene.toml (docs/scenes.md): the lights, the materials (models, parameter values or ranges,
// an optional error budget), the targets and per-pixel or per-vertex shading of one scene.
// Parsed with toml++; every error names scene.toml:LINE:COL.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"

namespace sk {

struct SceneLight {
  bool point = false;                   // false: directional
  std::array<float, 3> position{0, 0, 1};  // eye space (directional: the direction to it)
  std::array<float, 3> color{1, 1, 1};
  int line = 0;
};

// One model parameter: a value (lo == hi) or a range.
struct ParamRange {
  std::string name;  // roughness, F0, nu, nv, shininess
  double lo = 0, hi = 0;
  bool given = false;  // false: the documented range (not a constant)
  int line = 0, col = 0;
  bool fixed() const { return lo == hi; }
};

struct SceneMaterial {
  std::string name;
  std::string diffuse = "lambert", specular = "none";  // scene names (docs/scenes.md)
  std::vector<ParamRange> params;  // the models' parameters, in a fixed order
  std::optional<double> max_rel_error;
  int line = 0, budget_line = 0, budget_col = 0;
  const ParamRange* param(const std::string& n) const;
};

struct Scene {
  std::filesystem::path path;
  std::string display;  // as diagnostics show it
  std::vector<SceneLight> lights;
  std::vector<SceneMaterial> materials;
  std::vector<Target> targets;
  bool per_vertex = false;  // shading = "per_vertex" (Gouraud) | "per_pixel"
};

// Model tables: scene name -> the SK_DIFFUSE_* / SK_SPECULAR_* macro, the parameters.
struct ModelInfo {
  const char* name;
  const char* macro;
  const char* module;  // "shadekit/oren_nayar.glsl" ("" for none)
  std::vector<const char*> params;
};
const std::vector<ModelInfo>& diffuse_models();
const std::vector<ModelInfo>& specular_models();
const ModelInfo* find_model(const std::vector<ModelInfo>& table, const std::string& name);

// The documented range of a parameter (docs/models): roughness, F0 [0, 1]; nu, nv [0, 10000];
// shininess [0, 128].
std::pair<double, double> documented_range(const std::string& param);
// The uniform a parameter becomes (shininess: the material's, "" here).
std::string param_uniform(const std::string& param);

// The bytes of a file ("" when unreadable).
std::string slurp(const std::filesystem::path& p);

// Throws InputError (FILE:LINE:COL) on any problem.
Scene load_scene(const std::filesystem::path& path);

}  // namespace sk
