// Line mapping through glslang and Mesa: an error deep in an included file (main -> b -> c,
// c.glsl:17) is reported at c.glsl:17 by both, and the #line directives are right.
#include <gtest/gtest.h>

#include "build/package_build.h"
#include "common/source_file.h"
#include "generate/variant.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

fs::path deep_main() { return fs::path(FOUNDATION_FIXTURES) / "deep" / "main.frag"; }
std::string c_display() {
  return sk::display_path((fs::path(FOUNDATION_FIXTURES) / "deep" / "c.glsl").lexically_normal());
}

sk::Variant deep_variant(const std::string& target) {
  sk::VariantRequest rq;
  rq.source = deep_main();
  rq.stage = sk::Stage::Fragment;
  rq.target = *sk::parse_target(target);
  return sk::generate_variant(rq);
}

sk::MesaValidator& mesa() {
  static sk::MesaValidator m;
  return m;
}

class foundationLineMapping : public ::testing::TestWithParam<const char*> {};

TEST_P(foundationLineMapping, ErrorInDeepIncludeMapsToC17ForGlslangAndMesa) {
  sk::ProgramBuild pb;
  pb.program = "deep";
  pb.target = *sk::parse_target(GetParam());
  pb.stages.push_back(deep_variant(GetParam()));
  ASSERT_TRUE(pb.stages[0].ok());
  // The map itself: the line holding the planted error maps to c.glsl:17.
  const auto& v = pb.stages[0];
  int out_line = 0, n = 0;
  for (std::size_t p = 0, q; p < v.text_plain.size(); p = q + 1) {
    q = v.text_plain.find('\n', p);
    ++n;
    if (v.text_plain.compare(p, q - p, "  return x + sk_undeclared_c17;") == 0) out_line = n;
  }
  ASSERT_GT(out_line, 17);
  auto loc = v.map.lookup(out_line);
  ASSERT_TRUE(loc);
  EXPECT_EQ(loc->file, c_display());
  EXPECT_EQ(loc->line, 17);

  std::vector<sk::Diagnostic> diags;
  sk::validate_program(pb, false, &mesa(), &diags);
  EXPECT_EQ(pb.glslang, sk::Check::Fail);
  bool glslang_at = false, mesa_at = false;
  for (const auto& d : diags) {
    if (d.severity != sk::Severity::Error) continue;
    if (d.origin == "glslang") {
      EXPECT_EQ(d.file, c_display()) << sk::format_gcc(d);
      EXPECT_EQ(d.line, 17) << sk::format_gcc(d);
      glslang_at = glslang_at || (d.file == c_display() && d.line == 17 &&
                                  d.message.find("sk_undeclared_c17") != std::string::npos);
    }
    if (d.origin == "mesa") {
      EXPECT_EQ(d.file, c_display()) << sk::format_gcc(d);
      EXPECT_EQ(d.line, 17) << sk::format_gcc(d);
      mesa_at = mesa_at || (d.file == c_display() && d.line == 17 &&
                            d.message.find("sk_undeclared_c17") != std::string::npos);
    }
  }
  EXPECT_TRUE(glslang_at);
  if (pb.mesa == sk::Check::Skipped) GTEST_SKIP() << "Mesa skipped: " << pb.mesa_note;
  EXPECT_EQ(pb.mesa, sk::Check::Fail);
  EXPECT_TRUE(mesa_at);
}

TEST_P(foundationLineMapping, BuildPackageReportsC17) {
  ft::TempDir t;
  fs::create_directories(t / "deep");
  for (const char* f : {"main.frag", "b.glsl", "c.glsl"})
    fs::copy_file(fs::path(FOUNDATION_FIXTURES) / "deep" / f, t / "deep" / f);
  t.write("deep/main.vert", "void main() { gl_Position = vec4(0.0); }\n");
  t.write("manifest.toml", std::string("[package]\nname = \"deep\"\nversion = \"1\"\n[build]\n"
                                       "targets = [\"") + GetParam() + "\"]\n[[program]]\n"
                                       "name = \"deep\"\nvertex = \"deep/main.vert\"\n"
                                       "fragment = \"deep/main.frag\"\n");
  sk::Manifest m = sk::load_manifest(t / "manifest.toml");
  sk::BuildOptions o;
  o.mesa = &mesa();
  sk::PackageBuild b = sk::build_package(m, o);
  EXPECT_FALSE(b.ok());
  ASSERT_EQ(b.programs.size(), 1u);
  std::string c = sk::display_path(t / "deep" / "c.glsl");
  int hits_glslang = 0, hits_mesa = 0;
  for (const auto& d : b.diags) {
    if (d.file != c || d.line != 17 || d.severity != sk::Severity::Error) continue;
    if (d.origin == "glslang") ++hits_glslang;
    if (d.origin == "mesa") ++hits_mesa;
  }
  EXPECT_GE(hits_glslang, 1);
  if (b.programs[0].mesa != sk::Check::Skipped) {
    EXPECT_GE(hits_mesa, 1);
  }
}

// The #line directives in Variant::text: compiled as written, with no map, glslang reports
// the original line. Below 330 "#line N" numbers the next line N+1; from 330 and in ES, N.
TEST_P(foundationLineMapping, LineDirectivesInTextGiveOriginalLine) {
  sk::Variant v = deep_variant(GetParam());
  ASSERT_TRUE(v.ok());
  const sk::Target t = *sk::parse_target(GetParam());
  // The directive just before the c.glsl lines.
  int c_index = -1;
  for (std::size_t i = 0; i < v.map.files().size(); ++i)
    if (v.map.files()[i] == c_display()) c_index = static_cast<int>(i);
  ASSERT_GT(c_index, 0);
  std::string expect_directive =
      "#line " + std::to_string(t.line_directive_names_next_line() ? 1 : 0) + " " +
      std::to_string(c_index) + "\n// c.glsl line 1:";
  EXPECT_NE(v.text.find(expect_directive), std::string::npos) << v.text;

  std::vector<sk::StageText> st{{sk::Stage::Fragment, &v.text, nullptr, "text"}};
  auto g = sk::glslang_validate(t, st, false);
  EXPECT_FALSE(g.ok);
  bool found = false;
  for (const auto& d : g.diags) {
    if (d.severity != sk::Severity::Error || d.message.find("sk_undeclared_c17") == std::string::npos)
      continue;
    EXPECT_EQ(d.line, 17) << sk::format_gcc(d);
    found = true;
  }
  EXPECT_TRUE(found);
}

INSTANTIATE_TEST_SUITE_P(Target, foundationLineMapping,
                         ::testing::Values("120", "450", "300es", "100es", "330"),
                         [](const auto& info) { return std::string("t") + info.param; });

// A generated #extension is hoisted up front; the lines after its old place keep their numbers.
TEST(foundationLineMappingExtension, HoistedExtensionKeepsLineNumbers) {
  ft::TempDir t;
  fs::path f = t.write("e.frag",
                       "#extension GL_OES_standard_derivatives : enable\n"
                       "float e_ok = 1.0;\n"
                       "void main() { SK_FRAG_COLOR = vec4(e_undeclared3); }\n");
  for (const char* name : {"100es", "120", "450"}) {
    sk::VariantRequest rq;
    rq.source = f;
    rq.target = *sk::parse_target(name);
    sk::Variant v = sk::generate_variant(rq);
    ASSERT_TRUE(v.ok());
    std::vector<sk::StageText> st{{sk::Stage::Fragment, &v.text, nullptr, "text"}};
    auto g = sk::glslang_validate(rq.target, st, false);
    bool found = false;
    for (const auto& d : g.diags)
      if (d.message.find("e_undeclared3") != std::string::npos) {
        EXPECT_EQ(d.line, 3) << name << ": " << sk::format_gcc(d);
        found = true;
      }
    EXPECT_TRUE(found) << name;
    std::vector<sk::StageText> sp{{sk::Stage::Fragment, &v.text_plain, &v.map, "plain"}};
    auto gp = sk::glslang_validate(rq.target, sp, false);
    for (const auto& d : gp.diags)
      if (d.message.find("e_undeclared3") != std::string::npos) {
        EXPECT_EQ(d.line, 3) << name;
      }
  }
}

}  // namespace
