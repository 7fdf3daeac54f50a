// The per-target prelude: the macros and declarations that let one version-neutral source
// compile for GLSL 1.20 (built-ins, attribute/varying, gl_FragColor), core 1.50-4.60
// (mirrored uniforms, in/out, a declared output) and ES 1.00/3.x (precision statements).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "common/target.h"

namespace sk {

struct Prelude {
  // Macros, in order; also handed to the resolver so #if sees them.
  std::vector<std::pair<std::string, std::string>> macros;
  // Declarations (precision, mirrored uniforms, vertex inputs, fragment output).
  std::vector<std::string> declarations;
};

inline constexpr int kDefaultMaxLights = 8;  // gl_MaxLights is at least 8

// uniform_blocks: std140 blocks instead of loose uniforms where the target has them.
Prelude make_prelude(const Target& t, Stage stage, int max_lights = kDefaultMaxLights,
                     bool uniform_blocks = false);

}  // namespace sk
