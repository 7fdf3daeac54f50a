// Fixed-function state set with glLightfv / glMaterialfv reaches the GLSL 1.20 built-ins
// (gl_LightSource, gl_FrontMaterial) in a compatibility context, unclamped and exact.
#include <gtest/gtest.h>

#include "test_util.h"

namespace sk::gl {
namespace {

const ContextRequest kCompat{Backend::OSMesa, Profile::Compatibility, 4, 5, -1};

TEST(glFixedFunction, LightTimesMaterialDiffuse) {
  SK_GL_CONTEXT_OR_SKIP(ctx, kCompat);
  const Functions& gl = ctx->gl();
  ASSERT_NE(gl.Lightfv, nullptr);
  ASSERT_NE(gl.Materialfv, nullptr);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  const float light[4] = {0.5f, 0.25f, 2.0f, 1.0f};
  const float material[4] = {0.75f, 4.0f, 0.375f, 0.5f};
  gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, light);
  gl.Materialfv(GL_FRONT, GL_DIFFUSE, material);
  ASSERT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::vector<float> px;
  ASSERT_TRUE(test::draw_fullscreen(
      *ctx, "120",
      "#version 120\n"
      "void main() { gl_FragColor = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse; }\n",
      4, 4, px));
  for (size_t i = 0; i < px.size(); i += 4) {
    for (int c = 0; c < 4; ++c)
      ASSERT_EQ(px[i + static_cast<size_t>(c)], light[c] * material[c]) << "pixel " << i / 4 << " c " << c;
  }
  EXPECT_EQ(px[1], 1.0f);   // 0.25 * 4
  EXPECT_EQ(px[2], 0.75f);  // 2 * 0.375: the light value above 1 is not clamped
}

TEST(glFixedFunction, LightPositionUsesModelview) {
  SK_GL_CONTEXT_OR_SKIP(ctx, kCompat);
  const Functions& gl = ctx->gl();
  gl.MatrixMode(GL_MODELVIEW);
  const float translate[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1};
  gl.LoadMatrixf(translate);
  const float pos[4] = {1.0f, 2.0f, 3.0f, 1.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  gl.LoadIdentity();
  std::vector<float> px;
  ASSERT_TRUE(test::draw_fullscreen(
      *ctx, "120", "#version 120\nvoid main() { gl_FragColor = gl_LightSource[0].position; }\n",
      2, 2, px));
  EXPECT_EQ(px[0], 11.0f);
  EXPECT_EQ(px[1], 22.0f);
  EXPECT_EQ(px[2], 33.0f);
  EXPECT_EQ(px[3], 1.0f);
}

TEST(glFixedFunction, CoreContextHasNoFixedFunction) {
  SK_GL_CONTEXT_OR_SKIP(ctx, (ContextRequest{Backend::OSMesa, Profile::Core, 4, 5, -1}));
  const Functions& gl = ctx->gl();
  while (gl.GetError() != GL_NO_ERROR) {
  }
  if (gl.MatrixMode) {
    gl.MatrixMode(GL_MODELVIEW);  // a stub: the core context rejects it
    EXPECT_NE(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

}  // namespace
}  // namespace sk::gl
