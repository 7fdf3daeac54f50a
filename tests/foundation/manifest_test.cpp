// manifest.toml: every error names manifest.toml:LINE:COL exactly.
#include <gtest/gtest.h>

#include "common/source_file.h"
#include "manifest/manifest.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

using Lines = std::vector<std::string>;

// Lines 1-11 of a valid manifest; tests replace single lines.
Lines base_lines() {
  return {"[package]",                 // 1
          "name = \"p\"",              // 2
          "version = \"1\"",           // 3
          "[build]",                   // 4
          "include_dirs = [\"inc\"]",  // 5
          "targets = [\"120\", \"450\"]",  // 6
          "spirv = false",             // 7
          "[[program]]",               // 8
          "name = \"a\"",              // 9
          "vertex = \"a.vert\"",       // 10
          "fragment = \"a.frag\""};    // 11
}

class foundationManifest : public ::testing::Test {
 protected:
  void SetUp() override {
    t_.write("inc/m.glsl", "float m;\n");
    t_.write("a.vert", "void main() { gl_Position = vec4(0.0); }\n");
    t_.write("a.frag", "void main() { SK_FRAG_COLOR = vec4(1.0); }\n");
  }
  std::string path() const { return sk::display_path((t_ / "manifest.toml").lexically_normal()); }

  // Loads the lines; returns the InputError's diagnostic (fails the test when none).
  sk::Diagnostic error_of(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    t_.write("manifest.toml", s);
    try {
      sk::load_manifest(t_ / "manifest.toml");
    } catch (const sk::InputError& e) {
      return e.diag;
    }
    ADD_FAILURE() << "no error for:\n" << s;
    return {};
  }
  void expect_at(const std::vector<std::string>& lines, int line, int col, const std::string& msg) {
    sk::Diagnostic d = error_of(lines);
    EXPECT_EQ(d.file, path());
    EXPECT_EQ(d.origin, "manifest");
    EXPECT_EQ(d.severity, sk::Severity::Error);
    EXPECT_EQ(d.line, line) << sk::format_gcc(d);
    EXPECT_EQ(d.column, col) << sk::format_gcc(d);
    EXPECT_NE(d.message.find(msg), std::string::npos) << sk::format_gcc(d);
    EXPECT_EQ(sk::format_gcc(d).rfind(path() + ":" + std::to_string(line) + ":" +
                                          std::to_string(col) + ": error: ",
                                      0),
              0u)
        << sk::format_gcc(d);
  }
  ft::TempDir t_;
};

TEST_F(foundationManifest, ValidManifestLoads) {
  std::string s;
  for (const auto& l : base_lines()) s += l + "\n";
  t_.write("manifest.toml", s);
  sk::Manifest m = sk::load_manifest(t_ / "manifest.toml");
  EXPECT_EQ(m.name, "p");
  EXPECT_EQ(m.version, "1");
  ASSERT_EQ(m.targets.size(), 2u);
  EXPECT_EQ(m.targets[0].name(), "120");
  EXPECT_EQ(m.targets[1].name(), "450");
  ASSERT_EQ(m.include_dirs.size(), 1u);
  EXPECT_EQ(m.include_dirs[0], (t_ / "inc").lexically_normal());
  ASSERT_EQ(m.programs.size(), 1u);
  EXPECT_EQ(m.programs[0].name, "a");
  EXPECT_EQ(m.programs[0].line, 8);
  EXPECT_EQ(m.programs[0].fragment, (t_ / "a.frag").lexically_normal());
}

TEST_F(foundationManifest, BrokenSyntax) {
  auto l = base_lines();
  l[2] = "version = = \"1\"";
  sk::Diagnostic d = error_of(l);
  EXPECT_EQ(d.file, path());
  EXPECT_EQ(d.line, 3) << sk::format_gcc(d);
  EXPECT_EQ(d.column, 11) << sk::format_gcc(d);
  EXPECT_FALSE(d.message.empty());

  auto u = base_lines();
  u[8] = "name = \"a";  // unterminated string
  sk::Diagnostic du = error_of(u);
  EXPECT_EQ(du.line, 9) << sk::format_gcc(du);
  EXPECT_GT(du.column, 0);

  auto h = base_lines();
  h[3] = "[build";
  sk::Diagnostic dh = error_of(h);
  EXPECT_EQ(dh.line, 4) << sk::format_gcc(dh);
  EXPECT_GT(dh.column, 0);
}

// One broken manifest: base_lines() with an edit, and the error it must give.
struct ErrorCase {
  const char* name;                            // the test's name
  void (*edit)(Lines& l);                      // on base_lines(), 0-based
  int line, col;
  const char* message;                         // a part of the error's message
};
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.name; }

const ErrorCase kErrorCases[] = {
    {"UnknownKeyTop", [](Lines& l) { l.insert(l.begin(), "colour = 1"); },
     1, 1, "unknown key 'colour' in the manifest"},
    {"UnknownKeyPackage",
     [](Lines& l) {
       l[2] = "  versoin = \"1\"";
       l.insert(l.begin() + 3, "version = \"1\"");
     },
     3, 3, "unknown key 'versoin' in [package]"},
    {"UnknownKeyBuild", [](Lines& l) { l[6] = "spirvv = true"; },
     7, 1, "unknown key 'spirvv' in [build]"},
    {"UnknownKeyProgram", [](Lines& l) { l.push_back("   frag = \"x\""); },
     12, 4, "unknown key 'frag' in [[program]]"},
    {"WrongTypeTargets", [](Lines& l) { l[5] = "targets = \"120\""; },
     6, 11, "'targets' in [build] must be an array of strings"},
    {"WrongTypePackageName", [](Lines& l) { l[1] = "name = 5"; },
     2, 8, "'name' in [package] must be a string"},
    {"WrongTypeSpirv", [](Lines& l) { l[6] = "spirv = \"yes\""; },
     7, 9, "'spirv' must be true or false"},
    {"WrongTypeProgramName", [](Lines& l) { l[8] = "name = true"; },
     9, 8, "'name' in [[program]] must be a string"},
    {"MissingPackage", [](Lines& l) { l.erase(l.begin(), l.begin() + 3); },
     1, 1, "the manifest needs a [package] table"},
    {"MissingFragmentFile", [](Lines& l) { l[10] = "fragment = \"nope.frag\""; },
     11, 12, "fragment source 'nope.frag' does not exist"},
    {"MissingVertexFile", [](Lines& l) { l[9] = "vertex =   \"sub/none.vert\""; },
     10, 12, "vertex source 'sub/none.vert' does not exist"},
    {"MissingIncludeDir", [](Lines& l) { l[4] = "include_dirs = [\"inc\", \"nodir\"]"; },
     5, 24, "include dir 'nodir' does not exist"},
    {"UnknownBuildTarget", [](Lines& l) { l[5] = "targets = [\"120\", \"999\"]"; },
     6, 19, "unknown target '999'"},
    {"UnknownProgramTarget", [](Lines& l) { l.push_back("targets = [\"450es\"]"); },
     12, 12, "unknown target '450es'"},
    {"DuplicateProgramName",
     [](Lines& l) {
       for (const char* x : {"[[program]]", "name = \"a\"", "vertex = \"a.vert\"", "fragment = \"a.frag\""})
         l.push_back(x);
     },
     13, 8, "program 'a' is listed twice"},
};

class foundationManifestError : public foundationManifest,
                                public ::testing::WithParamInterface<ErrorCase> {};

TEST_P(foundationManifestError, NamesLineAndColumn) {
  const ErrorCase& c = GetParam();
  auto l = base_lines();
  c.edit(l);
  expect_at(l, c.line, c.col, c.message);
}

INSTANTIATE_TEST_SUITE_P(Cases, foundationManifestError, ::testing::ValuesIn(kErrorCases),
                         [](const ::testing::TestParamInfo<ErrorCase>& i) { return std::string(i.param.name); });

TEST_F(foundationManifest, MissingManifestFile) {
  try {
    sk::load_manifest(t_ / "absent.toml");
    ADD_FAILURE() << "no error";
  } catch (const sk::InputError& e) {
    EXPECT_EQ(e.diag.file, sk::display_path((t_ / "absent.toml").lexically_normal()));
    EXPECT_EQ(e.diag.message, "no such file");
    EXPECT_EQ(e.diag.origin, "manifest");
  }
}

TEST(foundationDefines, ParseDefine) {
  std::pair<std::string, std::string> d;
  ASSERT_TRUE(sk::parse_define("SK_X=2", &d));
  EXPECT_EQ(d, std::make_pair(std::string("SK_X"), std::string("2")));
  ASSERT_TRUE(sk::parse_define("FLAG", &d));
  EXPECT_EQ(d, std::make_pair(std::string("FLAG"), std::string()));
  EXPECT_FALSE(sk::parse_define("2X=1", &d));
  EXPECT_FALSE(sk::parse_define("=1", &d));
  EXPECT_FALSE(sk::parse_define("A-B=1", &d));
}

}  // namespace
