// RAII input texture for shaders: exact RGBA32F (or RGBA8) texels, GL_NEAREST, no mipmaps,
// so texelFetch / texture2D at texel centres return the uploaded bits unchanged.
#pragma once
#include <cstdint>
#include <vector>

#include "gl/functions.h"

namespace sk::gl {

// RAII 2D texture for exact texel fetches: GL_NEAREST, no mipmaps, clamp to edge.
class Texture2D {
 public:
  explicit Texture2D(const Functions& gl);
  ~Texture2D();
  Texture2D(const Texture2D&) = delete;
  Texture2D& operator=(const Texture2D&) = delete;

  // data: w*h*4 floats, row 0 at the bottom. GL_RGBA32F storage. False on a GL error.
  // Uploading leaves the texture bound to the active unit and GL_UNPACK_ALIGNMENT at 1.
  bool upload_rgba32f(int w, int h, const float* data);
  bool upload_rgba32f(int w, int h, const std::vector<float>& data) {
    return data.size() >= static_cast<size_t>(w) * h * 4 && upload_rgba32f(w, h, data.data());
  }
  bool upload_rgba8(int w, int h, const std::uint8_t* data);
  // glActiveTexture(GL_TEXTURE0 + unit) + glBindTexture(GL_TEXTURE_2D).
  void bind(int unit) const;
  GLuint id() const { return id_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  bool upload(GLint internal, GLenum type, int w, int h, const void* data);
  const Functions& gl_;
  GLuint id_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace sk::gl
