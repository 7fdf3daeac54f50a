// Context creation on OSMesa and EGL surfaceless: versions, profiles, clear errors.
#include <gtest/gtest.h>

#include "gl/context.h"
#include "gl/dynlib.h"
#include "test_util.h"

namespace sk::gl {
namespace {

ContextRequest osmesa(Profile p, int major = 4, int minor = 5) {
  return {Backend::OSMesa, p, major, minor, -1};
}
ContextRequest egl(Profile p, int major, int minor, int device = -1) {
  return {Backend::EGL, p, major, minor, device};
}

TEST(glContext, OSMesaCompat45) {
  SK_GL_CONTEXT_OR_SKIP(ctx, osmesa(Profile::Compatibility));
  EXPECT_NE(ctx->version().find("4.5"), std::string::npos) << ctx->version();
  EXPECT_NE(ctx->version().find("Compatibility"), std::string::npos) << ctx->version();
  EXPECT_EQ(ctx->major(), 4);
  EXPECT_EQ(ctx->minor(), 5);
  EXPECT_NE(ctx->glsl_version().find("4.50"), std::string::npos) << ctx->glsl_version();
  EXPECT_FALSE(ctx->renderer().empty());
  EXPECT_EQ(ctx->backend(), Backend::OSMesa);
  EXPECT_EQ(ctx->profile(), Profile::Compatibility);
  EXPECT_TRUE(ctx->has_extension("GL_ARB_texture_float"));
  EXPECT_FALSE(ctx->has_extension("GL_SK_no_such_extension"));
  EXPECT_NE(ctx->gl().Lightfv, nullptr);
  GLint mask = 0;
  ctx->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_EQ(mask, GL_CONTEXT_COMPATIBILITY_PROFILE_BIT);
}

TEST(glContext, OSMesaCore45) {
  SK_GL_CONTEXT_OR_SKIP(ctx, osmesa(Profile::Core));
  EXPECT_NE(ctx->version().find("4.5"), std::string::npos) << ctx->version();
  EXPECT_EQ(ctx->profile(), Profile::Core);
  EXPECT_TRUE(ctx->gl().core);
  GLint mask = 0;
  ctx->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_EQ(mask, GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_GT(ctx->extensions().size(), 50u);
}

TEST(glContext, OSMesaRejectsES) {
  std::string error;
  auto ctx = create_context(osmesa(Profile::ES, 3, 0), &error);
  EXPECT_EQ(ctx, nullptr);
  EXPECT_NE(error.find("no OpenGL ES"), std::string::npos) << error;
}

TEST(glContext, AbsurdVersionFailsCleanly) {
  for (Profile p : {Profile::Compatibility, Profile::Core}) {
    std::string error;
    auto ctx = create_context(osmesa(p, 9, 9), &error);
    EXPECT_EQ(ctx, nullptr);
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_NE(error.find("9.9"), std::string::npos) << error;
  }
  std::string error;
  EXPECT_EQ(create_context(osmesa(Profile::Core, 4, 6), &error), nullptr);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(create_context(osmesa(Profile::Core, 0, 0), &error), nullptr);
  EXPECT_FALSE(error.empty());
}

// The runner asks each target for the lowest version it needs (120: 3.0 compatibility, 150+:
// 3.2+ core); drivers answer with their highest version of the profile.
TEST(glContext, LowestVersionsAreGranted) {
  SK_GL_CONTEXT_OR_SKIP(compat, osmesa(Profile::Compatibility, 3, 0));
  EXPECT_GE(compat->major() * 10 + compat->minor(), 30) << compat->version();
  EXPECT_NE(compat->gl().Lightfv, nullptr);
  compat.reset();
  SK_GL_CONTEXT_OR_SKIP(core, osmesa(Profile::Core, 3, 2));
  EXPECT_GE(core->major() * 10 + core->minor(), 32) << core->version();
  GLint mask = 0;
  core->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_EQ(mask, GL_CONTEXT_CORE_PROFILE_BIT);
}

// A version beyond the driver: one line that ends with what the driver does offer.
TEST(glContext, RefusedVersionSaysWhatTheDriverOffers) {
  for (auto rq : {osmesa(Profile::Core, 4, 6), egl(Profile::Core, 4, 7)}) {
    std::string error;
    EXPECT_EQ(create_context(rq, &error), nullptr);
    if (rq.backend == Backend::EGL && test::egl_environment_missing(error)) continue;
    EXPECT_NE(error.find("; the driver ("), std::string::npos) << error;
    EXPECT_NE(error.find("offers at most \""), std::string::npos) << error;
    EXPECT_NE(error.find("Core Profile"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(glContext, TwoOSMesaContextsSwitch) {
  SK_GL_CONTEXT_OR_SKIP(compat, osmesa(Profile::Compatibility));
  SK_GL_CONTEXT_OR_SKIP(core, osmesa(Profile::Core));
  for (int round = 0; round < 3; ++round) {
    for (Context* c : {compat.get(), core.get()}) {
      ASSERT_TRUE(c->make_current());
      GLint mask = 0;
      c->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
      EXPECT_EQ(mask, c->profile() == Profile::Core ? GL_CONTEXT_CORE_PROFILE_BIT
                                                    : GL_CONTEXT_COMPATIBILITY_PROFILE_BIT);
    }
  }
}

TEST(glContext, EglSurfacelessCore45) {
  SK_GL_CONTEXT_OR_SKIP(ctx, egl(Profile::Core, 4, 5));
  EXPECT_NE(ctx->version().find("4.5"), std::string::npos) << ctx->version();
  EXPECT_EQ(ctx->backend(), Backend::EGL);
  GLint mask = 0;
  ctx->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_EQ(mask, GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(ctx->renderer().empty());
}

TEST(glContext, EglSurfacelessCompat45) {
  SK_GL_CONTEXT_OR_SKIP(ctx, egl(Profile::Compatibility, 4, 5));
  EXPECT_NE(ctx->version().find("Compatibility"), std::string::npos) << ctx->version();
}

TEST(glContext, EglSurfacelessES30) {
  SK_GL_CONTEXT_OR_SKIP(ctx, egl(Profile::ES, 3, 0));
  EXPECT_NE(ctx->version().find("OpenGL ES 3."), std::string::npos) << ctx->version();
  EXPECT_NE(ctx->glsl_version().find("OpenGL ES GLSL ES 3."), std::string::npos)
      << ctx->glsl_version();
  EXPECT_GE(ctx->major(), 3);
  EXPECT_TRUE(ctx->gl().es);
}

TEST(glContext, EglPbufferFallback) {
  setenv("SHADEKIT_EGL_FORCE_CONFIG", "1", 1);
  std::string error;
  auto ctx = create_context(egl(Profile::Core, 4, 5), &error);
  unsetenv("SHADEKIT_EGL_FORCE_CONFIG");
  if (!ctx && test::egl_environment_missing(error)) GTEST_SKIP() << error;
  ASSERT_NE(ctx, nullptr) << error;
  EXPECT_NE(ctx->version().find("4.5"), std::string::npos);
}

TEST(glContext, EglBadRequestsFailCleanly) {
  std::string error;
  EXPECT_EQ(create_context(egl(Profile::Core, 9, 9), &error), nullptr);
  if (test::egl_environment_missing(error)) GTEST_SKIP() << error;
  EXPECT_NE(error.find("eglCreateContext failed"), std::string::npos) << error;
  EXPECT_EQ(create_context(egl(Profile::ES, 4, 0), &error), nullptr);
  EXPECT_NE(error.find("ES 2.x and 3.x"), std::string::npos) << error;
  EXPECT_EQ(create_context(egl(Profile::Core, 4, 5, 9999), &error), nullptr);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(glContext, OSMesaAndEglInOneProcess) {
  SK_GL_CONTEXT_OR_SKIP(a, osmesa(Profile::Compatibility));
  SK_GL_CONTEXT_OR_SKIP(b, egl(Profile::Core, 4, 5));
  for (int round = 0; round < 3; ++round) {
    for (Context* c : {a.get(), b.get()}) {
      ASSERT_TRUE(c->make_current());
      GLint mask = 0;
      c->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
      EXPECT_EQ(mask, c->profile() == Profile::Core ? GL_CONTEXT_CORE_PROFILE_BIT
                                                    : GL_CONTEXT_COMPATIBILITY_PROFILE_BIT)
          << describe(c->request()) << " round " << round;
    }
  }
  // Destroying the EGL context must not cut the OSMesa context's dispatch.
  ASSERT_TRUE(a->make_current());
  b.reset();
  GLint mask = 0;
  a->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_EQ(mask, GL_CONTEXT_COMPATIBILITY_PROFILE_BIT);
  std::vector<float> px;
  ASSERT_TRUE(test::draw_fullscreen(*a, "120",
                                    "#version 120\nvoid main() { gl_FragColor = vec4(0.5, 2.0, -1.0, 3.0); }\n",
                                    2, 2, px));
  EXPECT_EQ(px[0], 0.5f);
  EXPECT_EQ(px[3], 3.0f);
}

TEST(glContext, EglDevice0) {
  std::string error;
  auto ctx = create_context(egl(Profile::Core, 4, 5, 0), &error);
  if (!ctx && (test::egl_environment_missing(error) ||
               error.find("does not exist") != std::string::npos ||
               error.find("no devices") != std::string::npos))
    GTEST_SKIP() << error;
  ASSERT_NE(ctx, nullptr) << error;  // Mesa lists its software device (llvmpipe) as device 0
  EXPECT_NE(ctx->version().find("Core"), std::string::npos) << ctx->version();
}

TEST(glContext, MissingLibraryIsAnError) {
  std::string error;
  void* h = detail::open_library({"libSkNoSuchGL.so.1", "libSkNoSuchGL.so"}, &error);
  EXPECT_EQ(h, nullptr);
  EXPECT_NE(error.find("cannot load libSkNoSuchGL.so.1"), std::string::npos) << error;
  EXPECT_NE(error.find("libSkNoSuchGL.so:"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(glContext, Describe) {
  EXPECT_EQ(describe(osmesa(Profile::Core)), "OSMesa OpenGL 4.5 core");
  EXPECT_EQ(describe(egl(Profile::ES, 3, 0)), "EGL surfaceless OpenGL ES 3.0");
  EXPECT_EQ(describe(egl(Profile::Compatibility, 4, 6, 1)), "EGL device 1 OpenGL 4.6 compatibility");
  EXPECT_GT(function_count(), 100);
}

}  // namespace
}  // namespace sk::gl
