// build_program: glCreateShader/glCompileShader per stage, glLinkProgram, info logs.
#include "gl/program.h"

namespace sk::gl {

namespace {

std::string shader_log(const Functions& gl, GLuint shader) {
  GLint len = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  if (len <= 1) return {};
  std::string log(static_cast<size_t>(len), '\0');
  GLsizei got = 0;
  gl.GetShaderInfoLog(shader, len, &got, log.data());
  log.resize(static_cast<size_t>(got));
  return log;
}

std::string program_log(const Functions& gl, GLuint program) {
  GLint len = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
  if (len <= 1) return {};
  std::string log(static_cast<size_t>(len), '\0');
  GLsizei got = 0;
  gl.GetProgramInfoLog(program, len, &got, log.data());
  log.resize(static_cast<size_t>(got));
  return log;
}

}  // namespace

const char* stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_TESS_CONTROL_SHADER: return "tess_control";
    case GL_TESS_EVALUATION_SHADER: return "tess_evaluation";
    case GL_COMPUTE_SHADER: return "compute";
    default: return "unknown";
  }
}

std::string BuildResult::failure() const {
  if (ok) return {};
  if (failed_stage >= 0) return "compile (stage " + std::to_string(failed_stage) + ")";
  return "link";
}

BuildResult build_program(const Functions& gl, const std::vector<ShaderStageSource>& stages,
                          bool keep) {
  BuildResult r;
  std::vector<GLuint> shaders;
  for (size_t i = 0; i < stages.size(); ++i) {
    GLuint s = gl.CreateShader(stages[i].type);
    if (!s) {
      r.compile_logs.push_back(std::string("glCreateShader failed for a ") +
                               stage_name(stages[i].type) + " shader (" +
                               error_name(gl.GetError()) + ")");
      if (r.failed_stage < 0) r.failed_stage = static_cast<int>(i);
      continue;
    }
    const char* text = stages[i].text.c_str();
    const GLint len = static_cast<GLint>(stages[i].text.size());
    gl.ShaderSource(s, 1, &text, &len);
    gl.CompileShader(s);
    GLint status = GL_FALSE;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &status);
    r.compile_logs.push_back(shader_log(gl, s));
    if (status != GL_TRUE && r.failed_stage < 0) r.failed_stage = static_cast<int>(i);
    shaders.push_back(s);
  }
  if (r.failed_stage < 0 && !stages.empty()) {
    GLuint p = gl.CreateProgram();
    for (GLuint s : shaders) gl.AttachShader(p, s);
    gl.LinkProgram(p);
    GLint status = GL_FALSE;
    gl.GetProgramiv(p, GL_LINK_STATUS, &status);
    r.link_log = program_log(gl, p);
    r.ok = status == GL_TRUE;
    for (GLuint s : shaders) gl.DetachShader(p, s);
    if (r.ok && keep)
      r.program = p;
    else
      gl.DeleteProgram(p);
  }
  for (GLuint s : shaders) gl.DeleteShader(s);
  return r;
}

}  // namespace sk::gl
