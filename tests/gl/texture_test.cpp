// RGBA32F input textures come back bit-exactly through texelFetch (450) and texture2D at
// texel centres (120, compatibility context, quad without a VAO).
#include <gtest/gtest.h>

#include "gl/quad.h"
#include "gl/texture.h"
#include "test_util.h"

namespace sk::gl {
namespace {

using test::bits;
using test::from_bits;

// 4x4 RGBA texels of awkward values: fractions, huge, tiny normal, negative zero, +-inf,
// a denormal, pseudo-random bit patterns.
std::vector<float> texels() {
  std::vector<float> v = {0.1f, -0.0f, 3.4028235e38f, 1.17549435e-38f,
                          from_bits(0x7f800000u), from_bits(0xff800000u), from_bits(0x00000003u), -1e-7f};
  std::uint32_t s = 0x12345678u;
  while (v.size() < 4 * 4 * 4) {
    s = s * 1664525u + 1013904223u;
    std::uint32_t u = s & 0xbfffffffu;  // clear bit 30: finite, never NaN
    v.push_back(from_bits(u));
  }
  return v;
}

int count_mismatches(const std::vector<float>& want, const std::vector<float>& got) {
  int bad = 0;
  for (size_t i = 0; i < want.size() && i < got.size(); ++i) {
    if (bits(want[i]) != bits(got[i]) && bad++ < 8)
      ADD_FAILURE() << "texel component " << i << ": want 0x" << std::hex << bits(want[i])
                    << " got 0x" << bits(got[i]);
  }
  return bad + static_cast<int>(want.size() != got.size());
}

TEST(glTexture, TexelFetch450Exact) {
  SK_GL_CONTEXT_OR_SKIP(ctx, (ContextRequest{Backend::OSMesa, Profile::Core, 4, 5, -1}));
  std::vector<float> data = texels();
  Texture2D tex(ctx->gl());
  ASSERT_TRUE(tex.upload_rgba32f(4, 4, data));
  tex.bind(0);
  std::vector<float> px;
  ASSERT_TRUE(test::draw_fullscreen(*ctx, "450 core",
                                    "#version 450 core\nlayout(location=0) out vec4 c;\n"
                                    "uniform sampler2D tex;\n"
                                    "void main() { c = texelFetch(tex, ivec2(gl_FragCoord.xy), 0); }\n",
                                    4, 4, px, [&](GLuint p) {
                                      ctx->gl().Uniform1i(ctx->gl().GetUniformLocation(p, "tex"), 0);
                                    }));
  EXPECT_EQ(count_mismatches(data, px), 0);
}

TEST(glTexture, Texture2D120AtTexelCentresExact) {
  SK_GL_CONTEXT_OR_SKIP(ctx, (ContextRequest{Backend::OSMesa, Profile::Compatibility, 4, 5, -1}));
  const Functions& gl = ctx->gl();
  std::vector<float> data = texels();
  Texture2D tex(gl);
  ASSERT_TRUE(tex.upload_rgba32f(4, 4, data));
  tex.bind(0);
  BuildResult b = build_program(
      gl, {{GL_VERTEX_SHADER, test::passthrough_vertex("120")},
           {GL_FRAGMENT_SHADER,
            "#version 120\nuniform sampler2D tex;\n"
            "void main() { gl_FragColor = texture2D(tex, gl_FragCoord.xy / 4.0); }\n"}},
      true);
  ASSERT_TRUE(b.ok) << b.compile_logs[1] << b.link_log;
  GLint loc = gl.GetAttribLocation(b.program, "pos");
  ASSERT_GE(loc, 0);
  FullscreenQuad quad(gl, static_cast<GLuint>(loc), /*use_vao=*/false);
  Framebuffer fb(gl, 4, 4);
  ASSERT_TRUE(fb.ok()) << fb.error();
  fb.bind();
  gl.UseProgram(b.program);
  gl.Uniform1i(gl.GetUniformLocation(b.program, "tex"), 0);
  quad.draw();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::vector<float> px;
  ASSERT_TRUE(fb.read_rgba32f(px));
  EXPECT_EQ(count_mismatches(data, px), 0);
  gl.UseProgram(0);
  gl.DeleteProgram(b.program);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace sk::gl
