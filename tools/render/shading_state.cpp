#include "render/shading_state.h"

#include <fmt/format.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <set>

namespace sk {

namespace {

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

BlockValues shading_values(const ShadingState& s) {
  BlockValues v;
  auto vec4 = [](const glm::vec4& x) { return std::vector<float>{x.x, x.y, x.z, x.w}; };
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const LightState& L = s.lights[i];
    std::string b = fmt::format("sk_LightSource[{}].", i);
    v.floats[b + "ambient"] = vec4(L.ambient);
    v.floats[b + "diffuse"] = vec4(L.diffuse);
    v.floats[b + "specular"] = vec4(L.specular);
    v.floats[b + "position"] = vec4(L.position);
    // halfVector as the fixed pipeline defines it for an infinite viewer.
    glm::vec3 h = glm::normalize(glm::vec3(L.position) + glm::vec3(0, 0, 1));
    v.floats[b + "halfVector"] = vec4(glm::vec4(h, 0));
  }
  const MaterialState& m = s.material;
  v.floats["sk_FrontMaterial.emission"] = vec4(m.emission);
  v.floats["sk_FrontMaterial.ambient"] = vec4(m.ambient);
  v.floats["sk_FrontMaterial.diffuse"] = vec4(m.diffuse);
  v.floats["sk_FrontMaterial.specular"] = vec4(m.specular);
  v.floats["sk_FrontMaterial.shininess"] = {m.shininess};
  v.floats["sk_LightModel.ambient"] = vec4(s.light_model_ambient);
  glm::mat4 mvp = s.projection * s.modelview;
  glm::mat3 nm = glm::inverseTranspose(glm::mat3(s.modelview));
  auto mat = [](const float* p, int n) { return std::vector<float>(p, p + n); };
  v.floats["sk_ModelViewMatrix"] = mat(glm::value_ptr(s.modelview), 16);
  v.floats["sk_ProjectionMatrix"] = mat(glm::value_ptr(s.projection), 16);
  v.floats["sk_ModelViewProjectionMatrix"] = mat(glm::value_ptr(mvp), 16);
  v.floats["sk_NormalMatrix"] = mat(glm::value_ptr(nm), 9);
  return v;
}

bool apply_shading_state(const gl::Functions& g, GLuint p, bool legacy, const ShadingState& s,
                         std::string* error, UniformBuffers* buffers) {
  std::set<std::string> in_blocks;
  const bool blocks = has_uniform_blocks(g, p);
  // The mirrored state by GL name, for blocks and loose uniforms alike (1.20 reads the
  // fixed-function state instead).
  BlockValues v;
  if (blocks || !legacy) v = shading_values(s);
  if (blocks) {
    if (!buffers) {
      *error = "the program has uniform blocks: its draw needs buffers for them";
      return false;
    }
    BlockValues all = v;
    all.floats.insert(s.uniforms_f.begin(), s.uniforms_f.end());
    all.ints.insert(s.uniforms_i.begin(), s.uniforms_i.end());
    if (!upload_uniform_blocks(g, p, all, buffers, &in_blocks, error)) return false;
  }
  if (legacy) {
    legacy_state(g, s);
  } else {
    // Loose uniforms by name; a name the program lacks (or holds in a block) is skipped.
    for (const auto& [name, x] : v.floats) {
      GLint loc = g.GetUniformLocation(p, name.c_str());
      if (loc < 0) continue;
      if (x.size() == 4) g.Uniform4fv(loc, 1, x.data());
      else if (x.size() == 1) g.Uniform1f(loc, x[0]);
      else if (x.size() == 9) g.UniformMatrix3fv(loc, 1, GL_FALSE, x.data());
      else if (x.size() == 16) g.UniformMatrix4fv(loc, 1, GL_FALSE, x.data());
    }
  }
  for (const auto& [name, v] : s.uniforms_f) {
    if (in_blocks.count(name)) continue;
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
    if (in_blocks.count(name)) continue;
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
