#include "options.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

#include "uber.h"

namespace engine {

namespace {

// Between min_n and max_n comma-separated numbers over `v` (what is left out keeps its
// value); throws CLI::ValidationError naming the flag.
glm::vec4 parse_vec(const std::string& flag, const std::string& text, int min_n, int max_n, glm::vec4 v) {
  std::istringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == max_n) throw CLI::ValidationError(flag, "too many numbers in '" + text + "'");
    try {
      std::size_t used = 0;
      v[n++] = std::stof(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw CLI::ValidationError(flag, "'" + part + "' is not a number");
    }
  }
  if (n < min_n) throw CLI::ValidationError(flag, "expected " + std::to_string(min_n) + " numbers in '" + text + "'");
  return v;
}

// A colour "r,g,b[,a]" (alpha 1 when left out) or, with `position`, "x,y,z,w".
void add_vec4(CLI::App& app, const std::string& flag, glm::vec4& v, const std::string& help, bool position) {
  app.add_option_function<std::string>(
         flag, [&v, flag, position](const std::string& text) { v = parse_vec(flag, text, position ? 4 : 3, 4, {0, 0, 0, 1}); },
         help)
      ->type_name(position ? "X,Y,Z,W" : "R,G,B[,A]");
}

template <class Table>
std::string names_of(const Table& t) {
  std::string s;
  for (const auto& [name, value] : t) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

}  // namespace

Options parse_options(int argc, char** argv) {
  Options o;
  CLI::App app{"Draws a sphere with one of shadekit's models (the uber program) and writes a PNG"};
  app.add_option("--target", o.target, "120 (compatibility context, fixed-function state) or 450 (core, std140 blocks)")
      ->check(CLI::IsMember({"120", "450"}));
  app.add_option("--diffuse", o.diffuse, "Diffuse model: " + names_of(shadekit::uber::diffuse_model_values));
  app.add_option("--specular", o.specular, "Specular model: " + names_of(shadekit::uber::specular_model_values));
  app.add_option("--roughness", o.roughness, "Oren-Nayar / Cook-Torrance / Ward roughness (default 0.3)");
  app.add_option("--f0", o.f0, "Schlick's F0; -1: the material's specular colour (default -1)");
  app.add_option("--nu", o.nu, "Ashikhmin-Shirley exponent along the tangent (default 100)");
  app.add_option("--nv", o.nv, "Ashikhmin-Shirley exponent along the bitangent (default 100)");
  app.add_option("--shininess", o.shininess, "Phong / Blinn-Phong exponent (default 32)");
  add_vec4(app, "--light-position", o.light_position, "Light 0 in eye space (w 0: directional)", true);
  add_vec4(app, "--light-ambient", o.light_ambient, "Light 0 ambient", false);
  add_vec4(app, "--light-diffuse", o.light_diffuse, "Light 0 diffuse", false);
  add_vec4(app, "--light-specular", o.light_specular, "Light 0 specular", false);
  add_vec4(app, "--material-ambient", o.material_ambient, "Material ambient", false);
  add_vec4(app, "--material-diffuse", o.material_diffuse, "Material diffuse", false);
  add_vec4(app, "--material-specular", o.material_specular, "Material specular", false);
  add_vec4(app, "--material-emission", o.material_emission, "Material emission", false);
  std::string size, background, rotate;
  app.add_option("--size", size, "WxH (default 256x256)");
  app.add_option("--samples", o.samples, "Multisampling samples, 0 = off (default 4)")->check(CLI::Range(0, 32));
  app.add_option("--background", background, "r,g,b (default 0.1,0.1,0.12)");
  app.add_option("--rotate", rotate, "yaw,pitch in degrees (default 0,0)");
  app.add_option("-o,--out", o.out, "Write the image to this PNG");
  app.add_option("--device", o.device, "EGL device index (default -1: Mesa's surfaceless platform)");
  app.add_flag("--window", o.window, "Draw in a GLFW window (needs a display)");
  app.add_option("--frames", o.frames, "With --window: close after N frames")->check(CLI::NonNegativeNumber);
  app.add_flag("--watch", o.watch, "Rebuild and reload the program when one of its files is saved");
  app.add_option("--manifest", o.manifest, "With --watch: the package to watch (default " ENGINE_MANIFEST ")");
  app.add_option("--reloads", o.reloads, "With --watch: exit after N reloads")->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
    if (!size.empty()) {
      char x = 0, extra = 0;
      if (std::sscanf(size.c_str(), "%d%c%d%c", &o.width, &x, &o.height, &extra) != 3 || x != 'x' || o.width < 1 ||
          o.height < 1 || o.width > 8192 || o.height > 8192)
        throw CLI::ValidationError("--size", "expected WxH, each 1..8192");
    }
    if (!background.empty()) o.background = glm::vec3(parse_vec("--background", background, 3, 3, {0, 0, 0, 1}));
    if (!rotate.empty()) {
      char extra = 0;
      if (std::sscanf(rotate.c_str(), "%f,%f%c", &o.yaw, &o.pitch, &extra) != 2)
        throw CLI::ValidationError("--rotate", "expected yaw,pitch");
    }
    bool known_diffuse = false, known_specular = false;
    for (const auto& [name, v] : shadekit::uber::diffuse_model_values) known_diffuse |= name == o.diffuse;
    for (const auto& [name, v] : shadekit::uber::specular_model_values) known_specular |= name == o.specular;
    if (!known_diffuse) throw CLI::ValidationError("--diffuse", "unknown model '" + o.diffuse + "'");
    if (!known_specular) throw CLI::ValidationError("--specular", "unknown model '" + o.specular + "'");
    if (o.manifest.empty()) o.manifest = ENGINE_MANIFEST;
    if (!o.watch && o.reloads) throw CLI::ValidationError("--reloads", "needs --watch");
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  return o;
}

}  // namespace engine
