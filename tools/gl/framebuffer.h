// RAII framebuffer objects for offscreen rendering: an RGBA32F (exact, unclamped) or RGBA8
// color target of W x H, an optional depth renderbuffer, optionally multisampled (resolved
// with glBlitFramebuffer before readback). GL objects are deleted in the destructor, so the
// context that made them must be current then.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gl/functions.h"

namespace sk::gl {

enum class ColorFormat { RGBA32F, RGBA8 };

struct FramebufferSpec {
  int width = 16, height = 16;
  ColorFormat format = ColorFormat::RGBA32F;
  bool depth = false;  // GL_DEPTH_COMPONENT24 renderbuffer
  int samples = 0;     // > 0: multisampled renderbuffers, resolved on readback
};

class Framebuffer {
 public:
  // Construction leaves the framebuffer, texture and renderbuffer bindings as they were.
  Framebuffer(const Functions& gl, const FramebufferSpec& spec);
  Framebuffer(const Functions& gl, int width, int height,
              ColorFormat format = ColorFormat::RGBA32F, bool depth = false)
      : Framebuffer(gl, FramebufferSpec{width, height, format, depth, 0}) {}
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // False when the framebuffer is incomplete or a GL error occurred; error() says why.
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // Binds it as GL_FRAMEBUFFER (draw and read) and sets the viewport to its size.
  void bind() const;

  // Reads all pixels as RGBA floats, out.size() == W*H*4, row 0 at the bottom (GL order):
  // out[(y*W + x)*4 + c]. RGBA32F targets read back bit-exactly (glClampColor off where the
  // context has it). Restores the previous framebuffer bindings. False on a GL error.
  bool read_rgba32f(std::vector<float>& out) const;
  // The same into caller memory of W*H*4 floats (no intermediate copy).
  bool read_rgba32f(float* out) const;
  // Same as bytes (GL_UNSIGNED_BYTE, converted and clamped by GL for float targets).
  bool read_rgba8(std::vector<std::uint8_t>& out) const;

  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  const FramebufferSpec& spec() const { return spec_; }
  GLuint draw_fbo() const { return fbo_; }
  // Texture holding the (resolved) color image, usable as a sampler input afterwards.
  GLuint color_texture() const { return texture_; }

 private:
  GLuint read_source() const;  // resolves a multisampled target, returns the FBO to read
  bool read(GLenum type, void* data) const;

  const Functions& gl_;
  FramebufferSpec spec_;
  std::string error_;
  GLuint fbo_ = 0, texture_ = 0, color_rb_ = 0, depth_rb_ = 0;
  GLuint resolve_fbo_ = 0;  // multisampled only: owns texture_
};

}  // namespace sk::gl
