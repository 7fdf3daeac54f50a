// The generator: every target of the bundled manifest validates; built-ins for 1.20 only;
// determinism; defines that name prelude macros.
#include <gtest/gtest.h>

#include <algorithm>

#include "build/package_build.h"
#include "common/source_file.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

sk::Manifest bundled() { return sk::load_manifest(fs::path(ft::source_dir()) / "manifest.toml"); }

sk::MesaValidator& mesa() {
  static sk::MesaValidator m;
  return m;
}

const sk::ProgramBuild* find(const sk::PackageBuild& b, const std::string& prog,
                             const std::string& target) {
  for (const auto& p : b.programs)
    if (p.program == prog && p.target.name() == target) return &p;
  return nullptr;
}

std::vector<std::string> uniforms(const sk::ProgramBuild& p) {
  std::vector<sk::StageText> st;
  for (const auto& v : p.stages) st.push_back({v.stage, &v.text_plain, &v.map, "x"});
  return sk::glslang_active_uniforms(p.target, st);
}

bool any_starts(const std::vector<std::string>& v, const std::string& prefix) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + " ";
  return s;
}

TEST(foundationGenerator, EveryBundledTargetValidatesWithGlslangAndMesa) {
  sk::Manifest m = bundled();
  ASSERT_EQ(m.targets.size(), 5u);
  sk::BuildOptions o;
  o.mesa = &mesa();
  sk::PackageBuild b = sk::build_package(m, o);
  for (const auto& d : b.diags) ADD_FAILURE() << sk::format_gcc(d);
  EXPECT_TRUE(b.ok());
  ASSERT_EQ(b.programs.size(), m.programs.size() * 5);
  for (const char* t : {"120", "330", "450", "100es", "300es"}) {
    const auto* p = find(b, "lambert", t);
    ASSERT_NE(p, nullptr) << t;
    EXPECT_EQ(p->glslang, sk::Check::Pass) << t;
    if (std::string(t).ends_with("es") && p->mesa == sk::Check::Skipped) continue;  // no EGL ES
    EXPECT_EQ(p->mesa, sk::Check::Pass) << t << " " << p->mesa_note;
  }
  for (const auto& p : b.programs)
    if (p.target.name() != "100es" && p.target.name() != "300es") {
      EXPECT_EQ(p.mesa, sk::Check::Pass) << p.program << " " << p.target.name();
    }
}

TEST(foundationGenerator, LegacyBuiltinsOnlyFor120) {
  sk::Manifest m = bundled();
  m.outputs = {};  // loose uniforms at 4.50 (the bundled manifest asks for blocks)
  sk::BuildOptions o;
  sk::PackageBuild b = sk::build_package(m, o);
  ASSERT_TRUE(b.ok());
  const auto* p120 = find(b, "lambert", "120");
  const auto* p450 = find(b, "lambert", "450");
  ASSERT_TRUE(p120 && p450);

  auto u120 = uniforms(*p120);
  ASSERT_FALSE(u120.empty());
  EXPECT_TRUE(any_starts(u120, "gl_LightSource[0].")) << joined(u120);
  EXPECT_TRUE(any_starts(u120, "gl_FrontMaterial.")) << joined(u120);
  EXPECT_NE(std::find(u120.begin(), u120.end(), "gl_LightSource[0].diffuse"), u120.end()) << joined(u120);
  EXPECT_NE(std::find(u120.begin(), u120.end(), "gl_FrontMaterial.diffuse"), u120.end()) << joined(u120);
  EXPECT_FALSE(any_starts(u120, "sk_")) << joined(u120);

  auto u450 = uniforms(*p450);
  ASSERT_FALSE(u450.empty());
  EXPECT_NE(std::find(u450.begin(), u450.end(), "sk_LightSource[0].diffuse"), u450.end()) << joined(u450);
  EXPECT_NE(std::find(u450.begin(), u450.end(), "sk_LightSource[0].position"), u450.end()) << joined(u450);
  EXPECT_NE(std::find(u450.begin(), u450.end(), "sk_FrontMaterial.diffuse"), u450.end()) << joined(u450);
  EXPECT_FALSE(any_starts(u450, "gl_")) << joined(u450);

  const std::string& f120 = p120->stages[1].text;
  const std::string& v120 = p120->stages[0].text;
  EXPECT_EQ(f120.rfind("#version 120\n", 0), 0u);
  EXPECT_NE(f120.find("varying"), std::string::npos);
  EXPECT_NE(v120.find("varying"), std::string::npos);
  EXPECT_NE(f120.find("gl_FragColor"), std::string::npos);
  EXPECT_EQ(f120.find("sk_LightSource"), std::string::npos);
  const std::string& f450 = p450->stages[1].text;
  EXPECT_EQ(f450.rfind("#version 450 core\n", 0), 0u);
  EXPECT_NE(f450.find("out vec4 sk_FragColor"), std::string::npos);
  EXPECT_EQ(f450.find("varying"), std::string::npos);
  EXPECT_EQ(f450.find("gl_FragColor"), std::string::npos);
  EXPECT_EQ(p450->stages[0].text.find("varying"), std::string::npos);
  for (const char* es : {"100es", "300es"}) {
    const auto* p = find(b, "lambert", es);
    ASSERT_NE(p, nullptr);
    for (const auto& v : p->stages) EXPECT_NE(v.text.find("\nprecision highp float;"), std::string::npos) << es;
  }
  EXPECT_EQ(find(b, "lambert", "100es")->stages[1].text.rfind("#version 100\n", 0), 0u);
  EXPECT_EQ(find(b, "lambert", "300es")->stages[1].text.rfind("#version 300 es\n", 0), 0u);
  EXPECT_EQ(f120.find("\nprecision "), std::string::npos);  // no precision statements
}

TEST(foundationGenerator, DeterministicAcrossRunsAndWrites) {
  sk::Manifest m = bundled();
  sk::BuildOptions o;
  sk::PackageBuild b1 = sk::build_package(m, o);
  sk::PackageBuild b2 = sk::build_package(bundled(), o);
  ASSERT_TRUE(b1.ok() && b2.ok());
  ASSERT_EQ(b1.programs.size(), b2.programs.size());
  for (std::size_t i = 0; i < b1.programs.size(); ++i)
    for (std::size_t s = 0; s < b1.programs[i].stages.size(); ++s) {
      EXPECT_EQ(b1.programs[i].stages[s].text, b2.programs[i].stages[s].text);
      EXPECT_EQ(b1.programs[i].stages[s].map.to_json("x"), b2.programs[i].stages[s].map.to_json("x"));
    }
  ft::TempDir t;
  std::string err;
  ASSERT_TRUE(sk::write_package(b1, t / "one", false, &err)) << err;
  ASSERT_TRUE(sk::write_package(b2, t / "two", false, &err)) << err;
  ASSERT_TRUE(sk::write_package(b1, t / "three", false, &err)) << err;
  auto one = ft::tree(t / "one");
  // 2 stages x (source + map) x 5 targets, a reflection per target, a header, and the two
  // stages' Vulkan SPIR-V at 450 (the bundled manifest's outputs).
  EXPECT_EQ(one.size(), m.programs.size() * (5 * 4 + 5 + 1 + 2));
  EXPECT_EQ(one, ft::tree(t / "two"));
  EXPECT_EQ(one, ft::tree(t / "three"));
  bool saw = false;
  for (const auto& [name, content] : one)
    if (name == "450/lambert.frag") {
      saw = true;
      EXPECT_EQ(content, find(b1, "lambert", "450")->stages[1].text);
    }
  EXPECT_TRUE(saw);
}

TEST(foundationGenerator, DefineNamingPreludeMacroReplacesItsValue) {
  sk::VariantRequest rq;
  rq.source = fs::path(ft::source_dir()) / "glsl/programs/lambert/lambert.frag";
  rq.include_dirs = {fs::path(ft::source_dir()) / "glsl"};
  rq.target = *sk::parse_target("450");
  rq.defines = {{"SK_MAX_LIGHTS", "2"}, {"SK_EXTRA", "7"}};
  sk::Variant v = sk::generate_variant(rq);
  ASSERT_TRUE(v.ok());
  EXPECT_NE(v.text.find("#define SK_MAX_LIGHTS 2\n"), std::string::npos);
  EXPECT_EQ(v.text.find("#define SK_MAX_LIGHTS 8"), std::string::npos);
  std::size_t n = 0;
  for (auto p = v.text.find("#define SK_MAX_LIGHTS"); p != std::string::npos;
       p = v.text.find("#define SK_MAX_LIGHTS", p + 1))
    ++n;
  EXPECT_EQ(n, 1u);
  EXPECT_NE(v.text.find("#define SK_EXTRA 7\n"), std::string::npos);
  // The define precedes the array it sizes.
  EXPECT_LT(v.text.find("#define SK_MAX_LIGHTS 2"), v.text.find("sk_LightSource[SK_MAX_LIGHTS]"));
  // The resolver sees the replaced value too.
  ft::TempDir t;
  t.write("two.glsl", "float two_lights;\n");
  t.write("eight.glsl", "float eight_lights;\n");
  rq.source = t.write("s.frag", "#if SK_MAX_LIGHTS == 2\n#include \"two.glsl\"\n#else\n"
                                "#include \"eight.glsl\"\n#endif\nvoid main() {}\n");
  sk::Variant s2 = sk::generate_variant(rq);
  ASSERT_TRUE(s2.ok());
  EXPECT_NE(s2.text.find("float two_lights;"), std::string::npos);
  EXPECT_EQ(s2.text.find("float eight_lights;"), std::string::npos);
  rq.defines.clear();
  sk::Variant s8 = sk::generate_variant(rq);
  EXPECT_NE(s8.text.find("float eight_lights;"), std::string::npos);
  EXPECT_NE(s8.text.find("#define SK_MAX_LIGHTS 8\n"), std::string::npos);
  // Through the bundled manifest ([defines] SK_MAX_LIGHTS = 2), every core variant gets 2.
  sk::PackageBuild b = sk::build_package(bundled(), {});
  for (const auto& p : b.programs)
    for (const auto& st : p.stages) {
      EXPECT_NE(st.text.find("#define SK_MAX_LIGHTS 2\n"), std::string::npos) << p.target.name();
      EXPECT_EQ(st.text.find("#define SK_MAX_LIGHTS 8"), std::string::npos) << p.target.name();
    }
}

// The compilers' own GL_ macros, as the resolver sees them per target (measured with glslang and
// Mesa): GL_FRAGMENT_PRECISION_HIGH is 1 from desktop 1.30 and in ES 3.00, absent in 1.20, and
// ES 1.00's driver's to say (both sides kept); the profile macros from 1.50 on.
TEST(foundationGenerator, CompilerMacrosPerTarget) {
  ft::TempDir t;
  sk::VariantRequest rq;
  rq.stage = sk::Stage::Fragment;
  rq.source = t.write("s.frag", "#ifdef GL_FRAGMENT_PRECISION_HIGH\nfloat fph_yes;\n#else\nfloat fph_no;\n#endif\n"
                                "#ifdef GL_core_profile\nfloat core_yes;\n#endif\n"
                                "#ifdef GL_compatibility_profile\nfloat compat_yes;\n#endif\nvoid main() {}\n");
  auto has = [&](const char* target, const char* what) {
    rq.target = *sk::parse_target(target);
    sk::Variant v = sk::generate_variant(rq);
    EXPECT_TRUE(v.ok()) << target;
    return v.text.find(what) != std::string::npos;
  };
  EXPECT_TRUE(has("120", "fph_no") && !has("120", "fph_yes"));
  EXPECT_TRUE(has("330", "fph_yes") && !has("330", "fph_no"));
  EXPECT_TRUE(has("300es", "fph_yes") && !has("300es", "fph_no"));
  EXPECT_TRUE(has("100es", "fph_yes") && has("100es", "fph_no"));
  EXPECT_TRUE(has("450", "core_yes") && !has("450", "compat_yes"));
  EXPECT_TRUE(has("450compat", "compat_yes") && !has("450compat", "core_yes"));
  EXPECT_FALSE(has("120", "core_yes") || has("120", "compat_yes") || has("300es", "core_yes"));
}

}  // namespace
