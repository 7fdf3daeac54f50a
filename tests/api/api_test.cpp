// shadekit::Package: the bundled programs as `shadekit build` writes them, in-memory
// sources, and diagnostics for a broken module.
#include <gtest/gtest.h>

#include <algorithm>

#include "api_util.h"
#include "shadekit/shadekit.h"

namespace {

namespace fs = std::filesystem;
using shadekit::BuildOptions;
using shadekit::Package;

const char* ext(shadekit::Stage s) { return s == shadekit::Stage::Vertex ? "vert" : "frag"; }

// Builds with the CLI (no Mesa, the same options) and compares every stage, line map and
// reflection of lambert and uber for 450 and 120 with the API's. The CLI runs outside the
// source tree, so both name files by absolute path in the line maps.
void expect_same_as_cli(const std::string& cli_options, const BuildOptions& options) {
  ft::TempDir dir;
  fs::path manifest = fs::path(ft::source_dir()) / "manifest.toml";
  auto r = ft::run_cli("build --no-mesa --target 450 --target 120 --manifest " + ft::shell_quote(manifest.string()) +
                           " --out out " + cli_options,
                       dir.path());
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  Package p = Package::from_manifest(manifest.string());
  ASSERT_TRUE(p.ok());
  for (const std::string program : {"lambert", "uber"}) {
    for (const std::string target : {"450", "120"}) {
      SCOPED_TRACE(program + " " + target);
      shadekit::ProgramResult pr = p.build(program, target, options);
      ASSERT_TRUE(pr.ok) << (pr.diagnostics.empty() ? "" : shadekit::format_diagnostic(pr.diagnostics.front()));
      ASSERT_EQ(pr.stages.size(), 2u);
      fs::path out = dir / ("out/" + target);
      for (const auto& s : pr.stages) {
        std::string base = program + "." + ext(s.stage);
        EXPECT_EQ(s.text, ft::read_file(out / base)) << base;
        EXPECT_EQ(s.line_map_json, ft::read_file(out / (base + ".map.json"))) << base;
      }
      ASSERT_TRUE(pr.reflection.has_value());
      EXPECT_EQ(pr.reflection->json, ft::read_file(out / (program + ".reflect.json")));
      EXPECT_FALSE(pr.dependencies.empty());
    }
  }
}

TEST(api, BundledProgramsEqualTheBuild) { expect_same_as_cli("", BuildOptions{}); }

TEST(api, BundledProgramsEqualTheBuildStrippedWithDefines) {
  BuildOptions o;
  o.strip = true;
  o.defines = {{"SK_MAX_LIGHTS", "1"}};
  expect_same_as_cli("--strip -D SK_MAX_LIGHTS=1", o);
}

TEST(api, ReflectionStruct) {
  Package p = Package::from_manifest((fs::path(ft::source_dir()) / "manifest.toml").string());
  shadekit::ProgramResult r = p.build("uber", "450");
  ASSERT_TRUE(r.ok);
  ASSERT_TRUE(r.reflection);
  EXPECT_FALSE(r.reflection->blocks.empty());  // the manifest asks for uniform blocks
  EXPECT_FALSE(r.reflection->attributes.empty());
  EXPECT_FALSE(r.reflection->selectors.empty());  // the uber program picks models at run time
  for (const auto& b : r.reflection->blocks) EXPECT_GE(b.buffer_size, b.size) << b.name;
}

shadekit::Sources memory_sources() {
  shadekit::Sources s;
  s.files = {
      {"lib/util.glsl", "#ifndef UTIL_GLSL\n#define UTIL_GLSL\nfloat half_of(float x) { return 0.5 * x; }\n#endif\n"},
      {"lib/color.glsl", "#include \"util.glsl\"\nvec3 tint(vec3 c) { return vec3(half_of(c.r), c.g, c.b); }\n"},
      {"prog/a.vert", "void main() {\n  gl_Position = SK_FTRANSFORM();\n}\n"},
      {"prog/a.frag", "#include \"color.glsl\"\nvoid main() {\n  SK_FRAG_COLOR = vec4(tint(vec3(1.0)), 1.0);\n}\n"},
  };
  s.include_dirs = {"lib"};
  s.programs = {{"mem", "prog/a.vert", "prog/a.frag", {}, {"450", "120"}}};
  return s;
}

TEST(api, InMemorySources) {
  Package p = Package::from_sources(memory_sources());
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.in_memory());
  EXPECT_EQ(p.targets("mem"), (std::vector<std::string>{"450", "120"}));
  for (const std::string target : {"450", "120"}) {
    shadekit::ProgramResult r = p.build("mem", target);
    ASSERT_TRUE(r.ok) << (r.diagnostics.empty() ? "" : shadekit::format_diagnostic(r.diagnostics.front()));
    ASSERT_EQ(r.stages.size(), 2u);
    EXPECT_NE(r.stages[1].text.find("float half_of(float x)"), std::string::npos);  // lib/util.glsl, via color
    EXPECT_NE(r.stages[1].text.find("vec3 tint(vec3 c)"), std::string::npos);
    EXPECT_NE(r.stages[1].line_map_json.find("lib/util.glsl"), std::string::npos);
    EXPECT_EQ(r.dependencies,
              (std::vector<std::string>{"prog/a.vert", "prog/a.frag", "lib/color.glsl", "lib/util.glsl"}));
  }
  // Nothing of it is on disk: a disk package with the same names finds nothing.
  shadekit::Sources disk = memory_sources();
  disk.files.clear();
  disk.root = ft::source_dir();
  EXPECT_FALSE(Package::from_sources(disk).ok());
}

TEST(api, InMemoryEditAndError) {
  Package p = Package::from_sources(memory_sources());
  ASSERT_TRUE(p.set_file("lib/util.glsl", "float half_of(float x) {\n  return 0.25 * x;\n}\n"));
  shadekit::ProgramResult r = p.build("mem", "450");
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.stages[1].text.find("return 0.25 * x;"), std::string::npos);
  // An undeclared name on line 2, column 10 of the in-memory module.
  ASSERT_TRUE(p.set_file("lib/util.glsl", "float half_of(float x) {\n  return broken_name * x;\n}\n"));
  r = p.build("mem", "450");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.stages.empty());
  bool found = false;
  for (const auto& d : r.diagnostics)
    found = found || (d.file == "lib/util.glsl" && d.line == 2 && d.column > 0 && d.severity == shadekit::Severity::Error);
  EXPECT_TRUE(found) << (r.diagnostics.empty() ? "no diagnostics" : shadekit::format_diagnostic(r.diagnostics.front()));
}

TEST(api, ErrorInAModuleOnDisk) {
  ft::TempDir dir;
  fs::path manifest = apitest::copy_package(dir);
  fs::path module = dir / "glsl/shadekit/lambert.glsl";
  std::string text = ft::read_file(module);
  text += "float sk_broken_here() { return sk_no_such_name; }\n";
  int line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  apitest::save_in_place(module, text);
  Package p = Package::from_manifest(manifest.string());
  ASSERT_TRUE(p.ok());
  for (const std::string target : {"450", "120"}) {
    shadekit::ProgramResult r = p.build("lambert", target);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.stages.empty());
    EXPECT_FALSE(r.reflection);
    bool found = false;
    for (const auto& d : r.diagnostics)
      found = found || (d.file.size() >= 26 && d.file.compare(d.file.size() - 26, 26, "glsl/shadekit/lambert.glsl") == 0 &&
                        d.line == line && d.column > 0 && d.severity == shadekit::Severity::Error &&
                        shadekit::format_diagnostic(d).find(":" + std::to_string(line) + ":") != std::string::npos);
    EXPECT_TRUE(found) << (r.diagnostics.empty() ? "none" : shadekit::format_diagnostic(r.diagnostics.front()));
  }
  // A missing include is the resolver's error, with its column.
  apitest::save_in_place(module, "#include \"no_such_module.glsl\"\n");
  shadekit::ProgramResult r = p.build("lambert", "450");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.front().line, 1);
  EXPECT_EQ(r.diagnostics.front().column, 10);
  EXPECT_EQ(r.diagnostics.front().origin, "resolve");
}

TEST(api, BadInputGivesDiagnosticsNotExceptions) {
  Package missing = Package::from_manifest("/no/such/manifest.toml");
  EXPECT_FALSE(missing.ok());
  EXPECT_FALSE(missing.diagnostics().empty());
  EXPECT_FALSE(missing.build("lambert", "450").ok);
  Package p = Package::from_manifest((fs::path(ft::source_dir()) / "manifest.toml").string());
  EXPECT_FALSE(p.build("no-such-program", "450").ok);
  EXPECT_FALSE(p.build("lambert", "999").ok);
}

}  // namespace
