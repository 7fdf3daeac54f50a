// es100-index and es100-loop: GLSL ES 1.00 Appendix A (A.4 loops, A.5 indexing) on 100es
// variants, silent for every other target.
#include <unistd.h>

#include "lint_helpers.h"

namespace sk::lint::test {

namespace {

const std::vector<std::filesystem::path> kInc = {std::filesystem::path(SHADEKIT_SOURCE_DIR) / "glsl"};

LintReport lint_as(const std::string& name, const std::string& text, std::initializer_list<const char*> ts) {
  return lint_files({write("es100/" + name, text)}, targets(ts), kInc, {});
}

// Findings of one rule, as "line:col" (all in the file just linted).
std::vector<int> lines_of(const LintReport& r, const std::string& rule) {
  std::vector<int> out;
  for (const auto& f : r.findings)
    if (f.rule == rule) out.push_back(f.line);
  return out;
}

// The WebGL 1 failure: a uniform array indexed by a function parameter in a fragment shader.
const char* kParamIndexFrag =
    "uniform vec4 u_colors[4];\n"               // 1
    "vec3 light_color(int i) {\n"               // 2
    "  return u_colors[i].rgb;\n"               // 3
    "}\n"                                       // 4
    "void main() {\n"                           // 5
    "  vec3 c = vec3(0.0);\n"                   // 6
    "  for (int i = 0; i < 4; ++i) c += light_color(i);\n"
    "  SK_FRAG_COLOR = vec4(c, 1.0);\n"
    "}\n";

TEST(lint_es100, UniformIndexedByParameterInFragmentIsFlagged) {
  auto r = lint_as("param.frag", kParamIndexFrag, {"100es"});
  EXPECT_EQ(lines_of(r, "es100-index"), std::vector<int>{3}) << dump(r);
  ASSERT_EQ(count(r, "es100-index"), 1);
  for (const auto& f : r.findings)
    if (f.rule == "es100-index") {
      EXPECT_EQ(f.level, Level::Error);
      EXPECT_NE(f.file.find("param.frag"), std::string::npos) << f.file;
      EXPECT_NE(f.message.find("'i' is a function parameter"), std::string::npos) << f.message;
    }
  EXPECT_EQ(count(r, "es100-loop"), 0) << dump(r);
}

TEST(lint_es100, UniformIndexedByParameterInVertexIsAllowed) {
  // Appendix A.5: a vertex shader may index its uniforms with any integer expression.
  auto r = lint_as("param.vert",
                   "uniform vec4 u_colors[4];\n"
                   "uniform int u_pick;\n"
                   "vec3 light_color(int i) { return u_colors[i].rgb; }\n"
                   "void main() {\n"
                   "  vec3 c = light_color(u_pick);\n"
                   "  for (int i = 0; i < 4; ++i) c += light_color(i);\n"
                   "  gl_Position = vec4(c, 1.0);\n"
                   "}\n",
                   {"100es"});
  EXPECT_EQ(count(r, "es100-index"), 0) << dump(r);
  EXPECT_EQ(count(r, "es100-loop"), 0) << dump(r);
}

TEST(lint_es100, LoopIndexAndConstantIndexingPass) {
  auto r = lint_as("loopidx.frag",
                   "uniform vec4 u_colors[4];\n"
                   "SK_VARYING vec3 v_light[4];\n"
                   "const int N = 4;\n"
                   "void main() {\n"
                   "  vec3 c = u_colors[0].rgb + u_colors[N - 1].rgb;\n"
                   "  vec3 t[4];\n"
                   "  for (int i = 0; i < N; ++i) t[i] = v_light[i];\n"
                   "  for (int i = N - 1; i >= 0; i--) c += u_colors[i].rgb * t[3 - i][i / 2];\n"
                   "  for (float x = 0.0; x < 1.0; x += 0.25) c += vec3(x);\n"
                   "  for (int j = 8; j != 0; j -= 2) c += u_colors[j / 2 - 1].rgb;\n"
                   "  SK_FRAG_COLOR = vec4(c, 1.0);\n"
                   "}\n",
                   {"100es"});
  EXPECT_EQ(count(r, "es100-index"), 0) << dump(r);
  EXPECT_EQ(count(r, "es100-loop"), 0) << dump(r);
}

TEST(lint_es100, TemporariesVaryingsAndSamplersNeedConstantIndexInBothStages) {
  auto r = lint_as("tmp.vert",
                   "uniform int u_k;\n"                                    // 1
                   "uniform sampler2D u_tex[2];\n"                         // 2
                   "SK_VARYING vec3 v_l[2];\n"                             // 3
                   "void main() {\n"                                       // 4
                   "  vec3 t = vec3(1.0, 2.0, 3.0);\n"                     // 5
                   "  float f = t[u_k];\n"                                 // 6
                   "  v_l[u_k] = vec3(f);\n"                               // 7
                   "  vec4 s = texture2DLod(u_tex[u_k], vec2(0.5), 0.0);\n"  // 8
                   "  gl_Position = s;\n"
                   "}\n",
                   {"100es"});
  EXPECT_EQ(lines_of(r, "es100-index"), (std::vector<int>{6, 7, 8})) << dump(r);
}

TEST(lint_es100, NonConformingLoopsAreFlagged) {
  auto r = lint_as("loops.frag",
                   "uniform int u_n;\n"                                            // 1
                   "void bump(inout int k) { k += 1; }\n"                          // 2
                   "void main() {\n"                                               // 3
                   "  float c = 0.0;\n"                                            // 4
                   "  for (int i = 0; i < u_n; i++) c += 1.0;\n"                   // 5 bound
                   "  for (int i = 0; i < 8; ++i) { c += 1.0; i += 1; }\n"         // 6 body write
                   "  for (float x = 0.0; x * 2.0 < 1.0; x += 0.1) c += x;\n"      // 7 condition form
                   "  for (int i = 0; i < 8; i *= 2) c += 1.0;\n"                  // 8 expression
                   "  for (int i = 0; i < 8; ++i) bump(i);\n"                      // 9 inout argument
                   "  int k = 0;\n"                                                // 10
                   "  for (k = 1; k < 4; ++k) c += 1.0;\n"                         // 11 init
                   "  for (int i = 0; 4 > i; ++i) c += 1.0;\n"                     // 12 index on the right
                   "  while (c < 4.0) c += 1.0;\n"                                 // 13 while
                   "  do { c += 1.0; } while (c < 8.0);\n"                         // 14 do-while
                   "  { float d = 0.0; while (d < 4.0) d += 1.0; c += d; }\n"      // 15 while after a declaration
                   "  SK_FRAG_COLOR = vec4(c);\n"
                   "}\n",
                   {"100es"});
  EXPECT_EQ(lines_of(r, "es100-loop"), (std::vector<int>{5, 6, 7, 8, 9, 11, 12, 13, 14, 15})) << dump(r);
  EXPECT_EQ(count(r, "es100-index"), 0) << dump(r);
  for (const auto& f : r.findings) {
    if (f.rule == "es100-loop" && f.line == 5) {
      EXPECT_NE(f.message.find("'u_n' is not a constant expression"), std::string::npos) << f.message;
    }
    if (f.rule == "es100-loop" && f.line == 15) {
      EXPECT_NE(f.message.find("a while loop"), std::string::npos) << f.message;
    }
  }
}

TEST(lint_es100, ReportedAtTheModuleLineThroughIncludes) {
  write("es100/inc/sk_test_light.glsl",
        "#ifndef SK_TEST_LIGHT_GLSL\n#define SK_TEST_LIGHT_GLSL\n"
        "uniform vec4 u_colors[4];\n"
        "// Reads light i.\n"
        "vec3 sk_test_light(int i) { return u_colors[i].rgb; }\n"  // 5
        "#endif\n");
  auto p = write("es100/inc/prog.frag",
                 "#include \"sk_test_light.glsl\"\n"
                 "void main() {\n  vec3 c = vec3(0.0);\n"
                 "  for (int i = 0; i < 4; ++i) c += sk_test_light(i);\n"
                 "  SK_FRAG_COLOR = vec4(c, 1.0);\n}\n");
  auto r = lint_files({p}, targets({"100es"}), {temp_dir() / "es100/inc"}, {});
  ASSERT_EQ(count(r, "es100-index"), 1) << dump(r);
  for (const auto& f : r.findings)
    if (f.rule == "es100-index") {
      EXPECT_NE(f.file.find("sk_test_light.glsl"), std::string::npos) << f.file;
      EXPECT_EQ(f.line, 5);
      EXPECT_GT(f.column, 0);
    }
}

TEST(lint_es100, SilentForOtherTargets) {
  auto loops = std::string("uniform int u_n;\nvoid main() {\n  float c = 0.0;\n"
                           "  for (int i = 0; i < u_n; i++) c += 1.0;\n  while (c < 4.0) c += 1.0;\n"
                           "  SK_FRAG_COLOR = vec4(c);\n}\n");
  for (const char* t : {"120", "330", "450", "300es"}) {
    auto a = lint_as(std::string("other_") + t + ".frag", kParamIndexFrag, {t});
    auto b = lint_as(std::string("other_loops_") + t + ".frag", loops, {t});
    EXPECT_EQ(count(a, "es100-index") + count(b, "es100-loop"), 0) << t << "\n" << dump(a) << dump(b);
  }
}

TEST(lint_es100, ShippedProgramsPassForEveryLightCountAndKind) {
  // The uber and Gouraud programs, both model selections, 1..8 lights, each light kind.
  Manifest m = load_manifest(std::filesystem::path(SHADEKIT_SOURCE_DIR) / "manifest.toml");
  for (int n = 1; n <= 8; ++n)
    for (const char* kind : {"SK_LIGHTS_MIXED", "SK_LIGHTS_DIRECTIONAL", "SK_LIGHTS_POINT"}) {
      Manifest mm = m;
      mm.defines = {{"SK_MAX_LIGHTS", std::to_string(n)}, {"SK_NUM_LIGHTS", std::to_string(n)},
                    {"SK_LIGHT_KIND", kind}};
      auto r = lint_manifest(mm, targets({"100es"}), {}, {});
      EXPECT_EQ(count(r, "es100-index") + count(r, "es100-loop"), 0) << n << " " << kind << "\n" << dump(r);
      EXPECT_TRUE(r.input_errors.empty()) << n << " " << kind;
    }
}

}  // namespace

}  // namespace sk::lint::test
