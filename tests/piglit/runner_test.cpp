// run_shader_test_here: verdicts, probes, uniforms, link checks, [require] logic, SIZE.
#include <gtest/gtest.h>

#include "piglit/piglit.h"
#include "test_util.h"

using namespace sk::piglit;
using piglit_test::solid;
using piglit_test::write_test;

namespace {

ShaderTestResult run(const std::string& name, const std::string& text) {
  return run_shader_test_here(write_test(name, text));
}

}  // namespace

TEST(piglit_runner, SolidColorPasses) {
  auto r = run_shader_test_here(piglit_test::fixture("solid_green.shader_test"));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  EXPECT_GT(r.seconds, 0);
}

TEST(piglit_runner, WrongProbeFailsNamingExpectedAndObserved) {
  auto r = run_shader_test_here(piglit_test::fixture("wrong_probe.shader_test"));
  ASSERT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.line, 12);
  EXPECT_NE(r.message.find("Probe color at (10,20)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Expected: 0.000000 1.000000 0.000000 1.000000"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("Observed: 1.000000 0.000000 0.000000 1.000000"), std::string::npos)
      << r.message;
}

TEST(piglit_runner, UniformsOfEachTypeReachTheShader) {
  struct Case { const char* decl; const char* value; const char* cmd; };
  const Case cases[] = {
      {"uniform float u;", "vec4(u, 0.0, 0.0, 1.0)", "uniform float u 0.5"},
      {"uniform vec2 u;", "vec4(u, 0.0, 1.0)", "uniform vec2 u 0.5 0.25"},
      {"uniform vec3 u;", "vec4(u, 1.0)", "uniform vec3 u 0.5 0.25 0.75"},
      {"uniform vec4 u;", "u", "uniform vec4 u 0.5 0.25 0.75 1.0"},
      {"uniform int u;", "vec4(float(u) / 4.0, 0.0, 0.0, 1.0)", "uniform int u 2"},
      {"uniform ivec2 u;", "vec4(vec2(u) / 4.0, 0.0, 1.0)", "uniform ivec2 u 2 1"},
      {"uniform ivec3 u;", "vec4(vec3(u) / 4.0, 1.0)", "uniform ivec3 u 2 1 3"},
      {"uniform ivec4 u;", "vec4(u) / 4.0", "uniform ivec4 u 2 1 3 4"},
      {"uniform uint u;", "vec4(float(u) / 4.0, 0.0, 0.0, 1.0)", "uniform uint u 2"},
      {"uniform uvec2 u;", "vec4(vec2(u) / 4.0, 0.0, 1.0)", "uniform uvec2 u 2 1"},
      {"uniform uvec3 u;", "vec4(vec3(u) / 4.0, 1.0)", "uniform uvec3 u 2 1 3"},
      {"uniform uvec4 u;", "vec4(u) / 4.0", "uniform uvec4 u 2 1 3 4"},
      {"uniform mat2 u;", "vec4(u[0], u[1])", "uniform mat2 u 0.5 0.25 0.75 1.0"},
      {"uniform mat3 u;", "vec4(u[0].x, u[1].y, u[2].z, 1.0)", "uniform mat3 u 0.5 0 0 0 0.25 0 0 0 0.75"},
      {"uniform mat4 u;", "u[3]", "uniform mat4 u 0 0 0 0 0 0 0 0 0 0 0 0 0.5 0.25 0.75 1"},
      {"uniform mat2x3 u;", "vec4(u[1], 1.0)", "uniform mat2x3 u 0 0 0 0.5 0.25 0.75"},
      {"uniform mat3x2 u;", "vec4(u[2], 0.75, 1.0)", "uniform mat3x2 u 0 0 0 0 0.5 0.25"},
      {"uniform mat4x3 u;", "vec4(u[3], 1.0)", "uniform mat4x3 u 0 0 0 0 0 0 0 0 0 0.5 0.25 0.75"},
  };
  for (const Case& c : cases) {
    // Every case writes (0.5, 0.25, 0.75, 1) to the color, minus the components it lacks.
    std::string cmd = c.cmd;
    std::string type = cmd.substr(8, cmd.find(' ', 8) - 8);
    std::string expect = "0.5 0.25 0.75 1";
    if (type == "float" || type == "int" || type == "uint") expect = "0.5 0 0 1";
    if (type == "vec2" || type == "ivec2" || type == "uvec2") expect = "0.5 0.25 0 1";
    std::string test = cmd + "\ndraw rect -1 -1 2 2\nprobe all rgba " + expect + "\n";
    auto r = run("uniform_" + type,
                 solid(c.decl, std::string("gl_FragColor = ") + c.value + ";", test,
                       "GLSL >= 1.30\n"));
    EXPECT_EQ(r.verdict, Verdict::Pass) << c.cmd << ": " << r.message;
  }
}

TEST(piglit_runner, LinkErrorWithBadShaderPasses) {
  // Compiles alone, fails to link: the fragment shader calls a function nobody defines.
  std::string text = solid("void missing();", "missing(); gl_FragColor = vec4(1.0);", "link error\n");
  auto r = run("link_error", text);
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  r = run("link_success_expected", solid("void missing();", "missing();", "link success\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("Failed to link"), std::string::npos) << r.message;
  r = run("link_error_expected", solid("", "gl_FragColor = vec4(1.0);", "link error\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("link error expected"), std::string::npos) << r.message;
}

TEST(piglit_runner, RelativeProbeAndProbeRect) {
  // Left half red, right half green (window x < 125 is red).
  std::string body = "gl_FragColor = gl_FragCoord.x < 125.0 ? vec4(1,0,0,1) : vec4(0,1,0,1);";
  std::string test =
      "draw rect -1 -1 2 2\n"
      "relative probe rgb (0.25, 0.5) (1, 0, 0)\n"
      "relative probe rgba (0.75, 0.5) (0, 1, 0, 1)\n"
      "relative probe rgba (1.0, 1.0) (0, 1, 0, 1)\n"
      "probe rect rgb (0, 0, 125, 250) (1, 0, 0)\n"
      "probe rect rgba (125, 0, 125, 250) (0, 1, 0, 1)\n"
      "relative probe rect rgb (0.5, 0.0, 0.5, 1.0) (0, 1, 0)\n";
  auto r = run("relative_rect", solid("", body, test));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  r = run("rect_fail", solid("", body, "draw rect -1 -1 2 2\nprobe rect rgb (100, 0, 50, 10) (1, 0, 0)\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("Probe color at (125,0)"), std::string::npos) << r.message;
}

TEST(piglit_runner, ToleranceWidensTheMatch) {
  std::string body = "gl_FragColor = vec4(0.5, 0.5, 0.5, 1.0);";
  auto r = run("tol_default", solid("", body, "draw rect -1 -1 2 2\nprobe all rgb 0.53 0.5 0.5\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail) << r.message;
  r = run("tol_one", solid("", body, "tolerance 0.05\ndraw rect -1 -1 2 2\nprobe all rgb 0.53 0.5 0.5\n"));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  r = run("tol_four", solid("", body,
                            "tolerance 0.05 0.01 0.01 0.01\ndraw rect -1 -1 2 2\n"
                            "probe all rgb 0.53 0.5 0.5\nprobe all rgb 0.5 0.53 0.5\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("Expected: 0.500000 0.530000 0.500000"), std::string::npos) << r.message;
}

TEST(piglit_runner, VertexDataAndDrawArrays) {
  auto r = run_shader_test_here(piglit_test::fixture("vertex_data.shader_test"));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
}

TEST(piglit_runner, DrawRectOrthoAndOrthoCommand) {
  std::string body = "gl_FragColor = vec4(0, 1, 0, 1);";
  auto r = run("rect_ortho", solid("", body,
                                   "clear\ndraw rect ortho 0 0 50 50\nprobe rect rgb (0, 0, 50, 50) (0, 1, 0)\n"
                                   "probe rgb 60 60 0 0 0\n"));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  // 'ortho' + ftransform(): window coordinates through the fixed-function matrices.
  std::string text =
      "[require]\nGLSL >= 1.10\n[vertex shader]\nvoid main() { gl_Position = ftransform(); }\n"
      "[fragment shader]\nvoid main() { gl_FragColor = vec4(0, 0, 1, 1); }\n"
      "[test]\northo\nclear\ndraw rect 10 10 20 20\nprobe rect rgb (10, 10, 20, 20) (0, 0, 1)\n"
      "probe rgb 5 5 0 0 0\nprobe rgb 35 35 0 0 0\n";
  r = run("ortho_cmd", text);
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
}

TEST(piglit_runner, NonexistentExtensionSkips) {
  auto r = run("ext_missing", solid("", "gl_FragColor = vec4(1);", "draw rect -1 -1 2 2\n",
                                    "GLSL >= 1.10\nGL_ARB_nonexistent_extension\n"));
  EXPECT_EQ(r.verdict, Verdict::Skip);
  EXPECT_NE(r.message.find("GL_ARB_nonexistent_extension"), std::string::npos) << r.message;
  EXPECT_EQ(r.line, 3);
}

TEST(piglit_runner, NegatedExtensionLogic) {
  auto r = run("not_missing", solid("", "gl_FragColor = vec4(1);", "draw rect -1 -1 2 2\nprobe all rgba 1 1 1 1\n",
                                    "GLSL >= 1.10\n!GL_ARB_nonexistent_extension\n"));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  // GL_ARB_shader_objects is always there on Mesa's compatibility profile.
  r = run("not_present", solid("", "gl_FragColor = vec4(1);", "draw rect -1 -1 2 2\n",
                               "GLSL >= 1.10\n!GL_ARB_shader_objects\n"));
  EXPECT_EQ(r.verdict, Verdict::Skip) << r.message;
  EXPECT_NE(r.message.find("absent"), std::string::npos) << r.message;
}

TEST(piglit_runner, UnmetVersionAndUnsupportedCommandSkip) {
  auto r = run("glsl_too_new", solid("", "gl_FragColor = vec4(1);", "clear\n", "GLSL >= 9.90\n"));
  EXPECT_EQ(r.verdict, Verdict::Skip) << r.message;
  r = run("glsl_lt", solid("", "gl_FragColor = vec4(1);", "clear\n", "GLSL < 1.30\n"));
  EXPECT_EQ(r.verdict, Verdict::Skip) << r.message;
  r = run("unsupported_cmd", solid("", "gl_FragColor = vec4(1);", "clear\ncompute 1 1 1\n"));
  EXPECT_EQ(r.verdict, Verdict::Skip) << r.message;
  EXPECT_EQ(r.line, 15);
}

TEST(piglit_runner, SizeSetsTheWindow) {
  std::string body = "gl_FragColor = gl_FragCoord.x > 32.0 || gl_FragCoord.y > 16.0 ? vec4(1,0,0,1) : vec4(0,1,0,1);";
  auto r = run("size", solid("", body,
                             "draw rect -1 -1 2 2\nprobe all rgb 0 1 0\nrelative probe rgb (1.0, 1.0) (0, 1, 0)\n",
                             "GLSL >= 1.10\nSIZE 32 16\n"));
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
}

TEST(piglit_runner, VersionIsPrependedFromRequire) {
  // 'in'/'out' need #version 130: they compile only if the runner added it.
  std::string text =
      "[require]\nGLSL >= 1.30\n[vertex shader passthrough]\n"
      "[fragment shader]\nout vec4 c;\nvoid main() { c = vec4(0, 1, 0, 1); }\n"
      "[test]\ndraw rect -1 -1 2 2\nprobe all rgba 0 1 0 1\n";
  auto r = run("version", text);
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  r = run("compile_fail", solid("", "gl_FragColor = vec4(1) +;", "clear\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("Failed to compile FS"), std::string::npos) << r.message;
}

TEST(piglit_runner, MalformedFileIsRejectedWithLine) {
  auto r = run("malformed", solid("", "gl_FragColor = vec4(1);", "clear\nfrobnicate 1 2\n"));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_TRUE(r.malformed);
  EXPECT_EQ(r.line, 15);
  EXPECT_NE(r.message.find(":15: error:"), std::string::npos) << r.message;
}
