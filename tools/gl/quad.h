// FullscreenQuad: two triangles covering NDC [-1,1]^2 (vec2 positions, 6 vertices) at an
// attribute location chosen by the caller.
#pragma once
#include "gl/functions.h"

namespace sk::gl {

class FullscreenQuad {
 public:
  // use_vao = false (compatibility and ES contexts only) sets the vertex attribute up at every
  // draw() on vertex array 0 instead of keeping a VAO. Create and destroy it with the same
  // context current.
  FullscreenQuad(const Functions& gl, GLuint attrib_location, bool use_vao = true);
  ~FullscreenQuad();
  FullscreenQuad(const FullscreenQuad&) = delete;
  FullscreenQuad& operator=(const FullscreenQuad&) = delete;

  // glDrawArrays(GL_TRIANGLES, 0, 6) with the current program; unbinds what it bound.
  void draw() const;
  GLuint attrib_location() const { return location_; }

 private:
  void set_pointer() const;
  const Functions& gl_;
  GLuint location_;
  GLuint vbo_ = 0, vao_ = 0;
};

}  // namespace sk::gl
