// Fixed-function state and generated textures for the .shader_test executor (gl_state.cpp).
#pragma once
#include <string>
#include <vector>

#include "piglit/runner_internal.h"

namespace sk::piglit::detail {

// What one command did: ok, a failure (the test fails, piglit's message) or a skip.
struct Step {
  bool ok = true, skip = false;
  std::string message;
  static Step failed(std::string m) { return {false, false, std::move(m)}; }
  static Step skipped(std::string m) { return {false, true, std::move(m)}; }
};

// Called before each file: puts back what an earlier file may have changed on a context
// reused across files (shader_runner starts each file in a fresh process): capabilities,
// clip planes, shade model, current color, hints and the projection.
void reset_fixed_state(gl::Context& ctx);

// Ortho, Frustum, Enable, Disable, ClipPlane, ShadeModel, Hint, Color.
Step apply_state(const Command& c, gl::Context& ctx, int width, int height);

// The textures of one file: made by `texture ...`, changed by `texparameter`, deleted (and
// their units unbound) with the set.
class TextureSet {
 public:
  explicit TextureSet(gl::Context& ctx) : ctx_(ctx) {}
  ~TextureSet();
  TextureSet(const TextureSet&) = delete;
  TextureSet& operator=(const TextureSet&) = delete;
  Step make(const Command& c);
  Step parameter(const Command& c);

 private:
  gl::Context& ctx_;
  std::vector<GLuint> names_, units_;
};

}  // namespace sk::piglit::detail
