// Drawing a mesh with a program (any variant) or with the fixed-function pipeline into an
// offscreen framebuffer, and reading the image back.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "gl/context.h"
#include "render/mesh.h"
#include "render/shading_state.h"

namespace sk {

struct RenderTarget {
  int width = 256, height = 256;
  int samples = 0;  // > 0: multisampled, resolved on readback
  glm::vec4 background{0, 0, 0, 1};
};

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // row 0 at the bottom (GL order)
};

// Sets a program's uniforms in place of apply_shading_state (program current); false with
// *error to fail the draw. Whatever it binds must live until the draw is done.
using UniformSetter = std::function<bool(const gl::Functions&, GLuint program, std::string* error)>;

bool render_with_program(const gl::Context& ctx, const std::string& vertex, const std::string& fragment,
                         bool legacy_builtins, const Mesh& mesh, const ShadingState& state,
                         const RenderTarget& rt, Image* out, std::string* error,
                         const UniformSetter& set_uniforms = {});

bool render_fixed_function(const gl::Context& ctx, const Mesh& mesh, const ShadingState& state,
                           const RenderTarget& rt, Image* out, std::string* error);

// Largest per-channel difference of two images of the same size (in [0, 1] units), and
// whether any pixel of either is NaN.
double max_channel_difference(const Image& a, const Image& b);
bool has_nan(const Image& a);

}  // namespace sk
