#include "renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include <cstring>

#include "uber.h"

namespace engine {

namespace uber = shadekit::uber;

namespace {

void copy4(float (&dst)[4], const glm::vec4& v) { std::memcpy(dst, glm::value_ptr(v), sizeof dst); }

// A mat4 into the header's float[4][4] (column-major, as std140 and GLM store it).
void copy_mat4(float (&dst)[4][4], const glm::mat4& m) { std::memcpy(dst, glm::value_ptr(m), sizeof dst); }

// A mat3 into std140's three columns of four floats (the fourth of each unused).
void copy_mat3(float (&dst)[3][4], const glm::mat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) dst[c][r] = r < 3 ? m[c][r] : 0.0f;
}

template <class Enum, class Table>
Enum value_of(const Table& table, const std::string& name) {
  for (const auto& [n, v] : table)
    if (n == name) return v;
  return table[0].second;  // options.cpp checked the name
}

GLuint compile(GLenum stage, std::string_view text, std::string* log) {
  GLuint s = glCreateShader(stage);
  const char* p = text.data();
  auto n = static_cast<GLint>(text.size());
  glShaderSource(s, 1, &p, &n);
  glCompileShader(s);
  GLint ok = 0, len = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  if (!ok) {
    std::string l(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
    glGetShaderInfoLog(s, len, nullptr, l.data());
    *log += (stage == GL_VERTEX_SHADER ? "vertex stage: " : "fragment stage: ") + std::string(l.c_str());
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

Renderer::Renderer(const Options& opts) : o_(opts), legacy_(opts.target == "120"), mesh_(make_sphere()) {
  xf_ = preview_camera(mesh_, o_.yaw, o_.pitch, static_cast<float>(o_.width) / static_cast<float>(o_.height));
  // The sphere: positions and normals at the header's attribute locations (450), or as the
  // conventional gl_Vertex / gl_Normal arrays (120).
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(3, buffers_);
  glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.positions.size() * sizeof(float)), mesh_.positions.data(), GL_STATIC_DRAW);
  if (legacy_) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
  } else {
    glEnableVertexAttribArray(uber::glsl450::attribute::sk_Vertex);
    glVertexAttribPointer(uber::glsl450::attribute::sk_Vertex, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  glBindBuffer(GL_ARRAY_BUFFER, buffers_[1]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.normals.size() * sizeof(float)), mesh_.normals.data(), GL_STATIC_DRAW);
  if (legacy_) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, nullptr);
  } else {
    glEnableVertexAttribArray(uber::glsl450::attribute::sk_Normal);
    glVertexAttribPointer(uber::glsl450::attribute::sk_Normal, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.indices.size() * sizeof(std::uint32_t)), mesh_.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);

  // A float colour buffer and a 24-bit depth buffer, multisampled when asked, resolved into a
  // single-sample float buffer that is read back.
  glGenRenderbuffers(3, renderbuffers_);
  glGenFramebuffers(1, &msaa_fbo_);
  glGenFramebuffers(1, &resolve_fbo_);
  auto storage = [&](GLuint rb, GLenum format, int samples) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples > 0) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, o_.width, o_.height);
    else glRenderbufferStorage(GL_RENDERBUFFER, format, o_.width, o_.height);
  };
  storage(renderbuffers_[0], GL_RGBA32F, o_.samples);
  storage(renderbuffers_[1], GL_DEPTH_COMPONENT24, o_.samples);
  storage(renderbuffers_[2], GL_RGBA32F, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) error_ = "the drawing framebuffer is incomplete";
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[2]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) error_ = "the resolve framebuffer is incomplete";
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!legacy_) glGenBuffers(4, ubos_);
}

Renderer::~Renderer() {
  if (program_) glDeleteProgram(program_);
  glDeleteBuffers(3, buffers_);
  if (ubos_[0]) glDeleteBuffers(4, ubos_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteFramebuffers(1, &msaa_fbo_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(3, renderbuffers_);
}

bool Renderer::load_program(std::string_view vertex, std::string_view fragment, std::string* log) {
  log->clear();
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, log), fs = compile(GL_FRAGMENT_SHADER, fragment, log);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return false;
  }
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0, len = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::string l(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
    glGetProgramInfoLog(p, len, nullptr, l.data());
    *log = "link: " + std::string(l.c_str());
    glDeleteProgram(p);
    return false;
  }
  if (!legacy_ && !uber::glsl450::bindings_in_source)
    for (const auto& b : uber::glsl450::blocks) {
      GLuint index = glGetUniformBlockIndex(p, b.name);
      if (index != GL_INVALID_INDEX) glUniformBlockBinding(p, index, b.binding);
    }
  if (program_) glDeleteProgram(program_);
  program_ = p;
  return true;
}

// 1.20: gl_LightSource[0] and gl_FrontMaterial come from the fixed-function state. Light
// positions are given in eye space, so they are set under an identity modelview (GL
// transforms a light position by the modelview current at glLightfv).
void Renderer::set_state_legacy() const {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_AMBIENT, glm::value_ptr(o_.light_ambient));
  glLightfv(GL_LIGHT0, GL_DIFFUSE, glm::value_ptr(o_.light_diffuse));
  glLightfv(GL_LIGHT0, GL_SPECULAR, glm::value_ptr(o_.light_specular));
  glLightfv(GL_LIGHT0, GL_POSITION, glm::value_ptr(o_.light_position));
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(o_.material_emission));
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(o_.material_ambient));
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(o_.material_diffuse));
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(o_.material_specular));
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, o_.shininess);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(o_.light_model_ambient));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(xf_.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(xf_.modelview));
  // The selectors and parameters stay loose uniforms in 1.20 (the header lists them).
  auto set_int = [&](const char* name, int v) { glUniform1i(glGetUniformLocation(program_, name), v); };
  auto set_float = [&](const char* name, float v) { glUniform1f(glGetUniformLocation(program_, name), v); };
  set_int("sk_diffuse_model", static_cast<int>(value_of<uber::DiffuseModel>(uber::diffuse_model_values, o_.diffuse)));
  set_int("sk_specular_model", static_cast<int>(value_of<uber::SpecularModel>(uber::specular_model_values, o_.specular)));
  set_float("sk_roughness", o_.roughness);
  set_float("sk_F0", o_.f0);
  set_float("sk_nu", o_.nu);
  set_float("sk_nv", o_.nv);
}

// 4.50: the header's std140 structs, filled and uploaded whole, one buffer per block.
void Renderer::set_state_blocks() const {
  namespace u = uber::glsl450;
  u::sk_LightBlock light{};  // light 1 stays black, as GL_LIGHT1 is by default
  u::sk_LightSourceParameters& l = light.sk_LightSource[0];
  copy4(l.ambient, o_.light_ambient);
  copy4(l.diffuse, o_.light_diffuse);
  copy4(l.specular, o_.light_specular);
  copy4(l.position, o_.light_position);
  // The half vector as the fixed pipeline defines it for an infinite viewer.
  copy4(l.halfVector, glm::vec4(glm::normalize(glm::vec3(o_.light_position) + glm::vec3(0, 0, 1)), 0));
  l.spotCutoff = 180.0f;  // GL's defaults: no spot, no attenuation
  l.spotCosCutoff = -1.0f;
  l.constantAttenuation = 1.0f;

  u::sk_MaterialBlock material{};
  copy4(material.sk_FrontMaterial.emission, o_.material_emission);
  copy4(material.sk_FrontMaterial.ambient, o_.material_ambient);
  copy4(material.sk_FrontMaterial.diffuse, o_.material_diffuse);
  copy4(material.sk_FrontMaterial.specular, o_.material_specular);
  material.sk_FrontMaterial.shininess = o_.shininess;
  copy4(material.sk_LightModel.ambient, o_.light_model_ambient);

  u::sk_TransformBlock transform{};
  copy_mat4(transform.sk_ModelViewMatrix, xf_.modelview);
  copy_mat4(transform.sk_ProjectionMatrix, xf_.projection);
  copy_mat4(transform.sk_ModelViewProjectionMatrix, xf_.mvp());
  copy_mat3(transform.sk_NormalMatrix, xf_.normal_matrix());

  u::sk_ParamBlock params{};
  params.sk_diffuse_model = static_cast<std::int32_t>(value_of<uber::DiffuseModel>(uber::diffuse_model_values, o_.diffuse));
  params.sk_specular_model = static_cast<std::int32_t>(value_of<uber::SpecularModel>(uber::specular_model_values, o_.specular));
  params.sk_roughness = o_.roughness;
  params.sk_F0 = o_.f0;
  params.sk_nu = o_.nu;
  params.sk_nv = o_.nv;

  auto upload = [&](int i, unsigned binding, const void* data, std::size_t size) {
    glBindBuffer(GL_UNIFORM_BUFFER, ubos_[i]);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(size), data, GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, binding, ubos_[i]);
  };
  upload(0, u::binding::sk_LightBlock, &light, sizeof light);
  upload(1, u::binding::sk_MaterialBlock, &material, sizeof material);
  upload(2, u::binding::sk_TransformBlock, &transform, sizeof transform);
  upload(3, u::binding::sk_ParamBlock, &params, sizeof params);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

bool Renderer::draw(std::string* error) {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glViewport(0, 0, o_.width, o_.height);
  glClearColor(o_.background.r, o_.background.g, o_.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(program_);
  if (legacy_) set_state_legacy();
  else set_state_blocks();
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh_.indices.size()), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, o_.width, o_.height, 0, 0, o_.width, o_.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char b[64];
    std::snprintf(b, sizeof b, "GL error 0x%04x while drawing", e);
    *error = b;
    return false;
  }
  return true;
}

Image Renderer::read_image() const {
  Image img;
  img.width = o_.width;
  img.height = o_.height;
  img.rgba.resize(static_cast<std::size_t>(o_.width) * o_.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, o_.width, o_.height, GL_RGBA, GL_FLOAT, img.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return img;
}

void Renderer::show_in_window(int width, int height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, o_.width, o_.height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace engine
