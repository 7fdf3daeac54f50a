// What the build makes of a validated program besides its stages: the stripped stages
// (validated again), the reflection and the Vulkan SPIR-V (build/program_outputs.cpp), and
// the files written for all of it (build/write_outputs.cpp).
#pragma once
#include <vector>

#include "build/package_build.h"

namespace sk {

OutputOptions merged_outputs(const OutputOptions& manifest, const OutputOptions& cli);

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
