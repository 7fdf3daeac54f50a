#include "render/draw.h"

#include <fmt/format.h>

#include <cmath>

#include "gl/framebuffer.h"
#include "gl/program.h"

namespace sk {

namespace {

// Mesh buffers bound for one draw; deleted on scope exit.
class MeshBuffers {
 public:
  MeshBuffers(const gl::Functions& g, const Mesh& m) : g_(g) {
    g.GenVertexArrays(1, &vao_);
    g.BindVertexArray(vao_);
    GLuint b[3];
    g.GenBuffers(3, b);
    pos_ = b[0];
    nrm_ = b[1];
    idx_ = b[2];
    g.BindBuffer(GL_ARRAY_BUFFER, pos_);
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.positions.size() * 4), m.positions.data(), GL_STATIC_DRAW);
    g.BindBuffer(GL_ARRAY_BUFFER, nrm_);
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.normals.size() * 4), m.normals.data(), GL_STATIC_DRAW);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, idx_);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
    count_ = static_cast<GLsizei>(m.indices.size());
  }
  ~MeshBuffers() {
    g_.BindVertexArray(0);
    GLuint b[3] = {pos_, nrm_, idx_};
    g_.DeleteBuffers(3, b);
    g_.DeleteVertexArrays(1, &vao_);
  }
  // Conventional arrays (gl_Vertex, gl_Normal) for the fixed pipeline and 1.20 built-ins.
  void conventional() {
    g_.BindBuffer(GL_ARRAY_BUFFER, pos_);
    g_.EnableClientState(GL_VERTEX_ARRAY);
    g_.VertexPointer(3, GL_FLOAT, 0, nullptr);
    g_.BindBuffer(GL_ARRAY_BUFFER, nrm_);
    g_.EnableClientState(GL_NORMAL_ARRAY);
    g_.NormalPointer(GL_FLOAT, 0, nullptr);
  }
  void generic(GLint pos_loc, GLint nrm_loc) {
    if (pos_loc >= 0) {
      g_.BindBuffer(GL_ARRAY_BUFFER, pos_);
      g_.EnableVertexAttribArray(static_cast<GLuint>(pos_loc));
      g_.VertexAttribPointer(static_cast<GLuint>(pos_loc), 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    if (nrm_loc >= 0) {
      g_.BindBuffer(GL_ARRAY_BUFFER, nrm_);
      g_.EnableVertexAttribArray(static_cast<GLuint>(nrm_loc));
      g_.VertexAttribPointer(static_cast<GLuint>(nrm_loc), 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
  }
  void draw() { g_.DrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr); }

 private:
  const gl::Functions& g_;
  GLuint vao_ = 0, pos_ = 0, nrm_ = 0, idx_ = 0;
  GLsizei count_ = 0;
};

template <class DrawFn>
bool render(const gl::Context& ctx, const RenderTarget& rt, Image* out, std::string* error, DrawFn fn) {
  const gl::Functions& g = ctx.gl();
  gl::FramebufferSpec spec{rt.width, rt.height, gl::ColorFormat::RGBA32F, true, rt.samples};
  gl::Framebuffer fb(g, spec);
  if (!fb.ok()) {
    *error = "framebuffer: " + fb.error();
    return false;
  }
  fb.bind();
  g.ClearColor(rt.background.r, rt.background.g, rt.background.b, rt.background.a);
  g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LESS);
  if (!fn()) return false;
  g.Disable(GL_DEPTH_TEST);
  out->width = rt.width;
  out->height = rt.height;
  if (!fb.read_rgba32f(out->rgba)) {
    *error = "readback failed";
    return false;
  }
  GLenum e = g.GetError();
  if (e != GL_NO_ERROR) {
    *error = fmt::format("GL error {} while drawing", gl::error_name(e));
    return false;
  }
  return true;
}

}  // namespace

bool render_with_program(const gl::Context& ctx, const std::string& vertex, const std::string& fragment,
                         bool legacy, const Mesh& mesh, const ShadingState& state,
                         const RenderTarget& rt, Image* out, std::string* error, const UniformSetter& set_uniforms) {
  const gl::Functions& g = ctx.gl();
  gl::BuildResult b = gl::build_program(g, {{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}}, true);
  if (!b.ok) {
    std::string log;
    for (const auto& l : b.compile_logs) log += l;
    *error = fmt::format("{} failed: {}{}", b.failure(), log, b.link_log);
    return false;
  }
  bool ok = render(ctx, rt, out, error, [&] {
    g.UseProgram(b.program);
    UniformBuffers ubos(g);  // the program's uniform blocks, if any, until the draw is done
    if (set_uniforms ? !set_uniforms(g, b.program, error) : !apply_shading_state(g, b.program, legacy, state, error, &ubos))
      return false;
    MeshBuffers mb(g, mesh);
    if (legacy) mb.conventional();
    else mb.generic(g.GetAttribLocation(b.program, "sk_Vertex"), g.GetAttribLocation(b.program, "sk_Normal"));
    mb.draw();
    if (legacy) {
      g.DisableClientState(GL_VERTEX_ARRAY);
      g.DisableClientState(GL_NORMAL_ARRAY);
    }
    g.UseProgram(0);
    return true;
  });
  g.DeleteProgram(b.program);
  return ok;
}

bool render_fixed_function(const gl::Context& ctx, const Mesh& mesh, const ShadingState& state,
                           const RenderTarget& rt, Image* out, std::string* error) {
  const gl::Functions& g = ctx.gl();
  if (!g.Lightfv || ctx.profile() != gl::Profile::Compatibility) {
    *error = "the fixed-function pipeline needs a compatibility context";
    return false;
  }
  return render(ctx, rt, out, error, [&] {
    apply_fixed_function(g, state);
    MeshBuffers mb(g, mesh);
    mb.conventional();
    mb.draw();
    g.DisableClientState(GL_VERTEX_ARRAY);
    g.DisableClientState(GL_NORMAL_ARRAY);
    g.Disable(GL_LIGHTING);
    return true;
  });
}

double max_channel_difference(const Image& a, const Image& b) {
  if (a.rgba.size() != b.rgba.size()) return INFINITY;
  double m = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) m = std::max(m, static_cast<double>(std::fabs(a.rgba[i] - b.rgba[i])));
  return m;
}

bool has_nan(const Image& a) {
  for (float v : a.rgba)
    if (std::isnan(v)) return true;
  return false;
}

}  // namespace sk
