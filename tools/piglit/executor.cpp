// Executes a parsed .shader_test on a current context: builds the program the way piglit's
// shader_runner does (#version from [require], piglit_vertex at location 0), then runs the
// [test] commands on a W x H RGBA8 framebuffer.
#include <fmt/format.h>
#include <sys/resource.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "gl/framebuffer.h"
#include "piglit/gl_state.h"
#include "piglit/probes.h"
#include "piglit/runner_internal.h"

namespace sk::piglit::detail {

namespace {

const char kPassthroughVs[] =
    "#if __VERSION__ >= 130\n"
    "in vec4 piglit_vertex;\n"
    "#else\n"
    "attribute vec4 piglit_vertex;\n"
    "#endif\n"
    "void main() { gl_Position = piglit_vertex; }\n";

using AttribIPointerFn = void (*)(GLuint, GLint, GLenum, GLsizei, const void*);

std::string info_log(const gl::Functions& g, GLuint obj, bool program) {
  GLint len = 0;
  if (program) g.GetProgramiv(obj, GL_INFO_LOG_LENGTH, &len);
  else g.GetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
  if (len <= 1) return {};
  std::string log(static_cast<std::size_t>(len), '\0');
  GLsizei got = 0;
  if (program) g.GetProgramInfoLog(obj, len, &got, log.data());
  else g.GetShaderInfoLog(obj, len, &got, log.data());
  log.resize(static_cast<std::size_t>(got));
  return log;
}

class Executor {
 public:
  Executor(const ShaderTest& t, gl::Context& ctx, ShaderTestResult* out)
      : t_(t), ctx_(ctx), g_(ctx.gl()), out_(out), textures_(ctx) {}

  ~Executor() {
    g_.UseProgram(0);
    g_.BindVertexArray(0);
    g_.BindBuffer(GL_ARRAY_BUFFER, 0);
    if (prog_) g_.DeleteProgram(prog_);
    GLuint vaos[2] = {rect_vao_, data_vao_}, bufs[2] = {rect_vbo_, data_vbo_};
    g_.DeleteVertexArrays(2, vaos);
    g_.DeleteBuffers(2, bufs);
    g_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void run() {
    for (int k = 0; k < 16 && g_.GetError() != GL_NO_ERROR; ++k) {
    }
    fb_ = std::make_unique<gl::Framebuffer>(
        g_, gl::FramebufferSpec{t_.width, t_.height, gl::ColorFormat::RGBA8, true, 0});
    if (!fb_->ok()) {
      fail(0, "framebuffer: " + fb_->error());
      return;
    }
    fb_->bind();
    reset_state();
    if (t_.rlimit_bytes > 0) {  // piglit_set_rlimit: after the context and framebuffer exist
      rlimit rl{};
      if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_max > static_cast<rlim_t>(t_.rlimit_bytes)) {
        rl.rlim_cur = rl.rlim_max = static_cast<rlim_t>(t_.rlimit_bytes);
        setrlimit(RLIMIT_AS, &rl);
      }
    }
    if (!build()) return;
    if (link_ok_ && !t_.vertex_columns.empty() && !setup_vertex_data()) return;
    for (const Command& c : t_.commands) {
      if (!command(c)) return;
    }
    // shader_runner: a program that did not link fails unless "link error" expected it.
    if (!link_ok_ && !link_error_expected_) fail(0, "Failed to link:\n" + link_log_);
    if (out_->message.empty()) out_->verdict = Verdict::Pass;
  }

 private:
  // Records the first failure; returns false (callers stop on hard failures).
  bool fail(int line, const std::string& msg) {
    if (failed_) return false;
    failed_ = true;
    out_->verdict = Verdict::Fail;
    out_->message = msg;
    out_->line = line;
    return false;
  }
  bool skip(int line, const std::string& msg) {
    if (!failed_) {
      out_->verdict = Verdict::Skip;
      out_->message = msg;
      out_->line = line;
      failed_ = true;
    }
    return false;
  }

  void reset_state() {
    g_.UseProgram(0);
    reset_fixed_state(ctx_);
    g_.Disable(GL_BLEND);
    g_.ClearColor(0, 0, 0, 0);
    g_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    g_.GenVertexArrays(1, &rect_vao_);
    g_.GenVertexArrays(1, &data_vao_);
    g_.GenBuffers(1, &rect_vbo_);
    g_.GenBuffers(1, &data_vbo_);
  }

  bool fixed_function() const {
    return ctx_.profile() == gl::Profile::Compatibility && g_.MatrixMode && g_.LoadMatrixf;
  }

  bool build() {
    std::vector<GLuint> shaders;
    bool ok = true;
    for (const ShaderSection& s : t_.shaders) {
      std::string text = s.passthrough ? kPassthroughVs : s.text;
      if (!t_.glsl.present) return fail(s.line, "GLSL version requirement missing");
      // shader_runner's test is strstr(rest of the file, "#version "); the passthrough
      // shader is its own string, without one.
      if (s.passthrough || !s.version_follows)
        text = fmt::format("#version {}{}\n", t_.glsl.num, t_.glsl.es && t_.glsl.num != 100 ? " es" : "") + text;
      GLuint sh = g_.CreateShader(s.stage);
      const char* src = text.c_str();
      g_.ShaderSource(sh, 1, &src, nullptr);
      g_.CompileShader(sh);
      GLint status = 0;
      g_.GetShaderiv(sh, GL_COMPILE_STATUS, &status);
      shaders.push_back(sh);
      if (!status) {
        fail(s.line, fmt::format("Failed to compile {} shader (line {}): {}",
                                 s.stage == GL_VERTEX_SHADER ? "VS" : "FS", s.line,
                                 info_log(g_, sh, false)));
        ok = false;
        break;
      }
    }
    if (ok) {
      prog_ = g_.CreateProgram();
      for (GLuint sh : shaders) g_.AttachShader(prog_, sh);
      g_.BindAttribLocation(prog_, 0, "piglit_vertex");
      g_.BindAttribLocation(prog_, 1, "piglit_texcoord");
      g_.LinkProgram(prog_);
      GLint status = 0;
      g_.GetProgramiv(prog_, GL_LINK_STATUS, &status);
      link_ok_ = status != 0;
      link_log_ = info_log(g_, prog_, true);
      if (link_ok_) g_.UseProgram(prog_);
    }
    for (GLuint sh : shaders) g_.DeleteShader(sh);
    return ok;
  }

  bool setup_vertex_data() {
    std::size_t stride_vals = 0;
    for (const auto& c : t_.vertex_columns) stride_vals += static_cast<std::size_t>(c.components);
    std::vector<std::uint32_t> data;
    for (const auto& row : t_.vertex_rows) {
      std::size_t k = 0;
      for (const auto& c : t_.vertex_columns) {
        for (int n = 0; n < c.components; ++n, ++k) {
          std::uint32_t bits;
          if (c.type == GL_FLOAT) {
            float f = static_cast<float>(row[k]);
            std::memcpy(&bits, &f, 4);
          } else if (c.type == GL_INT) {
            bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(row[k]));
          } else {
            bits = static_cast<std::uint32_t>(static_cast<std::int64_t>(row[k]));
          }
          data.push_back(bits);
        }
      }
    }
    g_.BindVertexArray(data_vao_);
    g_.BindBuffer(GL_ARRAY_BUFFER, data_vbo_);
    g_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * 4), data.data(), GL_STATIC_DRAW);
    auto stride = static_cast<GLsizei>(stride_vals * 4);
    std::size_t offset = 0;
    for (const auto& c : t_.vertex_columns) {
      GLint loc = g_.GetAttribLocation(prog_, c.name.c_str());
      if (loc < 0 && c.name == "gl_Vertex" && fixed_function()) loc = 0;  // aliases attrib 0
      if (loc < 0) {
        g_.BindVertexArray(0);
        return fail(t_.vertex_data_line,
                    fmt::format("Unexpected vertex attribute name: \"{}\"", c.name));
      }
      const void* ptr = reinterpret_cast<const void*>(offset);
      if (c.type == GL_FLOAT) {
        g_.VertexAttribPointer(static_cast<GLuint>(loc), c.components, GL_FLOAT, GL_FALSE, stride, ptr);
      } else {
        auto fn = reinterpret_cast<AttribIPointerFn>(get_proc(ctx_.backend(), "glVertexAttribIPointer"));
        if (!fn) return skip(t_.vertex_data_line, "glVertexAttribIPointer unavailable");
        fn(static_cast<GLuint>(loc), c.components, c.type, stride, ptr);
      }
      g_.EnableVertexAttribArray(static_cast<GLuint>(loc));
      offset += static_cast<std::size_t>(c.components) * 4;
    }
    g_.BindVertexArray(0);
    g_.BindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
  }

  bool need_program(const Command& c) {
    if (link_ok_) return true;
    return fail(c.line, "Failed to link:\n" + link_log_);
  }

  // piglit_draw_rect[_tex]: a triangle strip at attribute 0 (gl_Vertex's alias in the
  // compatibility profile); texture coordinates at piglit_texcoord's location 1, or through
  // glTexCoordPointer (gl_MultiTexCoord0) when the program has no piglit_vertex.
  void draw_rect(float x, float y, float w, float h, const float* tex = nullptr) {
    float v[24] = {x, y, 0, 1, x + w, y, 0, 1, x, y + h, 0, 1, x + w, y + h, 0, 1};
    if (tex) {
      const float t[8] = {tex[0], tex[1], tex[0] + tex[2], tex[1], tex[0], tex[1] + tex[3],
                          tex[0] + tex[2], tex[1] + tex[3]};
      std::memcpy(v + 16, t, sizeof t);
    }
    using TexCoordPointerFn = void (*)(GLint, GLenum, GLsizei, const void*);
    using ClientStateFn = void (*)(GLenum);
    constexpr GLenum kTexCoordArray = 0x8078;
    auto tex_pointer = reinterpret_cast<TexCoordPointerFn>(get_proc(ctx_.backend(), "glTexCoordPointer"));
    auto client_off = reinterpret_cast<ClientStateFn>(get_proc(ctx_.backend(), "glDisableClientState"));
    bool fixed_tex = tex && fixed_function() && g_.GetAttribLocation(prog_, "piglit_vertex") < 0 &&
                     tex_pointer && client_off && g_.EnableClientState;
    g_.BindVertexArray(rect_vao_);
    g_.BindBuffer(GL_ARRAY_BUFFER, rect_vbo_);
    g_.BufferData(GL_ARRAY_BUFFER, tex ? sizeof v : 16 * sizeof(float), v, GL_STREAM_DRAW);
    g_.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    g_.EnableVertexAttribArray(0);
    const void* tex_offset = reinterpret_cast<const void*>(16 * sizeof(float));
    if (fixed_tex) {
      tex_pointer(2, GL_FLOAT, 0, tex_offset);
      g_.EnableClientState(kTexCoordArray);
    } else if (tex) {
      g_.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, tex_offset);
      g_.EnableVertexAttribArray(1);
    }
    g_.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    if (fixed_tex) client_off(kTexCoordArray);
    if (tex && !fixed_tex) g_.DisableVertexAttribArray(1);
    g_.BindVertexArray(0);
    g_.BindBuffer(GL_ARRAY_BUFFER, 0);
  }

  // A state or texture command's outcome: a failure stops nothing (piglit goes on to the
  // next line), a skip ends the file.
  bool step(const Command& c, const Step& st) {
    if (st.ok) return true;
    if (st.skip) return skip(c.line, st.message);
    fail(c.line, st.message);
    return true;
  }

  bool uniform(const Command& c) {
    if (!need_program(c)) return false;
    GLint loc = !c.name.empty() && std::isdigit(static_cast<unsigned char>(c.name[0]))
                    ? static_cast<GLint>(std::strtol(c.name.c_str(), nullptr, 0))
                    : g_.GetUniformLocation(prog_, c.name.c_str());
    if (loc < 0) return fail(c.line, fmt::format("cannot get location of uniform \"{}\"", c.name));
    const std::string& t = c.type;
    if (t.rfind("mat", 0) == 0) {
      int cols = t[3] - '0', rows = t.size() == 6 ? t[5] - '0' : cols;
      using M = PFNGLUNIFORMMATRIX2FVPROC;
      M fns[3][3] = {{g_.UniformMatrix2fv, g_.UniformMatrix2x3fv, g_.UniformMatrix2x4fv},
                     {g_.UniformMatrix3x2fv, g_.UniformMatrix3fv, g_.UniformMatrix3x4fv},
                     {g_.UniformMatrix4x2fv, g_.UniformMatrix4x3fv, g_.UniformMatrix4fv}};
      fns[cols - 2][rows - 2](loc, 1, GL_FALSE, c.f.data());
    } else if (t.rfind("float", 0) == 0 || t.rfind("vec", 0) == 0) {
      PFNGLUNIFORM1FVPROC fns[4] = {g_.Uniform1fv, g_.Uniform2fv, g_.Uniform3fv, g_.Uniform4fv};
      fns[c.f.size() - 1](loc, 1, c.f.data());
    } else if (t[0] == 'u') {
      std::vector<GLuint> v;
      for (auto x : c.i) v.push_back(static_cast<GLuint>(x));
      PFNGLUNIFORM1UIVPROC fns[4] = {g_.Uniform1uiv, g_.Uniform2uiv, g_.Uniform3uiv, g_.Uniform4uiv};
      fns[v.size() - 1](loc, 1, v.data());
    } else {
      std::vector<GLint> v;
      for (auto x : c.i) v.push_back(static_cast<GLint>(static_cast<std::uint32_t>(x)));
      PFNGLUNIFORM1IVPROC fns[4] = {g_.Uniform1iv, g_.Uniform2iv, g_.Uniform3iv, g_.Uniform4iv};
      fns[v.size() - 1](loc, 1, v.data());
    }
    return true;
  }

  // A probe coordinate as shader_runner's (int) cast, kept in int's range (a NaN is 0).
  static int pixel(float v) {
    if (!(v > -1e9f)) return v != v ? 0 : -1000000000;
    return v < 1e9f ? static_cast<int>(v) : 1000000000;
  }

  bool probe(const Command& c) {
    if (!image_valid_) {
      if (!fb_->read_rgba8(image_.rgba)) return fail(c.line, "glReadPixels failed");
      fb_->bind();
      image_.width = t_.width;
      image_.height = t_.height;
      image_valid_ = true;
    }
    int channels = c.rgba ? 4 : 3;
    int W = t_.width, H = t_.height, x = 0, y = 0, w = W, h = H;
    const float* color = c.f.data();
    if (c.rect) {
      if (c.relative) {
        x = pixel(c.f[0] * W); y = pixel(c.f[1] * H);
        w = pixel(c.f[2] * W); h = pixel(c.f[3] * H);
      } else {
        x = pixel(c.f[0]); y = pixel(c.f[1]);
        w = pixel(c.f[2]); h = pixel(c.f[3]);
      }
      color += 4;
    } else if (!c.all) {
      if (c.relative) {
        x = std::min(pixel(c.f[0] * W), W - 1);
        y = std::min(pixel(c.f[1] * H), H - 1);
      } else {
        x = pixel(c.f[0]); y = pixel(c.f[1]);
      }
      w = h = 1;
      color += 2;
    }
    std::string msg = probe_rect(image_, x, y, w, h, color, channels, tol_);
    // "probe warn all rgba": a mismatch is piglit's "warn", which is not a failure.
    if (!msg.empty() && !c.warn) fail(c.line, msg);
    return true;  // piglit goes on after a failed probe
  }

  bool command(const Command& c) {
    switch (c.kind) {
      case CmdKind::ClearColor:
        g_.ClearColor(c.f[0], c.f[1], c.f[2], c.f[3]);
        clear_bits_ |= GL_COLOR_BUFFER_BIT;
        return true;
      case CmdKind::ClearDepth:
        if (auto depth = reinterpret_cast<void (*)(double)>(get_proc(ctx_.backend(), "glClearDepth"))) depth(c.f[0]);
        clear_bits_ |= GL_DEPTH_BUFFER_BIT;
        return true;
      case CmdKind::Clear:  // shader_runner clears what "clear color" / "clear depth" named
        g_.Clear(clear_bits_);
        image_valid_ = false;
        return true;
      case CmdKind::DrawRect: {
        if (!need_program(c)) return false;
        float W = static_cast<float>(t_.width), H = static_cast<float>(t_.height);
        if (c.ortho) draw_rect(-1 + 2 * c.f[0] / W, -1 + 2 * c.f[1] / H, 2 * c.f[2] / W, 2 * c.f[3] / H);
        else draw_rect(c.f[0], c.f[1], c.f[2], c.f[3], c.texcoords ? c.f.data() + 4 : nullptr);
        image_valid_ = false;
        return true;
      }
      case CmdKind::DrawArrays:
        if (!need_program(c)) return false;
        // Without [vertex data] shader_runner draws with no attribute arrays (the shader
        // works from gl_VertexID).
        if (c.i[0] < 0) return fail(c.line, "draw arrays 'first' must be >= 0");
        if (c.i[1] <= 0) return fail(c.line, "draw arrays 'count' must be > 0");
        if (!t_.vertex_rows.empty() && (static_cast<std::size_t>(c.i[0]) >= t_.vertex_rows.size() ||
                                        static_cast<std::size_t>(c.i[1]) > t_.vertex_rows.size() - static_cast<std::size_t>(c.i[0])))
          return fail(c.line, fmt::format("draw arrays cannot draw beyond {}", t_.vertex_rows.size()));
        g_.BindVertexArray(data_vao_);
        g_.DrawArrays(c.mode, static_cast<GLint>(c.i[0]), static_cast<GLsizei>(c.i[1]));
        g_.BindVertexArray(0);
        image_valid_ = false;
        return true;
      case CmdKind::Ortho:
      case CmdKind::Frustum:
      case CmdKind::Enable:
      case CmdKind::Disable:
      case CmdKind::ClipPlane:
      case CmdKind::ShadeModel:
      case CmdKind::Hint:
      case CmdKind::Color: return step(c, apply_state(c, ctx_, t_.width, t_.height));
      case CmdKind::Texture: return step(c, textures_.make(c));
      case CmdKind::TexParameter: return step(c, textures_.parameter(c));
      case CmdKind::Uniform: return uniform(c);
      case CmdKind::Probe: return probe(c);
      case CmdKind::Tolerance:  // parse_floats into piglit_tolerance: the channels given
        for (int k = 0; k < c.count; ++k) tol_[k] = c.f[static_cast<std::size_t>(k)];
        return true;
      case CmdKind::LinkError:
        link_error_expected_ = true;
        if (link_ok_) fail(c.line, "shader link error expected, but it was successful!");
        return true;
      case CmdKind::LinkSuccess:
        if (!link_ok_) fail(c.line, "Failed to link:\n" + link_log_);
        return true;
    }
    return true;
  }

  const ShaderTest& t_;
  gl::Context& ctx_;
  const gl::Functions& g_;
  ShaderTestResult* out_;
  std::unique_ptr<gl::Framebuffer> fb_;
  GLuint prog_ = 0, rect_vao_ = 0, data_vao_ = 0, rect_vbo_ = 0, data_vbo_ = 0;
  bool link_ok_ = false, failed_ = false, image_valid_ = false, link_error_expected_ = false;
  GLbitfield clear_bits_ = 0;
  TextureSet textures_;
  std::string link_log_;
  float tol_[4] = {0.01f, 0.01f, 0.01f, 0.01f};
  Image image_;
};

}  // namespace

void execute_shader_test(const ShaderTest& test, gl::Context& ctx, ShaderTestResult* out) {
  Executor(test, ctx, out).run();
}

}  // namespace sk::piglit::detail
