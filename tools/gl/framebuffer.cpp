// Framebuffer: FBO with an RGBA32F/RGBA8 color texture (or multisampled renderbuffers plus a
// resolve FBO), optional depth; exact float readback.
#include "gl/framebuffer.h"

#include <fmt/format.h>

namespace sk::gl {

namespace {

GLenum internal_format(ColorFormat f) { return f == ColorFormat::RGBA32F ? GL_RGBA32F : GL_RGBA8; }

std::string status_name(GLenum s) {
  switch (s) {
    case GL_FRAMEBUFFER_COMPLETE: return "complete";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default: return fmt::format("status 0x{:04X}", static_cast<unsigned>(s));
  }
}

// Makes a color texture of the given format; leaves it bound to GL_TEXTURE_2D.
GLuint make_color_texture(const Functions& gl, ColorFormat f, int w, int h) {
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format(f)), w, h, 0, GL_RGBA,
                f == ColorFormat::RGBA32F ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
  return t;
}

GLuint make_renderbuffer(const Functions& gl, GLenum format, int samples, int w, int h) {
  GLuint rb = 0;
  gl.GenRenderbuffers(1, &rb);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 0)
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else
    gl.RenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  return rb;
}

// Restores the draw/read framebuffer bindings (and, with `objects`, the 2D texture of the
// active unit and the renderbuffer binding) on scope exit.
struct BindingSaver {
  BindingSaver(const Functions& g, bool objects) : gl(g), objects(objects) {
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    if (objects) {
      gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
      gl.GetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer);
    }
  }
  ~BindingSaver() {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw));
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
    if (objects) {
      gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
      gl.BindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(renderbuffer));
    }
  }
  const Functions& gl;
  bool objects;
  GLint draw = 0, read = 0, texture = 0, renderbuffer = 0;
};

}  // namespace

Framebuffer::Framebuffer(const Functions& gl, const FramebufferSpec& spec) : gl_(gl), spec_(spec) {
  if (spec.width <= 0 || spec.height <= 0) {
    error_ = fmt::format("invalid framebuffer size {}x{}", spec.width, spec.height);
    return;
  }
  while (gl_.GetError() != GL_NO_ERROR) {
  }
  BindingSaver saver(gl_, true);
  const int w = spec.width, h = spec.height;
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  if (spec.samples > 0) {
    color_rb_ = make_renderbuffer(gl_, internal_format(spec.format), spec.samples, w, h);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  } else {
    texture_ = make_color_texture(gl_, spec.format, w, h);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  }
  if (spec.depth) {
    depth_rb_ = make_renderbuffer(gl_, GL_DEPTH_COMPONENT24, spec.samples, w, h);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  }
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl_.DrawBuffers(1, &draw_buffer);
  GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    error_ = "framebuffer incomplete: " + status_name(status);
    return;
  }
  if (spec.samples > 0) {
    gl_.GenFramebuffers(1, &resolve_fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    texture_ = make_color_texture(gl_, spec.format, w, h);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      error_ = "resolve framebuffer incomplete: " + status_name(status);
      return;
    }
  }
  if (GLenum e = gl_.GetError(); e != GL_NO_ERROR)
    error_ = "creating the framebuffer raised " + error_name(e);
}

Framebuffer::~Framebuffer() {
  if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
  if (resolve_fbo_) gl_.DeleteFramebuffers(1, &resolve_fbo_);
  if (texture_) gl_.DeleteTextures(1, &texture_);
  if (color_rb_) gl_.DeleteRenderbuffers(1, &color_rb_);
  if (depth_rb_) gl_.DeleteRenderbuffers(1, &depth_rb_);
}

void Framebuffer::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, spec_.width, spec_.height);
}

GLuint Framebuffer::read_source() const {
  if (!resolve_fbo_) return fbo_;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  gl_.BlitFramebuffer(0, 0, spec_.width, spec_.height, 0, 0, spec_.width, spec_.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  return resolve_fbo_;
}

bool Framebuffer::read(GLenum type, void* data) const {
  if (!ok()) return false;
  while (gl_.GetError() != GL_NO_ERROR) {
  }
  BindingSaver saver(gl_, false);
  GLuint src = read_source();
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, src);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  if (!gl_.es && gl_.ClampColor) gl_.ClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, spec_.width, spec_.height, GL_RGBA, type, data);
  return gl_.GetError() == GL_NO_ERROR;
}

bool Framebuffer::read_rgba32f(std::vector<float>& out) const {
  out.assign(static_cast<size_t>(spec_.width) * spec_.height * 4, 0.0f);
  return read(GL_FLOAT, out.data());
}

bool Framebuffer::read_rgba32f(float* out) const { return read(GL_FLOAT, out); }

bool Framebuffer::read_rgba8(std::vector<std::uint8_t>& out) const {
  out.assign(static_cast<size_t>(spec_.width) * spec_.height * 4, 0);
  return read(GL_UNSIGNED_BYTE, out.data());
}

}  // namespace sk::gl
