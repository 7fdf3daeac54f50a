// What `shadekit render` draws, as given on the command line or in a TOML file (--config):
// light, material, named uniforms, mesh, size, background, samples, target. Every field is
// optional; the command line wins over the file. Errors throw InputError: FILE:LINE:COL for
// the file, the option's name for the command line.
//
//   mesh = "torus"            size = "256x256" (or [256, 256])   samples = 4
//   background = [0.1, 0.1, 0.12]                                target = "450"
//   [light]     position = [x, y, z, w]   ambient / diffuse / specular = [r, g, b(, a)]
//   [material]  ambient / diffuse / specular / emission = [r, g, b(, a)]   shininess = 32
//   [uniforms]  sk_roughness = 0.3   sk_diffuse_model = 1   some_vec3 = [1, 0, 0]
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/shading_state.h"

namespace sk {

// `--uniform NAME=V[,V...]` or a [uniforms] entry: values are checked against the program's
// active uniform of that name (type and arity) once it is linked.
struct UniformArg {
  std::string name;
  std::vector<double> values;
  std::string where;  // "--uniform" or "FILE:LINE:COL", for messages
};

struct RenderSettings {
  std::optional<glm::vec4> light_position, light_ambient, light_diffuse, light_specular;
  std::optional<glm::vec4> material_ambient, material_diffuse, material_specular, material_emission;
  std::optional<float> shininess;
  std::optional<std::string> mesh, target;
  std::optional<std::pair<int, int>> size;
  std::optional<glm::vec3> background;
  std::optional<int> samples;
  std::vector<UniformArg> uniforms;  // in order; a later one of the same name wins
};

// Reads a TOML file. Throws InputError with FILE:LINE:COL on a syntax error, an unknown key,
// a wrong type or a wrong number of components.
RenderSettings load_render_config(const std::filesystem::path& path);

// Fields set in `over` replace those of `base`; uniforms are appended.
void merge_settings(RenderSettings& base, const RenderSettings& over);

// Command-line values. Each throws InputError naming `option` on bad input.
// "r,g,b" or "r,g,b,a" (alpha 1 when absent); positions need all four ("x,y,z,w").
glm::vec4 parse_color_arg(const std::string& option, const std::string& text);
glm::vec4 parse_position_arg(const std::string& option, const std::string& text);
std::pair<int, int> parse_size_arg(const std::string& option, const std::string& text);
UniformArg parse_uniform_arg(const std::string& text);
// Comma-separated numbers (any count); false when a piece is not a finite number.
bool parse_numbers(const std::string& text, std::vector<double>* out);

// The preview's defaults (a warm material under a white directional light from the upper
// right), overridden by whatever `s` sets.
void apply_settings(const RenderSettings& s, ShadingState& state);

}  // namespace sk
