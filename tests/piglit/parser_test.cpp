// The .shader_test parser: sections, [require], commands, and malformed files with their line.
#include <gtest/gtest.h>

#include "piglit/shader_test.h"
#include "test_util.h"

using namespace sk::piglit;

namespace {

ParseResult parse(const std::string& text) { return parse_shader_test_text(text, "t.shader_test"); }

const char kGood[] =
    "[require]\nGLSL >= 1.20\nGL >= 3.0\nGL_ARB_foo\n!GL_ARB_bar\nSIZE 32 16\n"
    "GL_MAX_VARYING_COMPONENTS >= 40\n"
    "[vertex shader passthrough]\n[fragment shader]\nvoid main() {}\n"
    "[test]\n# comment\n\nclear color 0 0 0 1\nclear\ndraw rect ortho 0 0 10 10\n"
    "uniform mat2x3 m 1 2 3 4 5 6\nuniform uint u 0xffffffff\nprobe rect rgba (1, 2, 3, 4) (0, 0, 0, 1)\n"
    "relative probe rgb (0.5, 0.5) (1, 0, 0)\ntolerance 0.02\nlink success\n";

}  // namespace

TEST(piglit_parser, ParsesRequireSectionsAndCommands) {
  ParseResult r = parse(kGood);
  ASSERT_TRUE(r.ok) << r.error;
  const ShaderTest& t = r.test;
  EXPECT_EQ(t.glsl.num, 120);
  EXPECT_EQ(t.gl.num, 30);
  ASSERT_EQ(t.extensions.size(), 2u);
  EXPECT_FALSE(t.extensions[0].negate);
  EXPECT_TRUE(t.extensions[1].negate);
  EXPECT_EQ(t.extensions[1].name, "GL_ARB_bar");
  EXPECT_EQ(t.width, 32);
  EXPECT_EQ(t.height, 16);
  ASSERT_EQ(t.limits.size(), 1u);
  ASSERT_EQ(t.shaders.size(), 2u);
  EXPECT_TRUE(t.shaders[0].passthrough);
  ASSERT_EQ(t.commands.size(), 9u);
  EXPECT_TRUE(t.commands[2].ortho);
  EXPECT_EQ(t.commands[3].f.size(), 6u);
  EXPECT_EQ(t.commands[4].i[0], 0xffffffffLL);
  EXPECT_TRUE(t.commands[5].rect);
  EXPECT_EQ(t.commands[5].f.size(), 8u);
  EXPECT_TRUE(t.commands[6].relative);
  EXPECT_EQ(t.commands[6].line, 20);
  EXPECT_TRUE(t.skip_reason.empty());
}

TEST(piglit_parser, ApiFromRequire) {
  EXPECT_EQ(parse("[require]\nGL CORE >= 3.2\n[fragment shader]\n").test.api, Api::Core);
  EXPECT_EQ(parse("[require]\nGL >= 3.2 CORE\n[fragment shader]\n").test.api, Api::Core);
  EXPECT_EQ(parse("[require]\nGLSL ES >= 3.00\n[fragment shader]\n").test.api, Api::ES);
  EXPECT_EQ(parse("[require]\nGL COMPAT >= 3.1\n[fragment shader]\n").test.api, Api::Compat);
  EXPECT_EQ(parse("[require]\nGLSL < 1.30\n[fragment shader]\n").test.glsl.op, Compare::LT);
}

// shader_runner's parse_floats / parse_ints: as many numbers as the command takes, stopping
// at the first non-number; what is left on the line is ignored, a missing value is 0.
TEST(piglit_parser, NumbersAreReadAsShaderRunnerReadsThem) {
  ParseResult r = parse("[require]\nGLSL >= 1.10\n[fragment shader]\nvoid main(){}\n[test]\n"
                        "probe all rgba 0 1 zz 1\n"
                        "probe rgb 1 1 0.5 0.5 0.5 0.5\n"
                        "uniform vec4 arg0 0.5 -1.5 1.5, 0.0\n"
                        "uniform int i 010 # octal, as strtoll base 0 reads it\n"
                        "uniform uint u -1\n"
                        "tolerance 0.05\n");
  ASSERT_TRUE(r.ok) << r.error;
  const auto& c = r.test.commands;
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].f, (std::vector<float>{0, 1, 0, 0}));
  EXPECT_EQ(c[1].f, (std::vector<float>{1, 1, 0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(c[2].f, (std::vector<float>{0.5f, -1.5f, 1.5f, 0}));
  EXPECT_EQ(c[3].i, (std::vector<std::int64_t>{8}));
  EXPECT_EQ(c[4].i, (std::vector<std::int64_t>{0xffffffffLL}));
  EXPECT_EQ(c[5].count, 1);
}

TEST(piglit_parser, TextBeforeTheFirstSectionAndUnknownRequirementsAreIgnored) {
  ParseResult r = parse("/* From section 5.6 of the spec */\n// a note\n[require]\nGLSL >= 1.10\n"
                        "/* built-in functions could be overridden\n*/\n[fragment shader]\n"
                        "\n// leading comment\n#version 110\nvoid main(){}\n[test]\nclear\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.test.skip_reason.empty()) << r.test.skip_reason;
  ASSERT_EQ(r.test.shaders.size(), 1u);
  EXPECT_TRUE(r.test.shaders[0].version_follows);
}

TEST(piglit_parser, RejectsMalformedSectionHeader) {
  ParseResult r = parse("[require]\nGLSL >= 1.10\n[fragment shader\n");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("t.shader_test:3: error: malformed section header"), std::string::npos)
      << r.error;
  r = parse("[require]\nGLSL >= 1.10\n[frobnicate]\n");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find(":3: error: unknown section"), std::string::npos) << r.error;
}

TEST(piglit_parser, RejectsMissingShaderSection) {
  ParseResult r = parse("[require]\nGLSL >= 1.10\n[test]\nclear\n");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("error: no shader section"), std::string::npos) << r.error;
}

TEST(piglit_parser, RejectsBadRequirementsAndArity) {
  EXPECT_NE(parse("[require]\nGLSL >= one\n[fragment shader]\n").error.find(":2: error:"),
            std::string::npos);
  EXPECT_NE(parse("[require]\nSIZE 10\n[fragment shader]\n").error.find(":2: error:"),
            std::string::npos);
  ParseResult r = parse("[fragment shader]\n[test]\nenable GL_FOO\n");
  EXPECT_NE(r.error.find(":3: error: Bad enable/disable enum"), std::string::npos) << r.error;
  r = parse("[fragment shader]\n[vertex data]\na/float/vec2\n1 2 3\n");
  EXPECT_NE(r.error.find(":4: error:"), std::string::npos) << r.error;
}

TEST(piglit_parser, UnsupportedIsASkipReasonNotAnError) {
  ParseResult r = parse("[require]\nGLSL >= 1.50\n[vertex shader]\n[geometry shader]\n"
                        "[fragment shader]\n[test]\nclear\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NE(r.test.skip_reason.find("[geometry shader]"), std::string::npos);
  EXPECT_EQ(r.test.skip_line, 4);
  // A command shader_runner knows but we do not run is a skip; one it does not know fails.
  r = parse("[fragment shader]\n[test]\nclear\ncompute 1 1 1\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NE(r.test.skip_reason.find("compute"), std::string::npos);
  EXPECT_EQ(r.test.skip_line, 4);
  r = parse("[fragment shader]\n[test]\nclear\nfrobnicate 1 2\n");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find(":4: error: unknown command \"frobnicate 1 2\""), std::string::npos) << r.error;
}

TEST(piglit_parser, HexFloatsAreBitPatterns) {
  float f = 0;
  ASSERT_TRUE(detail::parse_float("0x3f800000", &f));
  EXPECT_EQ(f, 1.0f);
  std::int64_t i = 0;
  ASSERT_TRUE(detail::parse_int("-0x10", &i));
  EXPECT_EQ(i, -16);
  EXPECT_FALSE(detail::parse_int("12a", &i));
}
