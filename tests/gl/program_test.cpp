// build_program: compile logs with line numbers for a planted error, link failures, success.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_util.h"

namespace sk::gl {
namespace {

const ContextRequest kCore{Backend::OSMesa, Profile::Core, 4, 5, -1};

TEST(glProgram, GoodProgramLinks) {
  SK_GL_CONTEXT_OR_SKIP(ctx, kCore);
  const Functions& gl = ctx->gl();
  std::vector<ShaderStageSource> stages = {
      {GL_VERTEX_SHADER, test::passthrough_vertex("450 core")},
      {GL_FRAGMENT_SHADER,
       "#version 450 core\nlayout(location=0) out vec4 c;\nuniform float k;\n"
       "void main() { c = vec4(k); }\n"}};
  BuildResult kept = build_program(gl, stages, true);
  ASSERT_TRUE(kept.ok) << kept.link_log;
  EXPECT_NE(kept.program, 0u);
  EXPECT_EQ(kept.failed_stage, -1);
  EXPECT_EQ(kept.compile_logs.size(), 2u);
  EXPECT_EQ(kept.failure(), "");
  GLint status = 0;
  gl.GetProgramiv(kept.program, GL_LINK_STATUS, &status);
  EXPECT_EQ(status, GL_TRUE);
  EXPECT_GE(gl.GetUniformLocation(kept.program, "k"), 0);
  gl.DeleteProgram(kept.program);

  BuildResult dropped = build_program(gl, stages, false);
  EXPECT_TRUE(dropped.ok);
  EXPECT_EQ(dropped.program, 0u);
}

TEST(glProgram, CompileErrorHasLineNumber) {
  SK_GL_CONTEXT_OR_SKIP(ctx, kCore);
  BuildResult r = build_program(
      ctx->gl(),
      {{GL_VERTEX_SHADER, test::passthrough_vertex("450 core")},
       {GL_FRAGMENT_SHADER,
        "#version 450 core\n"
        "layout(location=0) out vec4 c;\n"
        "void main() {\n"
        "  c = vec4(planted_undeclared_name);\n"  // line 4
        "}\n"}},
      true);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.program, 0u);
  EXPECT_EQ(r.failed_stage, 1);
  EXPECT_EQ(r.failure(), "compile (stage 1)");
  ASSERT_EQ(r.compile_logs.size(), 2u);
  EXPECT_TRUE(r.compile_logs[0].empty()) << r.compile_logs[0];
  const std::string& log = r.compile_logs[1];
  EXPECT_NE(log.find("planted_undeclared_name"), std::string::npos) << log;
  // Mesa: "0:4(12): error: `planted_undeclared_name' undeclared"
  int source = -1, line = -1, column = -1;
  ASSERT_EQ(std::sscanf(log.c_str(), "%d:%d(%d): error", &source, &line, &column), 3) << log;
  EXPECT_EQ(line, 4) << log;
  EXPECT_TRUE(r.link_log.empty());
}

TEST(glProgram, LinkErrorReported) {
  SK_GL_CONTEXT_OR_SKIP(ctx, kCore);
  BuildResult r = build_program(
      ctx->gl(),
      {{GL_VERTEX_SHADER, test::passthrough_vertex("450 core")},
       {GL_FRAGMENT_SHADER,
        "#version 450 core\nlayout(location=0) out vec4 c;\nvoid helper() { c = vec4(1); }\n"}},
      true);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_stage, -1);
  EXPECT_EQ(r.failure(), "link");
  EXPECT_FALSE(r.link_log.empty());
  EXPECT_EQ(r.program, 0u);
}

}  // namespace
}  // namespace sk::gl
