// Stripped programs draw the same image as the full ones, bit for bit, on llvmpipe: OSMesa
// for desktop targets, EGL GLES for ES. Every active uniform is set the same way for both:
// the light and material state through ShadingState, the package's parameters by name, and
// the uber-programs' model selectors over every diffuse x specular pair.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <set>

#include "gl/context.h"
#include "render/draw.h"
#include "strip_support.h"
#include "validate/glslang_check.h"

namespace sk::test {
namespace {

ShadingState scene() {
  ShadingState s;
  LightState key, fill;
  key.ambient = {0.05f, 0.05f, 0.05f, 1};
  key.diffuse = {0.9f, 0.8f, 0.7f, 1};
  key.specular = {0.6f, 0.6f, 0.6f, 1};
  key.position = glm::vec4(glm::normalize(glm::vec3(0.4f, 0.6f, 1.0f)), 0.0f);
  fill.diffuse = {0.2f, 0.3f, 0.5f, 1};
  fill.position = {-2.0f, 1.0f, 1.0f, 1.0f};
  s.lights = {key, fill};
  s.material.ambient = {0.2f, 0.2f, 0.25f, 1};
  s.material.diffuse = {0.7f, 0.5f, 0.4f, 1};
  s.material.specular = {0.5f, 0.5f, 0.5f, 1};
  s.material.emission = {0.01f, 0.02f, 0.0f, 1};
  s.material.shininess = 24;
  s.light_model_ambient = {0.1f, 0.1f, 0.1f, 1};
  s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.2f));
  s.projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 10.0f);
  return s;
}

std::unique_ptr<gl::Context> context_for(const Target& t) {
  gl::ContextRequest rq;
  if (t.es) rq = {gl::Backend::EGL, gl::Profile::ES, 3, 0, -1};
  else rq.profile = t.legacy_builtins() ? gl::Profile::Compatibility : gl::Profile::Core;
  std::string err;
  auto c = gl::create_context(rq, &err);
  EXPECT_TRUE(c) << gl::describe(rq) << ": " << err;
  return c;
}

// One state per frame: the parameters every program gets, and the selector pairs where the
// program has selectors.
std::vector<ShadingState> frames(const std::set<std::string>& active) {
  ShadingState base = scene();
  const std::pair<const char*, float> params[] = {{"sk_roughness", 0.3f}, {"sk_F0", -1.0f}, {"sk_nu", 100.0f}, {"sk_nv", 1000.0f}};
  for (const auto& [name, value] : params)
    if (active.count(name)) base.uniforms_f[name] = {value};
  const bool d = active.count("sk_diffuse_model") > 0, s = active.count("sk_specular_model") > 0;
  std::vector<ShadingState> out;
  for (int dm = 0; dm < (d ? 4 : 1); ++dm)
    for (int sm = 0; sm < (s ? 6 : 1); ++sm) {
      ShadingState st = base;
      if (d) st.uniforms_i["sk_diffuse_model"] = {dm};
      if (s) st.uniforms_i["sk_specular_model"] = {sm};
      out.push_back(st);
    }
  return out;
}

TEST(stripRender, StrippedProgramsDrawTheSameImages) {
  Mesh sphere = make_sphere(32, 16);
  RenderTarget rt;
  rt.width = rt.height = 40;
  int compared = 0;
  for (const auto& p : stripped_programs()) {
    SCOPED_TRACE(p.program + " " + p.target.name());
    auto ctx = context_for(p.target);
    ASSERT_TRUE(ctx);
    std::vector<StageText> st;
    for (const auto& v : p.full) st.push_back({v.stage, &v.text_plain, &v.map, "stage"});
    auto names = glslang_active_uniforms(p.target, st);
    const std::set<std::string> active(names.begin(), names.end());
    const bool legacy = p.target.legacy_builtins();
    for (const ShadingState& s : frames(active)) {
      Image full, stripped;
      std::string err;
      ASSERT_TRUE(render_with_program(*ctx, p.full[0].text_plain, p.full[1].text_plain, legacy, sphere, s, rt, &full, &err)) << err;
      ASSERT_TRUE(render_with_program(*ctx, p.stripped[0].text_plain, p.stripped[1].text_plain, legacy, sphere, s, rt,
                                      &stripped, &err))
          << err;
      ASSERT_EQ(full.rgba.size(), stripped.rgba.size());
      EXPECT_FALSE(has_nan(full));
      EXPECT_TRUE(full.rgba == stripped.rgba) << "largest difference " << max_channel_difference(full, stripped);
      float lit = 0;
      for (std::size_t i = 0; i < full.rgba.size(); i += 4) lit = std::max(lit, full.rgba[i]);
      EXPECT_GT(lit, 0.05f);  // the sphere is drawn and lit
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4 * 5 + 5 * 24);  // one frame each, the uber-program 24 (its selector pairs)
}

}  // namespace
}  // namespace sk::test
