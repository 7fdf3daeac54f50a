// Turning file arguments into variants for preprocess/validate: stage from the file name,
// version-neutral sources generated per target, complete shaders (#version ...) taken as is.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "generate/variant.h"

namespace sk::cli {

// "vert"/"frag" from --stage, else from the name (.vert, .vert.glsl, .vs, .frag, .fs ...).
// Throws InputError when neither tells.
Stage stage_of(const std::filesystem::path& file, const std::string& stage_arg);

// A file that starts with #version is a complete shader: returns its target, else nullopt.
std::optional<Target> complete_shader_target(const std::string& text);

// A complete shader as a Variant with an identity line map.
Variant variant_from_complete(const SourceFile& f, Stage stage, const Target& t);

}  // namespace sk::cli
