// shadekit build -j N: the same files, table, JSON and diagnostics at any thread count.
#include <gtest/gtest.h>

#include <regex>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using ft::run_cli;
using ft::shell_quote;

// What a run prints that may differ between runs: the times and the output folder's name.
std::string without_times(const std::string& s, const std::string& out) {
  std::string r = std::regex_replace(s, std::regex(R"([0-9]+\.[0-9] ms)"), "T ms");
  r = std::regex_replace(r, std::regex(R"("ms": [0-9.eE+-]+)"), R"("ms": T)");
  for (std::size_t p; (p = r.find(out)) != std::string::npos;) r.replace(p, out.size(), "OUT");
  return r;
}

// SHADEKIT_BUILD_WORKERS for the runs of a scope: "processes" (a first build's default),
// "threads" (what --watch's later builds use), or unset.
struct WorkersEnv {
  explicit WorkersEnv(const char* v) {
    if (v) setenv("SHADEKIT_BUILD_WORKERS", v, 1);
    else unsetenv("SHADEKIT_BUILD_WORKERS");
  }
  ~WorkersEnv() { unsetenv("SHADEKIT_BUILD_WORKERS"); }
};

// Builds the bundled package (its manifest: every engine output) at -j 1 and -j 4 into two
// folders and compares every file and everything printed.
void expect_same_at_any_job_count(const std::string& flags, const char* workers = nullptr) {
  ft::TempDir tmp;
  const fs::path root = ft::source_dir();
  std::string common = "build --manifest manifest.toml " + flags + " --out ";
  auto serial = run_cli(common + shell_quote((tmp / "j1").string()) + " -j 1", root);
  WorkersEnv env(workers);
  auto parallel = run_cli(common + shell_quote((tmp / "j4").string()) + " -j 4", root);
  ASSERT_EQ(serial.code, 0) << serial.err << serial.out;
  ASSERT_EQ(parallel.code, 0) << parallel.err << parallel.out;
  EXPECT_EQ(parallel.err, serial.err);
  EXPECT_EQ(without_times(parallel.out, (tmp / "j4").string()), without_times(serial.out, (tmp / "j1").string()));
  auto a = ft::tree(tmp / "j1"), b = ft::tree(tmp / "j4");
  ASSERT_GT(a.size(), 100u);  // stages, maps, reflection, headers, Vulkan SPIR-V
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    EXPECT_TRUE(a[i].second == b[i].second) << a[i].first << " differs";
  }
}

TEST(foundationParallelBuild, BundledOutputsSameAtAnyJobCount) { expect_same_at_any_job_count(""); }

TEST(foundationParallelBuild, BundledOutputsSameOnThreads) { expect_same_at_any_job_count("", "threads"); }

TEST(foundationParallelBuild, StrippedOutputsSameAtAnyJobCount) { expect_same_at_any_job_count("--strip"); }

TEST(foundationParallelBuild, JsonResultsSameAtAnyJobCount) {
  expect_same_at_any_job_count("--strip --format json --no-mesa");
}

// Three programs, the second broken in its fragment stage (an undeclared name and a type
// error): glslang and Mesa both report, on every target.
struct BrokenPackage {
  ft::TempDir dir;
  BrokenPackage() {
    fs::copy(fs::path(ft::source_dir()) / "glsl", dir / "glsl", fs::copy_options::recursive);
    std::string frag = ft::read_file(dir / "glsl/programs/lambert/lambert.frag");
    std::size_t at = frag.find("  SK_FRAG_COLOR");
    frag.insert(at, "  float broken = sk_undeclared_name;\n  vec2 wrong = vec3(1.0);\n");
    dir.write("glsl/programs/broken/broken.frag", frag);
    std::string programs;
    for (const char* p : {"lambert", "broken", "toon"}) {
      std::string name = p;
      std::string vert = name == "broken" ? "lambert/lambert" : name + "/" + name;
      std::string fragp = name == "broken" ? "broken/broken" : name + "/" + name;
      programs += "[[program]]\nname = \"" + name + "\"\nvertex = \"glsl/programs/" + vert +
                  ".vert\"\nfragment = \"glsl/programs/" + fragp + ".frag\"\n";
    }
    dir.write("manifest.toml",
              "[package]\nname = \"t\"\nversion = \"1\"\n[build]\ninclude_dirs = [\"glsl\"]\n"
              "targets = [\"120\", \"330\", \"450\", \"100es\", \"300es\"]\n" +
                  programs);
  }
};

TEST(foundationParallelBuild, ErrorsSameOrderAtAnyJobCountAndNothingWritten) {
  BrokenPackage p;
  for (const char* format : {"text", "json"}) {
    auto serial = run_cli(std::string("build --format ") + format + " --out j1 -j 1", p.dir.path());
    auto parallel = run_cli(std::string("build --format ") + format + " --out j4 -j 4", p.dir.path());
    EXPECT_EQ(serial.code, 1) << serial.err;
    EXPECT_EQ(parallel.code, 1) << parallel.err;
    EXPECT_EQ(parallel.err, serial.err);
    EXPECT_EQ(without_times(parallel.out, "j4"), without_times(serial.out, "j1"));
    const std::string& diags = std::string(format) == "text" ? serial.err : serial.out;
    EXPECT_NE(diags.find("sk_undeclared_name"), std::string::npos) << diags;
    EXPECT_NE(diags.find("`sk_undeclared_name' undeclared"), std::string::npos) << diags;  // Mesa's words
    EXPECT_FALSE(fs::exists(p.dir / "j1"));
    EXPECT_FALSE(fs::exists(p.dir / "j4"));
  }
}

// A worker that dies mid-build (SHADEKIT_BUILD_WORKER_FAULT=kill: the first worker kills
// itself as it takes its first unit) fails the build with an error naming how it stopped, writes
// nothing and leaves no worker behind.
TEST(foundationParallelBuild, AWorkerThatDiesFailsTheBuildAndNothingIsWritten) {
  ft::TempDir tmp;
  // A token in the environment marks this run's processes (workers inherit it), so other tests'
  // builds running at the same time do not count.
  const std::string token = "worker-fault-" + std::to_string(::getpid());
  setenv("SHADEKIT_BUILD_WORKER_FAULT", "kill", 1);
  setenv("SK_TEST_RUN_TOKEN", token.c_str(), 1);
  auto r = run_cli("build --manifest manifest.toml --out " + shell_quote((tmp / "out").string()) + " -j 2",
                   ft::source_dir());
  unsetenv("SHADEKIT_BUILD_WORKER_FAULT");
  unsetenv("SK_TEST_RUN_TOKEN");
  EXPECT_EQ(r.code, 1) << r.err << r.out;
  EXPECT_NE(r.err.find("manifest.toml: error: a build worker (process "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(") was killed by signal 9 (Killed); not validated: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const std::string mark = "SK_TEST_RUN_TOKEN=" + token;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string env = ft::read_file(e.path() / "environ");  // NUL-separated; empty if gone
    for (std::size_t at = 0; at < env.size();) {
      std::size_t end = env.find('\0', at);
      if (end == std::string::npos) end = env.size();
      EXPECT_NE(env.compare(at, end - at, mark), 0) << "process " << name << " of the build was left running";
      at = end + 1;
    }
  }
}

TEST(foundationParallelBuild, JobCountMustBePositive) {
  BrokenPackage p;
  for (const char* bad : {"-j 0", "-j -2", "-j many", "-j 1.5", "--jobs 0"}) {
    auto r = run_cli(std::string("build --no-mesa --out out ") + bad, p.dir.path());
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(p.dir / "out")) << bad;
  }
}

}  // namespace
