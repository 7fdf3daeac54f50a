// A full-screen quad into an RGBA32F FBO reads back bit-exactly (normal, huge, denormal,
// +-inf, NaN), on each backend; plus RGBA8 and multisampled framebuffers.
#include <gtest/gtest.h>

#include <cstring>

#include "gl/quad.h"
#include "test_util.h"

namespace sk::gl {
namespace {

using test::bits;

struct Case {
  const char* name;
  ContextRequest request;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }  // readable ctest names

class glRender : public ::testing::TestWithParam<Case> {};

// Even columns: vec4(0.5, -3.25, 1e30, 7.0); odd columns: denormal, +inf, -inf, NaN by bits.
const char* kSpecialFs = R"(#version 450 core
layout(location = 0) out vec4 color;
uniform uvec4 u_bits;
void main() {
  if ((int(gl_FragCoord.x) & 1) == 0)
    color = vec4(0.5, -3.25, 1e30, 7.0);
  else if (int(gl_FragCoord.y) < 8)
    color = uintBitsToFloat(uvec4(0x00000001u, 0x7f800000u, 0xff800000u, 0x7fc00000u));
  else
    color = uintBitsToFloat(u_bits);  // same patterns through a uniform (no constant folding)
}
)";

TEST_P(glRender, SpecialFloatsBitExact) {
  SK_GL_CONTEXT_OR_SKIP(ctx, GetParam().request);
  std::vector<float> px;
  ASSERT_TRUE(test::draw_fullscreen(*ctx, "450 core", kSpecialFs, 16, 16, px, [&](GLuint p) {
    ctx->gl().Uniform4ui(ctx->gl().GetUniformLocation(p, "u_bits"), 0x00000001u, 0x7f800000u,
                         0xff800000u, 0x7fc00000u);
  }));
  ASSERT_EQ(px.size(), 16u * 16u * 4u);
  const float even[4] = {0.5f, -3.25f, 1e30f, 7.0f};
  const std::uint32_t odd[4] = {0x00000001u, 0x7f800000u, 0xff800000u, 0x7fc00000u};
  int mismatches = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float* p = &px[static_cast<size_t>((y * 16 + x) * 4)];
      for (int c = 0; c < 4; ++c) {
        std::uint32_t want = (x & 1) == 0 ? bits(even[c]) : odd[c];
        if (bits(p[c]) != want && mismatches++ < 8)
          ADD_FAILURE() << "pixel " << x << "," << y << " channel " << c << ": got 0x"
                        << std::hex << bits(p[c]) << " want 0x" << want;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(std::memcmp(&px[0], even, sizeof even), 0);
}

TEST_P(glRender, Rgba8AndClearReadback) {
  SK_GL_CONTEXT_OR_SKIP(ctx, GetParam().request);
  const Functions& gl = ctx->gl();
  Framebuffer fb(gl, 4, 2, ColorFormat::RGBA8, true);
  ASSERT_TRUE(fb.ok()) << fb.error();
  fb.bind();
  gl.ClearColor(1.0f, 0.0f, 0.5f, 0.25f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::vector<std::uint8_t> px;
  ASSERT_TRUE(fb.read_rgba8(px));
  ASSERT_EQ(px.size(), 4u * 2u * 4u);
  for (size_t i = 0; i < px.size(); i += 4) {
    EXPECT_EQ(px[i], 255);
    EXPECT_EQ(px[i + 1], 0);
    EXPECT_EQ(px[i + 2], 128);
    EXPECT_EQ(px[i + 3], 64);
  }
  // Float clear of an RGBA32F target is not clamped.
  Framebuffer ff(gl, 2, 2);
  ASSERT_TRUE(ff.ok()) << ff.error();
  ff.bind();
  gl.ClearColor(-2.5f, 3.0f, 1e20f, 0.125f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  std::vector<float> f;
  ASSERT_TRUE(ff.read_rgba32f(f));
  EXPECT_EQ(f[0], -2.5f);
  EXPECT_EQ(f[1], 3.0f);
  EXPECT_EQ(f[2], 1e20f);
  EXPECT_EQ(f[3], 0.125f);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_P(glRender, MultisampledResolves) {
  SK_GL_CONTEXT_OR_SKIP(ctx, GetParam().request);
  const Functions& gl = ctx->gl();
  FramebufferSpec spec;
  spec.width = spec.height = 8;
  spec.samples = 4;
  spec.depth = true;
  Framebuffer fb(gl, spec);
  ASSERT_TRUE(fb.ok()) << fb.error();
  BuildResult b = build_program(
      gl, {{GL_VERTEX_SHADER, test::passthrough_vertex("450 core")},
           {GL_FRAGMENT_SHADER,
            "#version 450 core\nlayout(location=0) out vec4 c;\n"
            "void main() { c = vec4(0.25, 2.0, -8.0, 1.0); }\n"}},
      true);
  ASSERT_TRUE(b.ok) << b.link_log;
  FullscreenQuad quad(gl, 0);
  fb.bind();
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.UseProgram(b.program);
  quad.draw();
  std::vector<float> px;
  ASSERT_TRUE(fb.read_rgba32f(px));
  for (size_t i = 0; i < px.size(); i += 4) {
    ASSERT_EQ(px[i], 0.25f) << i;
    ASSERT_EQ(px[i + 1], 2.0f) << i;
    ASSERT_EQ(px[i + 2], -8.0f) << i;
  }
  gl.UseProgram(0);
  gl.DeleteProgram(b.program);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Backends, glRender,
    ::testing::Values(Case{"osmesa_core", {Backend::OSMesa, Profile::Core, 4, 5, -1}},
                      Case{"osmesa_compat", {Backend::OSMesa, Profile::Compatibility, 4, 5, -1}},
                      Case{"egl_core", {Backend::EGL, Profile::Core, 4, 5, -1}}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(glRenderES, Es30FloatTarget) {
  SK_GL_CONTEXT_OR_SKIP(ctx, (ContextRequest{Backend::EGL, Profile::ES, 3, 0, -1}));
  std::vector<float> px;
  ASSERT_TRUE(test::draw_fullscreen(*ctx, "300 es",
                                    "#version 300 es\nprecision highp float;\n"
                                    "layout(location=0) out vec4 c;\n"
                                    "void main() { c = vec4(0.5, -3.25, 1e30, 7.0); }\n",
                                    4, 4, px));
  EXPECT_EQ(px[0], 0.5f);
  EXPECT_EQ(px[1], -3.25f);
  EXPECT_EQ(px[2], 1e30f);
  EXPECT_EQ(px[3], 7.0f);
}

}  // namespace
}  // namespace sk::gl
