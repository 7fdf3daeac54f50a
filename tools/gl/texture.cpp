// Texture2D: upload of exact RGBA32F / RGBA8 texels for shader inputs.
#include "gl/texture.h"

namespace sk::gl {

Texture2D::Texture2D(const Functions& gl) : gl_(gl) { gl_.GenTextures(1, &id_); }

Texture2D::~Texture2D() {
  if (id_) gl_.DeleteTextures(1, &id_);
}

bool Texture2D::upload(GLint internal, GLenum type, int w, int h, const void* data) {
  while (gl_.GetError() != GL_NO_ERROR) {
  }
  gl_.BindTexture(GL_TEXTURE_2D, id_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, GL_RGBA, type, data);
  w_ = w;
  h_ = h;
  return gl_.GetError() == GL_NO_ERROR;
}

bool Texture2D::upload_rgba32f(int w, int h, const float* data) {
  return upload(GL_RGBA32F, GL_FLOAT, w, h, data);
}

bool Texture2D::upload_rgba8(int w, int h, const std::uint8_t* data) {
  return upload(GL_RGBA8, GL_UNSIGNED_BYTE, w, h, data);
}

void Texture2D::bind(int unit) const {
  gl_.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  gl_.BindTexture(GL_TEXTURE_2D, id_);
}

}  // namespace sk::gl
