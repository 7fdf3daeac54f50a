// Shared helpers for the gl_tests: context creation with skip-on-missing-EGL, drawing a
// full-screen quad into a float FBO, float bit patterns.
#pragma once
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/framebuffer.h"
#include "gl/program.h"

namespace sk::gl::test {

inline std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }
inline float from_bits(std::uint32_t u) { return std::bit_cast<float>(u); }

// True when `error` (from create_context) says the EGL environment itself is missing
// (library, platform, display), as opposed to a context-level failure.
bool egl_environment_missing(const std::string& error);

// Vertex shader passing the quad through, for a GLSL "#version" line (e.g. "450 core",
// "120", "300 es"). Attribute "pos" at location 0 (layout where the version allows).
std::string passthrough_vertex(const std::string& version);

// Builds vs+fs (failing the test with the logs on error), draws a full-screen quad into a
// W x H RGBA32F FBO, reads it back. Returns false (with a gtest failure) on any error.
// `setup` runs after glUseProgram, before the draw (set uniforms, bind textures).
bool draw_fullscreen(const Context& ctx, const std::string& version, const std::string& fs,
                     int w, int h, std::vector<float>& out,
                     const std::function<void(GLuint program)>& setup = {});

}  // namespace sk::gl::test

// Creates `var` from request `req`; skips the test when EGL is not available here, fails it
// on any other creation error.
#define SK_GL_CONTEXT_OR_SKIP(var, req)                                                   \
  std::string var##_error;                                                                \
  auto var = ::sk::gl::create_context((req), &var##_error);                               \
  if (!var) {                                                                             \
    if ((req).backend == ::sk::gl::Backend::EGL &&                                        \
        ::sk::gl::test::egl_environment_missing(var##_error))                             \
      GTEST_SKIP() << "EGL not available: " << var##_error;                               \
    FAIL() << "create_context: " << var##_error;                                          \
  }
