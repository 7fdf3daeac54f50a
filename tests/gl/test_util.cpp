// Implementation of the gl_tests helpers (see test_util.h).
#include "test_util.h"

#include <functional>

#include "gl/quad.h"

namespace sk::gl::test {

bool egl_environment_missing(const std::string& error) {
  for (const char* s : {"cannot load", "EGL has no", "no surfaceless display",
                        "eglInitialize failed", "libEGL lacks"}) {
    if (error.find(s) != std::string::npos) return true;
  }
  return false;
}

std::string passthrough_vertex(const std::string& version) {
  const bool old = version == "110" || version == "120";
  const bool es2 = version == "100";
  std::string v = "#version " + version + "\n";
  if (old || es2)
    v += "attribute vec2 pos;\n";
  else
    v += "layout(location = 0) in vec2 pos;\n";
  v += "void main() { gl_Position = vec4(pos, 0.0, 1.0); }\n";
  return v;
}

bool draw_fullscreen(const Context& ctx, const std::string& version, const std::string& fs,
                     int w, int h, std::vector<float>& out,
                     const std::function<void(GLuint program)>& setup) {
  const Functions& gl = ctx.gl();
  BuildResult b = build_program(
      gl, {{GL_VERTEX_SHADER, passthrough_vertex(version)}, {GL_FRAGMENT_SHADER, fs}}, true);
  if (!b.ok) {
    ADD_FAILURE() << "build failed at " << b.failure() << "\nvs: " << b.compile_logs[0]
                  << "\nfs: " << (b.compile_logs.size() > 1 ? b.compile_logs[1] : "")
                  << "\nlink: " << b.link_log;
    return false;
  }
  GLint loc = gl.GetAttribLocation(b.program, "pos");
  if (loc < 0) {
    ADD_FAILURE() << "attribute pos not found";
    gl.DeleteProgram(b.program);
    return false;
  }
  bool ok = true;
  {
    Framebuffer fb(gl, w, h);
    if (!fb.ok()) {
      ADD_FAILURE() << fb.error();
      ok = false;
    } else {
      FullscreenQuad quad(gl, static_cast<GLuint>(loc));
      fb.bind();
      gl.UseProgram(b.program);
      if (setup) setup(b.program);
      quad.draw();
      gl.UseProgram(0);
      if (GLenum e = gl.GetError(); e != GL_NO_ERROR) {
        ADD_FAILURE() << "GL error after draw: " << error_name(e);
        ok = false;
      }
      if (!fb.read_rgba32f(out)) {
        ADD_FAILURE() << "read_rgba32f failed";
        ok = false;
      }
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    }
  }
  gl.DeleteProgram(b.program);
  return ok;
}

}  // namespace sk::gl::test
