// Light, material and transform state: set through the fixed-function API for variants
// that read the legacy built-ins (1.20, *compat), through the mirrored sk_ uniforms for the
// others, so one description drives every variant the same way.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/target.h"
#include "gl/context.h"
#include "render/block_upload.h"

namespace sk {

struct LightState {
  glm::vec4 ambient{0, 0, 0, 1}, diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};
  glm::vec4 position{0, 0, 1, 0};  // eye space; w = 0: directional
};

struct MaterialState {
  glm::vec4 emission{0, 0, 0, 1}, ambient{0.2f, 0.2f, 0.2f, 1}, diffuse{0.8f, 0.8f, 0.8f, 1},
      specular{0, 0, 0, 1};
  float shininess = 0;
};

struct ShadingState {
  std::vector<LightState> lights{LightState{}};
  MaterialState material;
  glm::vec4 light_model_ambient{0.2f, 0.2f, 0.2f, 1};
  glm::mat4 modelview{1.0f}, projection{1.0f};
  // Any other uniform by name: floats (1-4, or 9/16 for matrices) or ints (selectors).
  std::map<std::string, std::vector<float>> uniforms_f;
  std::map<std::string, std::vector<int>> uniforms_i;
};

// Applies state for a program about to draw (program current). Returns false with *error
// when a named uniform is missing from the program (a typo must not pass silently).
// A program with std140 uniform blocks gets them filled through `buffers` (render/block_upload.h),
// which must outlive the draw.
bool apply_shading_state(const gl::Functions& g, GLuint program, bool legacy_builtins,
                         const ShadingState& s, std::string* error, UniformBuffers* buffers = nullptr);

// The state's values under the GL names of the mirrored uniforms ("sk_LightSource[0].diffuse",
// "sk_NormalMatrix", ...), matrices column by column.
BlockValues shading_values(const ShadingState& s);

// The same state for the fixed-function pipeline (lighting enabled, no program).
void apply_fixed_function(const gl::Functions& g, const ShadingState& s);

}  // namespace sk
