// Every rule: a shader that must trigger it and a close, guarded look-alike that must not.
#include <unistd.h>

#include "lint_helpers.h"

namespace sk::lint::test {

namespace {

struct Case {
  const char* rule;
  const char* name;  // file name (stage from the extension)
  std::string bad, good;
  std::vector<std::string> targets;
};

std::string frag(const std::string& decls, const std::string& body) {
  return "#include \"shadekit/common.glsl\"\n" + decls + "\nvoid main() {\n" + body +
         "\n  SK_FRAG_COLOR = vec4(c);\n}\n";
}

const std::string kDirs = "uniform vec3 u_n;\nuniform vec3 u_l;\nuniform vec3 u_v;\nuniform float u_x;\n";

std::vector<Case> cases() {
  return {
      {"acos-domain", "a.frag", frag(kDirs, "  float c = acos(dot(u_n, u_l));"),
       frag(kDirs, "  float c = acos(clamp(dot(u_n, u_l), -1.0, 1.0)) + sk_safe_acos(dot(u_n, u_l));"), {"330"}},
      {"acos-domain", "a2.frag", frag(kDirs + "SK_VARYING float v_c;\n", "  float c = asin(v_c);"),
       frag(kDirs + "SK_VARYING float v_c;\n", "  float c = asin(clamp(v_c, -1.0, 1.0));"), {"330"}},
      {"sqrt-domain", "s.frag", frag(kDirs, "  float k = dot(u_n, u_l);\n  float c = sqrt(1.0 - k * k);"),
       frag(kDirs, "  float k = dot(u_n, u_l);\n  float c = sqrt(max(1.0 - k * k, 0.0)) + sk_safe_sqrt(1.0 - k * k);"), {"330"}},
      {"sqrt-domain", "s2.frag", frag(kDirs, "  float c = inversesqrt(dot(u_l, u_l)) + log(length(u_v));"),
       frag(kDirs, "  float c = inversesqrt(max(dot(u_l, u_l), 1e-12)) + log(length(u_v) + 1e-6);"), {"330"}},
      {"pow-domain", "p.frag", frag(kDirs, "  float c = pow(dot(u_n, u_l), 8.0) + pow(1.0 - dot(u_n, u_v), 5.0);"),
       frag(kDirs, "  float c = pow(max(dot(u_n, u_l), 0.0), 8.0) + pow(clamp(1.0 - dot(u_n, u_v), 0.0, 1.0), 5.0) + sk_safe_pow(dot(u_n, u_l), u_x);"), {"330"}},
      {"pow-domain", "p2.frag", frag(kDirs, "  float c = pow(max(dot(u_n, u_l), 0.0), max(u_x, 0.0));"),
       frag(kDirs, "  float c = pow(max(dot(u_n, u_l), 0.0), max(u_x, 1.0));"), {"330"}},
      {"div-by-zero", "d.frag", frag(kDirs + "uniform float u_roughness;\n", "  float c = u_x / dot(u_n, u_l) + u_x / length(u_v) + 1.0 / u_roughness;"),
       frag(kDirs + "uniform float u_roughness;\n", "  float c = u_x / max(dot(u_n, u_l), 1e-6) + u_x / (length(u_v) + 1e-6) + 1.0 / max(u_roughness, 1e-3) + u_x / 2.0;"), {"330"}},
      {"div-by-zero", "d2.frag", frag(kDirs, "  float d = dot(u_v, u_v);\n  float c = u_x / d;"),
       frag(kDirs, "  float d = dot(u_v, u_v);\n  if (d < 1e-8) discard;\n  float c = u_x / d;"), {"330"}},
      {"div-by-zero", "d3.frag", frag(kDirs, "  float c = u_x / (1.0 - u_x);"),
       frag(kDirs, "  float c = u_x == 1.0 ? 1.0 : u_x / (1.0 - u_x);"), {"330"}},
      {"normalize-zero", "n.frag", frag(kDirs, "  vec3 h = normalize(u_l + u_v);\n  vec3 t = normalize(cross(u_n, vec3(0.0, 1.0, 0.0)));\n  float c = h.x + t.x;"),
       frag(kDirs, "  vec3 h = sk_safe_normalize(u_l + u_v, u_n);\n  vec3 d = u_l - u_v;\n  if (dot(d, d) < 1e-12) discard;\n  float c = h.x + normalize(d).x;"), {"330"}},
      {"unnormalized-varying", "u.frag", frag(kDirs + "SK_VARYING vec3 v_normal;\n", "  float c = max(dot(v_normal, u_l), 0.0);"),
       frag(kDirs + "SK_VARYING vec3 v_normal;\n", "  vec3 N = normalize(v_normal);\n  float c = max(dot(N, u_l), 0.0) + dot(v_normal, vec3(0.3, 0.6, 0.1));"), {"330"}},
      {"tan-pole", "t.frag", frag(kDirs, "  float c = tan(acos(clamp(u_x, -1.0, 1.0)));"),
       frag(kDirs, "  float c = tan(clamp(u_x, 0.0, 1.5)) + tan(atan(u_x));"), {"330"}},
      {"deprecated-builtin", "dep.frag", "void main() { gl_FragColor = texture2D(u_t, vec2(0.5)); }\nuniform sampler2D u_t;\n",
       "uniform sampler2D u_t;\nvoid main() { SK_FRAG_COLOR = SK_TEXTURE2D(u_t, vec2(0.5)); }\n", {"120", "330"}},
      {"deprecated-builtin", "dep2.frag", "void main() { SK_FRAG_COLOR = gl_LightSource[0].diffuse; }\n",
       "void main() {\n#if SK_LEGACY_BUILTINS\n  SK_FRAG_COLOR = gl_LightSource[0].diffuse;\n#else\n  SK_FRAG_COLOR = SK_LIGHT_SOURCE(0).diffuse;\n#endif\n}\n", {"120", "330"}},
      {"es100-loop", "l.frag", frag("uniform int u_n;\n", "  float c = 0.0;\n  for (int i = 0; i < u_n; ++i) c += 1.0;"),
       frag("uniform int u_n;\n", "  float c = 0.0;\n  for (int i = 0; i < 8; ++i) { if (i >= u_n) break; c += 1.0; }"), {"100es"}},
      {"es100-loop", "li.frag", frag("", "  float c = 0.0;\n  for (int i = 0; i < 8; ++i) { c += 1.0; i += 1; }"),
       frag("", "  float c = 0.0;\n  for (int i = 0; i < 8; ++i) { int j = i; j += 1; c += float(j); }"), {"100es"}},
      {"es100-loop", "lw.frag", frag("", "  float c = 0.0;\n  while (c < 4.0) c += 1.0;"),
       frag("", "  float c = 0.0;\n  for (int i = 0; i < 4; ++i) c += 1.0;"), {"100es"}},
      {"es100-index", "ix.frag", frag("uniform vec4 u_c[4];\nfloat pick(int i) { return u_c[i].x; }\n", "  float c = 0.0;\n  for (int i = 0; i < 4; ++i) c += pick(i);"),
       frag("uniform vec4 u_c[4];\nfloat pick(vec4 v) { return v.x; }\n", "  float c = 0.0;\n  for (int i = 0; i < 4; ++i) c += pick(u_c[i]);"), {"100es"}},
      {"missing-precision", "mp.frag", "#version 100\nvoid main() { gl_FragColor = vec4(1.0); }\n",
       "#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n", {"100es"}},
      {"legacy-integer-op", "io.frag", frag("uniform int u_i;\n", "#if SK_GLSL_VERSION >= 130\n  float c = float(u_i % 4);\n#else\n  float c = 0.0;\n#endif\n  c += float(u_i & 1);"),
       frag("uniform int u_i;\n", "#if SK_GLSL_VERSION >= 130\n  float c = float(u_i % 4);\n#else\n  float c = mod(float(u_i), 4.0);\n#endif"), {"120", "330"}},
      {"implicit-int-to-float", "ic.frag", frag("uniform int u_i;\n", "  float c = 2.0 * u_i;"),
       frag("uniform int u_i;\n", "  float c = 2.0 * float(u_i);"), {"330"}},
      {"reserved-name", "rn.frag", frag("", "  float sample = 1.0;\n  float c = sample;"),
       frag("", "  float sk_sample = 1.0;\n  float c = sk_sample;"), {"120"}},
      {"uninitialized-local", "ul.frag", frag("", "  float c;\n  c += 1.0;"),
       frag("", "  float c;\n  c = 1.0;\n  c += 1.0;"), {"330"}},
      {"unused-function", "uf.frag", frag("float helper(float x) { return x; }\n", "  float c = 1.0;"),
       frag("float helper(float x) { return x; }\n", "  float c = helper(1.0);"), {"330"}},
      {"unused-uniform", "uu.frag", frag("uniform float u_gain;\n", "  float c = 1.0;"),
       frag("uniform float u_gain;\n", "  float c = u_gain;"), {"330"}},
      {"unused-varying", "uv.frag", frag("SK_VARYING vec2 v_uv;\n", "  float c = 1.0;"),
       frag("SK_VARYING vec2 v_uv;\n", "  float c = v_uv.x;"), {"330"}},
      {"compile-error", "ce.frag", frag("", "  float c = undefined_name;"), frag("", "  float c = 1.0;"), {"330"}},
  };
}

class LintRule : public ::testing::TestWithParam<Case> {};

TEST_P(LintRule, TriggersAndGuardedFormDoesNot) {
  const Case& c = GetParam();
  std::vector<Target> ts;
  for (const auto& t : c.targets) ts.push_back(*parse_target(t));
  std::vector<std::filesystem::path> inc = {std::filesystem::path(SHADEKIT_SOURCE_DIR) / "glsl"};
  auto bad = lint_files({write(std::string("bad_") + c.name, c.bad)}, ts, inc, {});
  auto good = lint_files({write(std::string("good_") + c.name, c.good)}, ts, inc, {});
  EXPECT_GE(count(bad, c.rule), 1) << dump(bad);
  EXPECT_EQ(count(good, c.rule), 0) << dump(good);
}

std::string case_name(const ::testing::TestParamInfo<Case>& i) {
  std::string n = std::string(i.param.name);
  for (auto& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(lint, LintRule, ::testing::ValuesIn(cases()), case_name);

TEST(lint_hygiene, IncludeGuardPrefixAndMacroRedefinition) {
  write("pkg/glsl/shadekit/noguard.glsl", "#define PI 3.14\nfloat helper(float x) { return x * PI; }\n");
  write("pkg/glsl/shadekit/other.glsl", "#ifndef SK_OTHER_GLSL\n#define SK_OTHER_GLSL\n#define PI 3.1416\n#endif\n");
  auto p = write("pkg/prog.frag", "#include \"shadekit/noguard.glsl\"\n#include \"shadekit/other.glsl\"\n"
                                  "void main() { SK_FRAG_COLOR = vec4(helper(1.0)); }\n");
  auto r = lint_files({p}, targets({"330"}), {temp_dir() / "pkg/glsl"}, {});
  EXPECT_EQ(count(r, "missing-include-guard"), 1) << dump(r);
  EXPECT_EQ(count(r, "missing-prefix"), 2) << dump(r);  // PI, helper
  EXPECT_EQ(count(r, "macro-redefined"), 1) << dump(r);
}

TEST(lint_package, ModulesAndProgramsLintClean) {
  // Every module of glsl/shadekit/ in one probe, for every target, plus the manifest.
  std::string probe;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(SHADEKIT_SOURCE_DIR) / "glsl/shadekit"))
    if (e.path().extension() == ".glsl") probe += "#include \"shadekit/" + e.path().filename().string() + "\"\n";
  probe += "void main() { SK_FRAG_COLOR = vec4(1.0); }\n";
  auto r = lint_text("probe.frag", probe, {"120", "150", "330", "450", "450compat", "100es", "300es", "320es"});
  EXPECT_TRUE(r.findings.empty() && r.input_errors.empty()) << dump(r);
  Manifest m = load_manifest(std::filesystem::path(SHADEKIT_SOURCE_DIR) / "manifest.toml");
  auto mr = lint_manifest(m, {}, {}, {});
  EXPECT_TRUE(mr.findings.empty() && mr.input_errors.empty()) << dump(mr);
}

}  // namespace

}  // namespace sk::lint::test
