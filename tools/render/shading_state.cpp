#include "render/shading_state.h"

#include <fmt/format.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace sk {

namespace {

void uniform4(const gl::Functions& g, GLuint p, const std::string& name, const glm::vec4& v) {
  GLint loc = g.GetUniformLocation(p, name.c_str());
  if (loc >= 0) g.Uniform4fv(loc, 1, glm::value_ptr(v));
}

void legacy_state(const gl::Functions& g, const ShadingState& s) {
  // Light positions are given in eye space: set them under an identity modelview (the
  // fixed pipeline transforms a position by the modelview current at glLightfv).
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
  for (std::size_t i = 0; i < s.lights.size() && i < 8; ++i) {
    GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
    const LightState& L = s.lights[i];
    g.Lightfv(l, GL_AMBIENT, glm::value_ptr(L.ambient));
    g.Lightfv(l, GL_DIFFUSE, glm::value_ptr(L.diffuse));
    g.Lightfv(l, GL_SPECULAR, glm::value_ptr(L.specular));
    g.Lightfv(l, GL_POSITION, glm::value_ptr(L.position));
    g.Lightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
    g.Lightf(l, GL_LINEAR_ATTENUATION, 0.0f);
    g.Lightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
  }
  const MaterialState& m = s.material;
  g.Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(m.emission));
  g.Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(m.ambient));
  g.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(m.diffuse));
  g.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(m.specular));
  g.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
  g.LightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(s.light_model_ambient));
  g.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);  // infinite viewer
  g.MatrixMode(GL_PROJECTION);
  g.LoadMatrixf(glm::value_ptr(s.projection));
  g.MatrixMode(GL_MODELVIEW);
  g.LoadMatrixf(glm::value_ptr(s.modelview));
}

}  // namespace

void apply_fixed_function(const gl::Functions& g, const ShadingState& s) {
  legacy_state(g, s);
  g.Enable(GL_LIGHTING);
  for (std::size_t i = 0; i < s.lights.size() && i < 8; ++i) g.Enable(static_cast<GLenum>(GL_LIGHT0 + i));
  g.ShadeModel(GL_SMOOTH);
}

bool apply_shading_state(const gl::Functions& g, GLuint p, bool legacy, const ShadingState& s,
                         std::string* error) {
  if (legacy) {
    legacy_state(g, s);
  } else {
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      const LightState& L = s.lights[i];
      std::string b = fmt::format("sk_LightSource[{}].", i);
      uniform4(g, p, b + "ambient", L.ambient);
      uniform4(g, p, b + "diffuse", L.diffuse);
      uniform4(g, p, b + "specular", L.specular);
      uniform4(g, p, b + "position", L.position);
      // halfVector as the fixed pipeline defines it for an infinite viewer.
      glm::vec3 h = glm::normalize(glm::vec3(L.position) + glm::vec3(0, 0, 1));
      uniform4(g, p, b + "halfVector", glm::vec4(h, 0));
    }
    const MaterialState& m = s.material;
    uniform4(g, p, "sk_FrontMaterial.emission", m.emission);
    uniform4(g, p, "sk_FrontMaterial.ambient", m.ambient);
    uniform4(g, p, "sk_FrontMaterial.diffuse", m.diffuse);
    uniform4(g, p, "sk_FrontMaterial.specular", m.specular);
    GLint sh = g.GetUniformLocation(p, "sk_FrontMaterial.shininess");
    if (sh >= 0) g.Uniform1f(sh, m.shininess);
    uniform4(g, p, "sk_LightModel.ambient", s.light_model_ambient);
    glm::mat4 mvp = s.projection * s.modelview;
    glm::mat3 nm = glm::inverseTranspose(glm::mat3(s.modelview));
    GLint loc;
    if ((loc = g.GetUniformLocation(p, "sk_ModelViewMatrix")) >= 0) g.UniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(s.modelview));
    if ((loc = g.GetUniformLocation(p, "sk_ProjectionMatrix")) >= 0) g.UniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(s.projection));
    if ((loc = g.GetUniformLocation(p, "sk_ModelViewProjectionMatrix")) >= 0) g.UniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(mvp));
    if ((loc = g.GetUniformLocation(p, "sk_NormalMatrix")) >= 0) g.UniformMatrix3fv(loc, 1, GL_FALSE, glm::value_ptr(nm));
  }
  for (const auto& [name, v] : s.uniforms_f) {
    GLint loc = g.GetUniformLocation(p, name.c_str());
    if (loc < 0) {
      *error = fmt::format("the program has no active uniform '{}'", name);
      return false;
    }
    switch (v.size()) {
      case 1: g.Uniform1f(loc, v[0]); break;
      case 2: g.Uniform2f(loc, v[0], v[1]); break;
      case 3: g.Uniform3f(loc, v[0], v[1], v[2]); break;
      case 4: g.Uniform4f(loc, v[0], v[1], v[2], v[3]); break;
      case 9: g.UniformMatrix3fv(loc, 1, GL_FALSE, v.data()); break;
      case 16: g.UniformMatrix4fv(loc, 1, GL_FALSE, v.data()); break;
      default: *error = fmt::format("uniform '{}': {} values", name, v.size()); return false;
    }
  }
  for (const auto& [name, v] : s.uniforms_i) {
    GLint loc = g.GetUniformLocation(p, name.c_str());
    if (loc < 0) {
      *error = fmt::format("the program has no active uniform '{}'", name);
      return false;
    }
    if (v.size() == 1) g.Uniform1i(loc, v[0]);
    else if (v.size() == 2) g.Uniform2i(loc, v[0], v[1]);
    else { *error = fmt::format("uniform '{}': {} values", name, v.size()); return false; }
  }
  return true;
}

}  // namespace sk
