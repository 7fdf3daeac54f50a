// Draws the uber program on the preview sphere into a float framebuffer (multisampled, then
// resolved) and reads the picture back. The shading state goes in the way each target wants:
//   450: the std140 blocks as the generated header's structs (uber.h), one uniform buffer each,
//        bound at the header's bindings;
//   120: the fixed-function API (glLightfv, glMaterialfv, the matrix stack) that gl_LightSource
//        and gl_FrontMaterial read, plus the loose selector and parameter uniforms.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "options.h"
#include "sphere.h"

namespace engine {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // row 0 at the bottom, as GL reads it
};

class Renderer {
 public:
  // Needs the context current; the framebuffers are width x height with opts.samples.
  explicit Renderer(const Options& opts);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // Compiles and links a new program; on failure keeps the current one and returns false
  // with the driver's log in *log.
  bool load_program(std::string_view vertex, std::string_view fragment, std::string* log);

  // One frame into the framebuffer; false with *error on a GL error.
  bool draw(std::string* error);
  // The last frame's pixels, and the same frame copied to the window's framebuffer.
  Image read_image() const;
  void show_in_window(int width, int height) const;

 private:
  void set_state_legacy() const;
  void set_state_blocks() const;

  Options o_;
  bool legacy_;
  Mesh mesh_;
  Transforms xf_;
  std::string error_;
  unsigned program_ = 0, vao_ = 0, buffers_[3] = {0, 0, 0}, ubos_[4] = {0, 0, 0, 0};
  unsigned msaa_fbo_ = 0, resolve_fbo_ = 0, renderbuffers_[3] = {0, 0, 0};
};

}  // namespace engine
