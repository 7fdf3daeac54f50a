// FullscreenQuad: VBO (+ VAO) with two triangles over NDC [-1,1]^2.
#include "gl/quad.h"

namespace sk::gl {

namespace {
const float kVertices[12] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
}

FullscreenQuad::FullscreenQuad(const Functions& gl, GLuint attrib_location, bool use_vao)
    : gl_(gl), location_(attrib_location) {
  gl_.GenBuffers(1, &vbo_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, sizeof(kVertices), kVertices, GL_STATIC_DRAW);
  if (use_vao) {
    gl_.GenVertexArrays(1, &vao_);
    gl_.BindVertexArray(vao_);
    set_pointer();
    gl_.BindVertexArray(0);
  }
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
}

FullscreenQuad::~FullscreenQuad() {
  if (vao_) gl_.DeleteVertexArrays(1, &vao_);
  if (vbo_) gl_.DeleteBuffers(1, &vbo_);
}

void FullscreenQuad::set_pointer() const {
  gl_.VertexAttribPointer(location_, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  gl_.EnableVertexAttribArray(location_);
}

void FullscreenQuad::draw() const {
  if (vao_) {
    gl_.BindVertexArray(vao_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 6);
    gl_.BindVertexArray(0);
    return;
  }
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  set_pointer();
  gl_.DrawArrays(GL_TRIANGLES, 0, 6);
  gl_.DisableVertexAttribArray(location_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace sk::gl
