// The include resolver: guards, search order, errors with file:line:col, inactive blocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "common/source_file.h"
#include "resolve/resolver.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using ft::TempDir;

sk::ResolveResult resolve(const fs::path& entry, std::vector<fs::path> dirs = {},
                          std::vector<std::pair<std::string, std::string>> pre = {}) {
  sk::ResolveOptions o;
  o.include_dirs = std::move(dirs);
  o.predefines = std::move(pre);
  return sk::resolve_file(entry, o);
}

// The resolved text, one line per line.
std::string joined(const sk::ResolveResult& r) {
  std::string s;
  for (const auto& l : r.lines) s += l.text + "\n";
  return s;
}

int count(const std::string& hay, const std::string& needle) {
  int n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

std::string disp(const fs::path& p) { return sk::display_path(fs::absolute(p).lexically_normal()); }

const sk::Diagnostic* first_error(const sk::ResolveResult& r) {
  for (const auto& d : r.diags)
    if (d.severity == sk::Severity::Error) return &d;
  return nullptr;
}

// Writes `entry` (with `text`) and resolves it: the first error (std::nullopt when none).
std::optional<sk::Diagnostic> error_of(const TempDir& t, const std::string& entry, const std::string& text) {
  auto r = resolve(t.write(entry, text));
  const auto* d = first_error(r);
  if (!d) return std::nullopt;
  return *d;
}

// Writes `module` (with `text`) and an `entry` that includes it; the entry's first error.
std::optional<sk::Diagnostic> error_in_module(const TempDir& t, const std::string& module,
                                              const std::string& text, const std::string& entry) {
  t.write(module, text);
  return error_of(t, entry, "#include \"" + module + "\"\n");
}

TEST(foundationResolver, DiamondPastesEachFileOnce) {
  fs::path a = fs::path(FOUNDATION_FIXTURES) / "diamond" / "a.frag";
  auto r = resolve(a);
  ASSERT_TRUE(r.ok()) << (r.diags.empty() ? "" : sk::format_gcc(r.diags[0]));
  ASSERT_EQ(r.files.size(), 4u);
  EXPECT_EQ(fs::path(r.paths[0]).filename(), "a.frag");
  EXPECT_EQ(fs::path(r.paths[1]).filename(), "b.glsl");
  EXPECT_EQ(fs::path(r.paths[2]).filename(), "d.glsl");
  EXPECT_EQ(fs::path(r.paths[3]).filename(), "c.glsl");
  std::string text = joined(r);
  EXPECT_EQ(count(text, "DIAMOND_D_MARKER"), 1);
  EXPECT_EQ(count(text, "float sk_d()"), 1);
  EXPECT_EQ(count(text, "#include"), 0);
  // d comes before b's body, which comes before c's.
  EXPECT_LT(text.find("sk_d() {"), text.find("sk_b() {"));
  EXPECT_LT(text.find("sk_b() {"), text.find("sk_c() {"));
  // Each line keeps its origin.
  for (const auto& l : r.lines)
    if (l.text.find("DIAMOND_D_MARKER") != std::string::npos) {
      EXPECT_EQ(l.file, 2);
      EXPECT_EQ(l.line, 1);
    }
}

TEST(foundationResolver, IncludeGuardsAndPragmaOnceHonoured) {
  TempDir t;
  // g2 uses the same guard as g1: after g1 it is inactive, so its #include is not followed.
  t.write("g1.glsl", "#ifndef SK_G\n#define SK_G\nfloat g1() { return 1.0; }\n#endif\n");
  t.write("g2.glsl",
          "#ifndef SK_G\n#define SK_G\n#include \"missing_behind_guard.glsl\"\nfloat g2;\n#endif\n");
  t.write("p.glsl", "#pragma once\nfloat p_marker() { return 2.0; }\n");
  t.write("q.glsl", "#include \"p.glsl\"\nfloat q() { return p_marker(); }\n");
  fs::path a = t.write("a.frag",
                       "#include \"g1.glsl\"\n#include \"g2.glsl\"\n#include \"g1.glsl\"\n"
                       "#include \"p.glsl\"\n#include \"q.glsl\"\n#include \"p.glsl\"\n"
                       "void main() {}\n");
  auto r = resolve(a);
  ASSERT_TRUE(r.ok()) << sk::format_gcc(r.diags.at(0));
  std::string text = joined(r);
  EXPECT_EQ(count(text, "float g1()"), 1);
  EXPECT_EQ(count(text, "float p_marker()"), 1);
  EXPECT_EQ(count(text, "#pragma once"), 0);
  // Not followed (the file does not exist), and inactive text is left out of the output.
  EXPECT_EQ(count(text, "missing_behind_guard"), 0);
  EXPECT_EQ(r.files.size(), 5u);  // a, g1, g2, p, q
}

TEST(foundationResolver, SearchOrderRelativeFirstThenIncludeDirsInOrder) {
  TempDir t;
  t.write("src/x.glsl", "float which_x = 0.0; // SRC\n");
  t.write("inc1/x.glsl", "float which_x = 1.0; // INC1\n");
  t.write("inc2/x.glsl", "float which_x = 2.0; // INC2\n");
  t.write("inc1/y.glsl", "float which_y = 1.0; // INC1\n");
  t.write("inc2/y.glsl", "float which_y = 2.0; // INC2\n");
  t.write("inc2/sub/z.glsl", "float which_z = 2.0; // INC2\n");
  fs::path a = t.write("src/a.frag",
                       "#include \"x.glsl\"\n#include \"y.glsl\"\n#include \"sub/z.glsl\"\n");
  std::vector<fs::path> dirs{t / "inc1", t / "inc2"};
  auto r = resolve(a, dirs);
  ASSERT_TRUE(r.ok()) << sk::format_gcc(r.diags.at(0));
  ASSERT_EQ(r.paths.size(), 4u);
  EXPECT_EQ(r.paths[1], (t / "src/x.glsl").lexically_normal());
  EXPECT_EQ(r.paths[2], (t / "inc1/y.glsl").lexically_normal());
  EXPECT_EQ(r.paths[3], (t / "inc2/sub/z.glsl").lexically_normal());
  std::string text = joined(r);
  EXPECT_NE(text.find("which_x = 0.0; // SRC"), std::string::npos);
  EXPECT_NE(text.find("which_y = 1.0; // INC1"), std::string::npos);
  EXPECT_EQ(text.find("INC2\nfloat which_y"), std::string::npos);

  // Reversed include dirs: inc2 wins for y.
  std::vector<fs::path> rev{t / "inc2", t / "inc1"};
  auto r2 = resolve(a, rev);
  ASSERT_TRUE(r2.ok());
  EXPECT_EQ(r2.paths[2], (t / "inc2/y.glsl").lexically_normal());
  // Without the file beside the source, the first include dir wins.
  fs::remove(t / "src/x.glsl");
  auto r3 = resolve(a, dirs);
  ASSERT_TRUE(r3.ok());
  EXPECT_EQ(r3.paths[1], (t / "inc1/x.glsl").lexically_normal());
}

TEST(foundationResolver, AngleBracketIncludeIsAnError) {
  TempDir t;
  t.write("x.glsl", "float x;\n");
  fs::path a = t.write("a.frag", "// top\n\n#include <x.glsl>\nvoid main() {}\n");
  auto r = resolve(a, {t.path()});
  ASSERT_FALSE(r.ok());
  const auto* d = first_error(r);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(a));
  EXPECT_EQ(d->line, 3);
  EXPECT_EQ(d->column, 10);
  EXPECT_EQ(d->origin, "resolve");
  EXPECT_NE(d->message.find("angle-bracket includes are not supported"), std::string::npos);
  EXPECT_NE(d->message.find("#include \"path\""), std::string::npos);
}

TEST(foundationResolver, MissingIncludeNamesIncludingFileAndLine) {
  TempDir t;
  t.write("mid.glsl", "// mid\n// mid 2\n  #include \"nowhere.glsl\"\n");
  fs::path a = t.write("a.frag", "#include \"mid.glsl\"\nvoid main() {}\n");
  auto r = resolve(a, {t / "inc"});
  ASSERT_FALSE(r.ok());
  const auto* d = first_error(r);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(t / "mid.glsl"));
  EXPECT_EQ(d->line, 3);
  EXPECT_EQ(d->column, 12);
  EXPECT_EQ(d->message,
            "cannot find \"nowhere.glsl\" (searched beside this file and in the include folders)");
  EXPECT_EQ(sk::format_gcc(*d), disp(t / "mid.glsl") + ":3:12: error: " + d->message);
}

TEST(foundationResolver, CycleReportsWholeChainAndClosingInclude) {
  TempDir t;
  fs::path a = t.write("a.glsl", "// a\n#include \"b.glsl\"\nvoid main() {}\n");
  fs::path b = t.write("b.glsl", "// b\n// b\n// b\n#include \"a.glsl\"\n");
  auto r = resolve(a);
  ASSERT_FALSE(r.ok());
  const auto* d = first_error(r);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message, "include cycle: " + disp(a) + " -> " + disp(b) + " -> " + disp(a));
  EXPECT_NE(d->message.find("a.glsl -> "), std::string::npos);
  EXPECT_EQ(d->file, disp(b));
  EXPECT_EQ(d->line, 4);
  EXPECT_EQ(d->column, 10);

  // Three files: a -> b -> c -> b.
  TempDir u;
  fs::path a3 = u.write("a.glsl", "#include \"b.glsl\"\n");
  fs::path b3 = u.write("b.glsl", "#include \"c.glsl\"\n");
  fs::path c3 = u.write("c.glsl", "\n#include \"b.glsl\"\n");
  auto r3 = resolve(a3);
  const auto* d3 = first_error(r3);
  ASSERT_NE(d3, nullptr);
  EXPECT_EQ(d3->message, "include cycle: " + disp(b3) + " -> " + disp(c3) + " -> " + disp(b3));
  EXPECT_EQ(d3->file, disp(c3));
  EXPECT_EQ(d3->line, 2);
}

TEST(foundationResolver, CommentedAndInactiveIncludesNotFollowed) {
  TempDir t;
  t.write("live.glsl", "float live_marker;\n");
  fs::path a = t.write("a.frag",
                       "/* #include \"gone1.glsl\" */\n"
                       "// #include \"gone2.glsl\"\n"
                       "/*\n"
                       "#include \"gone3.glsl\"\n"
                       "*/\n"
                       "#if 0\n"
                       "#include \"gone4.glsl\"\n"
                       "#endif\n"
                       "#ifdef NOT_DEFINED\n"
                       "#include \"gone5.glsl\"\n"
                       "#else\n"
                       "#include \"live.glsl\"\n"
                       "#endif\n"
                       "#if defined(NOT_DEFINED) && NOT_DEFINED > 1\n"
                       "#include \"gone6.glsl\"\n"
                       "#elif 1\n"
                       "#endif\n"
                       "void main() {}\n");
  auto r = resolve(a);
  ASSERT_TRUE(r.ok()) << sk::format_gcc(r.diags.at(0));
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(fs::path(r.paths[1]).filename(), "live.glsl");
  EXPECT_NE(joined(r).find("float live_marker;"), std::string::npos);
  // Line numbers stay right after the skipped and included lines.
  for (const auto& l : r.lines)
    if (l.text == "void main() {}") {
      EXPECT_EQ(l.line, 18);
    }
}

TEST(foundationResolver, DefineSelectsModule) {
  TempDir t;
  t.write("one.glsl", "float model_one;\n");
  t.write("two.glsl", "float model_two;\n");
  fs::path a = t.write("a.frag",
                       "#if SK_X == 2\n#include \"two.glsl\"\n#else\n#include \"one.glsl\"\n#endif\n");
  auto r2 = resolve(a, {}, {{"SK_X", "2"}});
  ASSERT_TRUE(r2.ok());
  ASSERT_EQ(r2.files.size(), 2u);
  EXPECT_EQ(fs::path(r2.paths[1]).filename(), "two.glsl");
  auto r1 = resolve(a, {}, {{"SK_X", "1"}});
  ASSERT_TRUE(r1.ok());
  ASSERT_EQ(r1.files.size(), 2u);
  EXPECT_EQ(fs::path(r1.paths[1]).filename(), "one.glsl");
  auto r0 = resolve(a);
  ASSERT_TRUE(r0.ok());
  EXPECT_EQ(fs::path(r0.paths.at(1)).filename(), "one.glsl");
  // A macro defined in a source counts too, as does an expression through another macro.
  fs::path b = t.write("b.frag", "#define SK_Y 1\n#define SK_X (SK_Y + 1)\n"
                                 "#if SK_X == 2\n#include \"two.glsl\"\n#endif\n");
  auto rb = resolve(b);
  ASSERT_TRUE(rb.ok());
  EXPECT_EQ(fs::path(rb.paths.at(1)).filename(), "two.glsl");
}

TEST(foundationResolver, UnclosedQuoteReportsLineAndColumn) {
  TempDir t;
  auto d = error_of(t, "a.frag", "void f();\n#include \"b.glsl\n");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->file, disp(t / "a.frag"));
  EXPECT_EQ(d->line, 2);
  EXPECT_EQ(d->column, 17);  // where the closing quote is missing: the end of the line
  EXPECT_EQ(d->message, "missing closing '\"' in #include");
}

TEST(foundationResolver, UnbalancedConditionals) {
  TempDir t;
  auto d = error_of(t, "a.frag", "\n#ifdef X\nfloat a;\n");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 2);
  EXPECT_EQ(d->message, "#if without a matching #endif");
  EXPECT_EQ(d->file, disp(t / "a.frag"));

  auto db = error_of(t, "b.frag", "float b;\n\n  #endif\n");
  ASSERT_TRUE(db.has_value());
  EXPECT_EQ(db->line, 3);
  EXPECT_EQ(db->column, 3);
  EXPECT_EQ(db->message, "#endif without a matching #if");

  fs::path c = t.write("c.frag", "#if 1\n#else\n#elif 1\n#endif\n#else\n");
  auto rc = resolve(c);
  std::vector<std::pair<int, std::string>> got;
  for (const auto& x : rc.diags) got.emplace_back(x.line, x.message);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], std::make_pair(3, std::string("#elif without a matching #if")));
  EXPECT_EQ(got[1], std::make_pair(5, std::string("#else without a matching #if")));

  // An #if left open in an included file is reported in that file.
  auto de = error_in_module(t, "open.glsl", "#if 1\n", "e.frag");
  ASSERT_TRUE(de.has_value());
  EXPECT_EQ(de->file, disp(t / "open.glsl"));
  EXPECT_EQ(de->line, 1);
}

TEST(foundationResolver, VersionInModuleIsAnError) {
  TempDir t;
  auto d = error_in_module(t, "m.glsl", "// module\n#version 450\nfloat m;\n", "a.frag");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->file, disp(t / "m.glsl"));
  EXPECT_EQ(d->line, 2);
  EXPECT_EQ(d->column, 1);
  EXPECT_NE(d->message.find("#version in a source"), std::string::npos);
}

// A test on a GL_ name that is neither predefined nor known absent (an extension macro, ES
// 1.00's GL_FRAGMENT_PRECISION_HIGH) is the compiler's to decide: the whole group is kept,
// every branch with its text, directives included; #elif on one makes the rest the driver's.
TEST(foundationResolver, DriverMacroKeepsEveryBranch) {
  TempDir t;
  t.write("deriv.glsl", "float with_derivatives;\n");
  fs::path a = t.write("a.frag",
                       "#ifdef GL_FRAGMENT_PRECISION_HIGH\nfloat high;\n#else\nfloat medium;\n#endif\n"
                       "#if SK_A && defined(GL_OES_standard_derivatives)\n#include \"deriv.glsl\"\n#endif\n"
                       "#if SK_B\nfloat b_taken;\n#elif GL_EXT_frag_depth\nfloat frag_depth;\n#else\nfloat neither;\n#endif\n"
                       "#if SK_A\nfloat a_taken;\n#elif GL_EXT_frag_depth\nfloat never;\n#endif\n");
  auto r = resolve(a, {}, {{"SK_A", "1"}, {"SK_B", "0"}});
  ASSERT_TRUE(r.ok());
  const std::string text = joined(r);
  for (const char* kept : {"#ifdef GL_FRAGMENT_PRECISION_HIGH", "float high;", "#else", "float medium;",
                           "float with_derivatives;", "#elif GL_EXT_frag_depth", "float frag_depth;",
                           "float neither;", "float a_taken;"})
    EXPECT_NE(text.find(kept), std::string::npos) << kept << " in\n" << text;
  EXPECT_EQ(text.find("float b_taken;"), std::string::npos) << text;  // SK_B is 0: decided here
  EXPECT_EQ(text.find("float never;"), std::string::npos) << text;    // SK_A taken: the rest is dead
  // Predefined, or known absent: decided here as before.
  sk::ResolveOptions o;
  o.predefines = {{"GL_FRAGMENT_PRECISION_HIGH", "1"}};
  auto hi = sk::resolve_file(a, o);
  EXPECT_EQ(joined(hi).find("float medium;"), std::string::npos);
  o.predefines.clear();
  o.absent_gl_macros = {"GL_FRAGMENT_PRECISION_HIGH"};
  auto lo = sk::resolve_file(a, o);
  EXPECT_EQ(joined(lo).find("float high;"), std::string::npos);
  EXPECT_NE(joined(lo).find("float medium;"), std::string::npos);
}

}  // namespace
