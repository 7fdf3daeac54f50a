// The main job: every program of the manifest x every target -> resolved, generated,
// validated (glslang, then Mesa), and written atomically with line maps and depfiles.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "generate/variant.h"
#include "manifest/manifest.h"
#include "reflect/reflection.h"
#include "validate/check.h"

namespace sk {

class MesaValidator;
struct MesaOutcome;

struct BuildOptions {
  std::vector<Target> targets;                      // empty: the manifest's
  Defines defines;                                  // -D, after the manifest's
  std::vector<std::filesystem::path> include_dirs;  // -I, after the manifest's
  bool spirv = false;
  OutputOptions outputs;          // or-ed with the manifest's [build] settings
  MesaValidator* mesa = nullptr;  // null: glslang only
  // Programs validated (and their outputs made) at once: on as many worker processes (the
  // first parallel build of a process, build/process_build.h) or threads, which share `mesa`'s
  // child. 1: one after the other, in this process. The result is the same whatever the count
  // (build/parallel_build.h).
  int jobs = 1;
};

struct ProgramBuild {
  std::string program;
  Target target;
  std::vector<Variant> stages;  // vertex, fragment (or one stage alone): what is written
  std::vector<Variant> full;    // with --strip, the stages before stripping (sizes, checks)
  Check glslang = Check::Fail;
  Check mesa = Check::Skipped;
  std::string mesa_note;  // why Mesa was skipped
  std::vector<std::vector<std::uint32_t>> spirv;
  std::vector<std::vector<std::uint32_t>> vulkan_spirv;  // per stage, Vulkan 1.0
  std::optional<ProgramReflection> reflection;
  std::vector<long> nir_instructions;  // per stage, when Mesa counted them (MesaOptions::count_nir)
  std::string mesa_renderer;  // the Mesa context that validated it last; empty if none
  double milliseconds = 0;
};

struct PackageBuild {
  std::string manifest;  // display path, named in headers
  OutputOptions outputs;  // what write_package writes besides the stages
  std::vector<ProgramBuild> programs;
  std::vector<Diagnostic> diags;
  // The Mesa context of the last program (in the order above) that Mesa compiled: what the
  // validator's renderer() says after a build on one thread.
  std::string mesa_renderer;
  int jobs = 1;  // BuildOptions::jobs: write_package's threads
  bool ok() const { return !has_errors(diags); }
};

PackageBuild build_package(const Manifest& m, const BuildOptions& opts);

// The stages of pb as the validators take them (text_plain, map, the entry file as label).
std::vector<StageText> stage_texts(const ProgramBuild& pb);

// Validates one program's two stages with glslang and (when given) Mesa; appends
// diagnostics, including one for any disagreement between the two.
void validate_program(ProgramBuild& pb, bool spirv, MesaValidator* mesa,
                      std::vector<Diagnostic>* diags);

// The glslang half of validate_program alone.
void glslang_validate_program(ProgramBuild& pb, bool spirv, std::vector<Diagnostic>* diags);

// The Mesa half of validate_program alone (after glslang passed).
void mesa_validate_program(ProgramBuild& pb, MesaValidator* mesa, std::vector<Diagnostic>* diags);

// What mesa_validate_program does with Mesa's answer (asked with MesaValidator::submit).
void apply_mesa_outcome(ProgramBuild& pb, MesaOutcome mo, std::vector<Diagnostic>* diags);

// Writes DIR/<target>/<program>.<stage>, .<stage>.map.json, (.spv, .vk.spv, .d), the
// reflection DIR/<target>/<program>.reflect.json, the header DIR/include/<program>.h and,
// with depfile, DIR/<program>.d naming every output of the program. Nothing is written when
// the build has errors. Returns false with *err on an I/O failure.
bool write_package(const PackageBuild& b, const std::filesystem::path& out_dir, bool depfile,
                   std::string* err);

}  // namespace sk
