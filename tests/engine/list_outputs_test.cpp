// shadekit build --list-outputs: exactly the files the same build writes (build/program_outputs.h
// names them for both), byte-identical on every run, nothing built or written, a SETTINGS
// hash per program that changes with that program's table, the shared tables and the options,
// and one FILE:LINE:COL message with exit 2 for a broken manifest.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../foundation/test_util.h"

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = ft::source_dir();

struct Listing {
  std::vector<std::string> programs;               // from the "# program NAME SETTINGS" lines, in order
  std::map<std::string, std::string> settings;     // program -> SETTINGS
  std::vector<std::string> paths;                  // in the order listed
};

Listing parse(const std::string& text) {
  Listing l;
  std::istringstream in(text);
  std::string line, program;
  while (std::getline(in, line)) {
    if (line.rfind("# program ", 0) == 0) {
      std::istringstream w(line.substr(10));
      std::string hash;
      w >> program >> hash;
      EXPECT_EQ(hash.size(), 16u) << line;
      EXPECT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos) << line;
      l.programs.push_back(program);
      l.settings[program] = hash;
    } else {
      EXPECT_FALSE(program.empty()) << "a path before any '# program' line: " << line;
      EXPECT_FALSE(line.empty());
      EXPECT_EQ(line.front(), '/') << "not absolute: " << line;
      l.paths.push_back(line);
    }
  }
  return l;
}

// Lists, then builds with the same options (glslang only), and compares the file sets.
void expect_listing_is_the_build(const std::string& options) {
  SCOPED_TRACE(options);
  ft::TempDir t;
  const fs::path out = t / "out";
  const std::string base = fmt::format("build --manifest {} --out {} {}", ft::shell_quote((kRoot / "manifest.toml").string()),
                                       ft::shell_quote(out.string()), options);
  ft::CliResult l = ft::run_cli(base + " --list-outputs", kRoot);
  ASSERT_EQ(l.code, 0) << l.err;
  EXPECT_EQ(l.err, "");
  EXPECT_FALSE(fs::exists(out)) << "--list-outputs writes nothing";
  std::vector<std::string> listed = parse(l.out).paths;
  std::vector<std::string> sorted = listed;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a file listed twice";
  ft::CliResult b = ft::run_cli(base + " --no-mesa", kRoot);
  ASSERT_EQ(b.code, 0) << b.err << b.out;
  std::vector<std::string> written;
  for (const auto& [rel, content] : ft::tree(out)) written.push_back((out / rel).generic_string());
  EXPECT_EQ(sorted, written);
}

TEST(listOutputs, ListsExactlyTheFilesTheBuildWrites) {
  expect_listing_is_the_build("--depfile");  // the manifest's outputs: blocks, reflection, headers, Vulkan
  expect_listing_is_the_build("--spirv --strip --depfile --target 330 --target 420 --target 100es --program toon");
  expect_listing_is_the_build("--no-reflect --no-header --program uber --program lambert --target 460 --target 120 "
                              "--target 460");
  expect_listing_is_the_build("--no-uniform-blocks --target 450 --target 300es --target 330compat --program gouraud");
}

TEST(listOutputs, ByteIdenticalInManifestOrderAndNamesTheDepfiles) {
  const std::string cmd = "build --out out --depfile --program toon --program lambert --list-outputs";
  ft::CliResult a = ft::run_cli(cmd, kRoot), b = ft::run_cli(cmd, kRoot);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  Listing l = parse(a.out);
  EXPECT_EQ(l.programs, (std::vector<std::string>{"lambert", "toon"}));
  auto listed = [&](const std::string& rel) {
    return std::any_of(l.paths.begin(), l.paths.end(),
                       [&](const std::string& p) { return p.size() > rel.size() && p.ends_with("/out/" + rel); });
  };
  for (const char* f : {"120/lambert.vert", "120/lambert.vert.map.json", "120/lambert.vert.d", "450/toon.frag.vk.spv",
                        "300es/toon.reflect.json", "include/toon.h", "toon.d", "lambert.d"})
    EXPECT_TRUE(listed(f)) << f << "\n" << a.out;
  EXPECT_FALSE(listed("120/lambert.vert.spv")) << "no SPIR-V without --spirv, none for 1.20";
  EXPECT_FALSE(listed("300es/toon.frag.vk.spv")) << "no Vulkan SPIR-V for ES";
  EXPECT_EQ(l.paths.back().substr(l.paths.back().rfind('/')), "/toon.d") << "the program's depfile last";
}

TEST(listOutputs, SettingsChangeWithWhatTheProgramsBuildReads) {
  ft::TempDir t;
  const fs::path glsl = kRoot / "glsl";
  auto manifest = [&](const std::string& common_defines, const std::string& b_defines, const std::string& comment) {
    return fmt::format("[package]\nname = \"p\"\nversion = \"1\"\n[build]\ninclude_dirs = [\"{0}\"]\n"
                       "targets = [\"450\"]\n[defines]\n{1}\n[[program]]\nname = \"a\"\nvertex = \"{2}\"\n"
                       "fragment = \"{3}\"\n{4}\n[[program]]\nname = \"b\"\nvertex = \"{2}\"\nfragment = \"{3}\"\n"
                       "defines = {{ {5} }}\n",
                       glsl.string(), common_defines, (glsl / "programs/lambert/lambert.vert").string(),
                       (glsl / "programs/lambert/lambert.frag").string(), comment, b_defines);
  };
  auto settings = [&](const std::string& extra = "", const std::string& out = "out") {
    ft::CliResult r = ft::run_cli(fmt::format("build --out {} --list-outputs {}", out, extra), t.path());
    EXPECT_EQ(r.code, 0) << r.err;
    return parse(r.out).settings;
  };
  t.write("manifest.toml", manifest("SK_MAX_LIGHTS = 2", "X = 1", ""));
  auto before = settings();
  ASSERT_EQ(before.size(), 2u);
  EXPECT_NE(before["a"], before["b"]);

  t.write("manifest.toml", manifest("SK_MAX_LIGHTS = 2", "X = 2", ""));
  auto b_edited = settings();
  EXPECT_EQ(b_edited["a"], before["a"]) << "another program's edit leaves a's settings";
  EXPECT_NE(b_edited["b"], before["b"]);

  t.write("manifest.toml", manifest("SK_MAX_LIGHTS = 2", "X = 1", "# a comment, and layout:   "));
  EXPECT_EQ(settings(), before) << "comments and layout are not settings";

  t.write("manifest.toml", manifest("SK_MAX_LIGHTS = 3", "X = 1", ""));
  auto common = settings();
  EXPECT_NE(common["a"], before["a"]) << "a shared table";
  EXPECT_NE(common["b"], before["b"]);

  t.write("manifest.toml", manifest("SK_MAX_LIGHTS = 2", "X = 1", ""));
  EXPECT_EQ(settings("--jobs 1"), before) << "the job count changes no file";
  for (const char* option : {"-D Y=1", "--target 330", "--spirv", "--no-mesa", "--depfile", "--header", "-I glsl"}) {
    auto changed = settings(option);
    EXPECT_NE(changed["a"], before["a"]) << option;
    EXPECT_NE(changed["b"], before["b"]) << option;
  }
  auto elsewhere = settings("", "other");
  EXPECT_NE(elsewhere["a"], before["a"]) << "another output folder";
}

TEST(listOutputs, ErrorsAreOneMessageAtFileLineAndExitTwo) {
  ft::TempDir t;
  const fs::path glsl = kRoot / "glsl";
  const std::string program = fmt::format("[[program]]\nname = \"a\"\nvertex = \"{}\"\nfragment = \"{}\"\n",
                                          (glsl / "programs/lambert/lambert.vert").string(),
                                          (glsl / "programs/lambert/lambert.frag").string());
  auto expect_error = [&](const std::string& text, const std::string& options, const std::string& message) {
    SCOPED_TRACE(options + "\n" + text);
    t.write("manifest.toml", text);
    ft::CliResult r = ft::run_cli("build --out out --list-outputs " + options, t.path());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind(message, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(t / "out"));
  };
  const std::string package = "[package]\nname = \"p\"\nversion = \"1\"\n";
  expect_error(package + "[build]\ntargetz = [\"450\"]\n" + program, "",
               "manifest.toml:5:1: error: unknown key 'targetz' in [build]");
  expect_error(package + "[build\n" + program, "", "manifest.toml:4:7: error:");
  expect_error(package + program + "targets = [\"451\"]\n", "", "manifest.toml:8:12: error: unknown target '451'");
  expect_error(package + "[[program]]\nname = \"a\"\nvertex = \"no.vert\"\nfragment = \"no.frag\"\n", "",
               "manifest.toml:6:10: error: vertex source 'no.vert' does not exist");
  expect_error(package + program, "--program b", "manifest.toml: error: no program 'b' in the manifest (its programs: a)");
  expect_error(package + program, "--vulkan", "manifest.toml: error: Vulkan SPIR-V needs the uniform-block build");
  expect_error(package + program, "--target 999", "error: unknown target '999'");
  ft::CliResult w = ft::run_cli("build --list-outputs --watch", t.path());
  EXPECT_EQ(w.code, 2);
  EXPECT_NE(w.err.find("excludes"), std::string::npos) << w.err;
}

}  // namespace
