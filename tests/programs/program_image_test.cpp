// Programs rendered on a sphere: the specialized program (models fixed by -D) renders the
// same image as the uber-program with the matching selector uniforms, for every diffuse x
// specular pair; the 1.20 Gouraud Blinn-Phong program reproduces OpenGL's fixed-function
// lighting (infinite viewer, no attenuation) within 2/255 per channel.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>

#include <set>

#include "generate/variant.h"
#include "manifest/manifest.h"
#include "gl/context.h"
#include "render/draw.h"

namespace sk {
namespace {

const std::filesystem::path kRoot = SHADEKIT_SOURCE_DIR;

std::string variant(const std::string& file, Stage st, const Target& t, const Defines& d) {
  VariantRequest rq;
  rq.source = kRoot / file;
  rq.stage = st;
  rq.target = t;
  rq.include_dirs = {kRoot / "glsl"};
  rq.defines = d;
  Variant v = generate_variant(rq);
  EXPECT_TRUE(v.ok()) << (v.diags.empty() ? "" : format_gcc(v.diags.front()));
  return v.text_plain;
}

ShadingState scene() {
  ShadingState s;
  LightState l;
  l.ambient = {0.05f, 0.05f, 0.05f, 1};
  l.diffuse = {0.9f, 0.8f, 0.7f, 1};
  l.specular = {0.6f, 0.6f, 0.6f, 1};
  l.position = glm::vec4(glm::normalize(glm::vec3(0.4f, 0.6f, 1.0f)), 0.0f);
  s.lights = {l};
  s.material.ambient = {0.2f, 0.2f, 0.25f, 1};
  s.material.diffuse = {0.7f, 0.5f, 0.4f, 1};
  s.material.specular = {0.5f, 0.5f, 0.5f, 1};
  s.material.shininess = 24;
  s.light_model_ambient = {0.1f, 0.1f, 0.1f, 1};
  s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.2f));
  s.projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 10.0f);
  return s;
}

std::unique_ptr<gl::Context> context(gl::Profile p) {
  std::string err;
  gl::ContextRequest rq;
  rq.profile = p;
  auto c = gl::create_context(rq, &err);
  EXPECT_TRUE(c) << err;
  return c;
}

struct Pair {
  const char* diffuse;
  int d;
  const char* specular;
  int s;
};

std::vector<Pair> pairs() {
  const char* dn[] = {"SK_DIFFUSE_LAMBERT", "SK_DIFFUSE_OREN_NAYAR", "SK_DIFFUSE_ASHIKHMIN_SHIRLEY", "SK_DIFFUSE_TOON"};
  const char* sn[] = {"SK_SPECULAR_NONE", "SK_SPECULAR_PHONG", "SK_SPECULAR_BLINN_PHONG",
                      "SK_SPECULAR_ASHIKHMIN_SHIRLEY", "SK_SPECULAR_WARD", "SK_SPECULAR_COOK_TORRANCE"};
  std::vector<Pair> out;
  for (int d = 0; d < 4; ++d)
    for (int s = 0; s < 6; ++s) out.push_back({dn[d], d, sn[s], s});
  return out;
}

void set_params(ShadingState& st, const std::set<std::string>& active) {
  // Only the uniforms a program has may be set (a typo must fail, so this is explicit).
  if (active.count("sk_roughness")) st.uniforms_f["sk_roughness"] = {0.3f};
  if (active.count("sk_F0")) st.uniforms_f["sk_F0"] = {-1.0f};
  if (active.count("sk_nu")) st.uniforms_f["sk_nu"] = {100.0f};
  if (active.count("sk_nv")) st.uniforms_f["sk_nv"] = {1000.0f};
}

// The uniforms a program needs, by model.
std::set<std::string> params_of(int d, int s) {
  std::set<std::string> p;
  if (d == 1 || s == 4 || s == 5) p.insert("sk_roughness");
  if (d == 2 || s == 3 || s == 5) p.insert("sk_F0");
  if (s == 3) p.insert("sk_nu"), p.insert("sk_nv");
  return p;
}

class SpecializedMatchesUber : public ::testing::TestWithParam<std::string> {};

TEST_P(SpecializedMatchesUber, EveryPairRendersTheSameImage) {
  const Target t = *parse_target(GetParam());
  auto ctx = context(t.legacy_builtins() ? gl::Profile::Compatibility : gl::Profile::Core);
  ASSERT_TRUE(ctx);
  Mesh sphere = make_sphere(48, 24);
  RenderTarget rt;
  rt.width = rt.height = 96;
  std::string uv = variant("glsl/programs/uber/uber.vert", Stage::Vertex, t, {});
  std::string uf = variant("glsl/programs/uber/uber.frag", Stage::Fragment, t, {});
  for (const Pair& p : pairs()) {
    SCOPED_TRACE(fmt::format("{} + {} on {}", p.diffuse, p.specular, t.name()));
    ShadingState su = scene();
    su.uniforms_i["sk_diffuse_model"] = {p.d};
    su.uniforms_i["sk_specular_model"] = {p.s};
    set_params(su, {"sk_roughness", "sk_F0", "sk_nu", "sk_nv"});
    Image a, b;
    std::string err;
    ASSERT_TRUE(render_with_program(*ctx, uv, uf, t.legacy_builtins(), sphere, su, rt, &a, &err)) << err;
    Defines d = {{"SK_DIFFUSE", p.diffuse}, {"SK_SPECULAR", p.specular}};
    std::string sv = variant("glsl/programs/uber/uber.vert", Stage::Vertex, t, d);
    std::string sf = variant("glsl/programs/uber/uber.frag", Stage::Fragment, t, d);
    EXPECT_EQ(sf.find("uniform int sk_diffuse_model"), std::string::npos);
    EXPECT_EQ(sf.find("uniform int sk_specular_model"), std::string::npos);
    ShadingState ss = scene();
    set_params(ss, params_of(p.d, p.s));
    ASSERT_TRUE(render_with_program(*ctx, sv, sf, t.legacy_builtins(), sphere, ss, rt, &b, &err)) << err;
    EXPECT_FALSE(has_nan(a));
    EXPECT_FALSE(has_nan(b));
    // Same arithmetic in both: the images agree far below one 8-bit step.
    EXPECT_LE(max_channel_difference(a, b), 1e-5);
    // The sphere is lit: some pixel is clearly brighter than the ambient term (0.03 red).
    float brightest = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4) brightest = std::max(brightest, a.rgba[i]);
    EXPECT_GT(brightest, 0.06f);
  }
}

INSTANTIATE_TEST_SUITE_P(programs, SpecializedMatchesUber, ::testing::Values("120", "450"));

TEST(programsGouraud, BlinnPhong120ReproducesFixedFunctionLighting) {
  const Target t = *parse_target("120");
  auto ctx = context(gl::Profile::Compatibility);
  ASSERT_TRUE(ctx);
  Mesh sphere = make_sphere(40, 20);
  RenderTarget rt;
  rt.width = rt.height = 128;
  ShadingState s = scene();
  Image shader, fixed;
  std::string err;
  ASSERT_TRUE(render_with_program(*ctx, variant("glsl/programs/gouraud/gouraud.vert", Stage::Vertex, t, {}),
                                  variant("glsl/programs/gouraud/gouraud.frag", Stage::Fragment, t, {}), true,
                                  sphere, s, rt, &shader, &err))
      << err;
  ASSERT_TRUE(render_fixed_function(*ctx, sphere, s, rt, &fixed, &err)) << err;
  int lit = 0;
  for (std::size_t i = 0; i < fixed.rgba.size(); i += 4) lit += fixed.rgba[i] > 0.2f;
  EXPECT_GT(lit, 2000);  // the sphere covers a good part of the image
  EXPECT_LE(max_channel_difference(shader, fixed), 2.0 / 255.0);
}

}  // namespace
}  // namespace sk
