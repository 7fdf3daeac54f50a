// What the engine draws, from its command line (options.cpp). The defaults are those of
// `shadekit render` (docs/render.md), so the two draw the same picture from the same flags.
#pragma once
#include <array>
#include <string>

#include <glm/glm.hpp>

namespace engine {

struct Options {
  std::string target = "450";  // "120": compatibility context; "450": core, uniform blocks
  std::string diffuse = "lambert", specular = "blinn_phong";
  float roughness = 0.3f, f0 = -1.0f, nu = 100.0f, nv = 100.0f;

  glm::vec4 light_position{0.5f, 0.7f, 1.0f, 0.0f};  // eye space; w = 0: directional
  glm::vec4 light_ambient{0.05f, 0.05f, 0.05f, 1}, light_diffuse{1, 1, 1, 1}, light_specular{1, 1, 1, 1};
  glm::vec4 material_ambient{0.2f, 0.2f, 0.2f, 1}, material_diffuse{0.8f, 0.45f, 0.3f, 1},
      material_specular{0.6f, 0.6f, 0.6f, 1}, material_emission{0, 0, 0, 1};
  float shininess = 32;
  glm::vec4 light_model_ambient{0.1f, 0.1f, 0.1f, 1};

  int width = 256, height = 256, samples = 4;
  glm::vec3 background{0.1f, 0.1f, 0.12f};
  float yaw = 0, pitch = 0;  // degrees

  std::string out;   // PNG; empty: none
  int device = -1;   // EGL device index; -1: Mesa's surfaceless platform
  bool window = false;  // a GLFW window instead of EGL (needs a display)
  int frames = 0;       // window: close after this many frames (0: when closed)

  bool watch = false;   // hot reload through shadekit's run-time API
  std::string manifest; // the package to watch (default: the one the engine was built with)
  int reloads = 0;      // --watch: exit after this many reloads (0: until interrupted)
};

// Parses argv; on --help or a bad flag prints the message and exits (0 or 2).
Options parse_options(int argc, char** argv);

}  // namespace engine
