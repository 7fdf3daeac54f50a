// What the build makes of a validated program besides its stages: the stripped stages
// (validated again), the reflection and the Vulkan SPIR-V (build/program_outputs.cpp), and
// the files written for all of it (build/write_outputs.cpp), and the names of those files,
// planned here once for the writer and for `shadekit build --list-outputs`.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "build/package_build.h"

namespace sk {

OutputOptions merged_outputs(const OutputOptions& manifest, const OutputOptions& cli);

// Whether a program on target t gets OpenGL SPIR-V (with --spirv) / Vulkan SPIR-V (o.vulkan).
bool writes_spirv(const Target& t, bool spirv);
bool writes_vulkan_spirv(const Target& t, const OutputOptions& o);

// The files `shadekit build` writes, named in one place. write_package writes exactly the
// ones planned (and fails when what a build made does not fill the plan: an internal error),
// and `shadekit build --list-outputs` prints them, so the two cannot disagree.
enum class OutputKind { Stage, LineMap, Spirv, VulkanSpirv, StageDepfile, Reflection, Header, ProgramDepfile };

struct PlannedOutput {
  OutputKind kind;
  std::filesystem::path path;  // under the output folder as given (absolute_output makes it absolute)
  std::size_t stage = 0;       // the per-stage kinds: index in kPlannedStages
};

// The stages of every program, in the order the build makes and writes them.
inline constexpr Stage kPlannedStages[] = {Stage::Vertex, Stage::Fragment};

struct OutputPlan {
  bool spirv = false;     // OpenGL SPIR-V asked for (--spirv or the manifest's spirv)
  OutputOptions outputs;  // merged_outputs() of the manifest's and the command's
  bool depfile = false;   // --depfile
};

// One program on one target, in write order: per stage DIR/<target>/<program>.<stage>, its
// .map.json, .spv, .vk.spv and .d; then DIR/<target>/<program>.reflect.json.
std::vector<PlannedOutput> target_outputs(const std::filesystem::path& out_dir, const std::string& program,
                                          const Target& t, const OutputPlan& plan);
std::filesystem::path header_output(const std::filesystem::path& out_dir, const std::string& program);
std::filesystem::path program_depfile_output(const std::filesystem::path& out_dir, const std::string& program);
// Every file of one program: target_outputs() for each target (one given twice counted
// once), then the header (header), then DIR/<program>.d (depfile).
std::vector<PlannedOutput> planned_program_outputs(const std::filesystem::path& out_dir, const std::string& program,
                                                   const std::vector<Target>& targets, const OutputPlan& plan);
// A planned path as depfiles and --list-outputs name it: absolute, lexically normal.
std::filesystem::path absolute_output(const std::filesystem::path& p);

// For a program that both validators accepted: strips (then validates the stripped stages
// with glslang and Mesa, and takes their SPIR-V), reflects, makes Vulkan SPIR-V, as `o` asks.
void finish_program(ProgramBuild& pb, const OutputOptions& o, const Defines& defines, bool spirv,
                    MesaValidator* mesa, std::vector<Diagnostic>* diags);

struct StageSize {
  std::string program, target, stage;
  std::size_t full_bytes = 0, full_lines = 0, bytes = 0, lines = 0;
};
// Bytes and lines of every stage written, and of its unstripped form.
std::vector<StageSize> stage_sizes(const PackageBuild& b);

}  // namespace sk
