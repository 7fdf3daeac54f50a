// A fixed set of Debian's piglit .shader_test files (tests/piglit/fixed_set.tsv) with the
// verdicts piglit's own shader_runner gave on this Mesa: shadekit's runner must give the same
// ones (piglit's "crash" counts as a failure). It covers every command and rule the
// conformance run over the whole glsl-1.10/1.20/1.30 subset needed (docs/shader-test.md).
// Without Debian's piglit (setup.sh installs it for the test suite) the test skips, unless
// SHADEKIT_REQUIRE_PIGLIT is set, where it fails.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "piglit/piglit.h"

using namespace sk::piglit;

namespace {

const char kPiglitRoot[] = "/usr/lib/x86_64-linux-gnu/piglit";

struct Expected {
  std::string verdict;  // pass, fail, crash
  std::filesystem::path file;
};

std::vector<Expected> read_set() {
  std::ifstream in(std::string(SHADEKIT_SOURCE_DIR) + "/tests/piglit/fixed_set.tsv");
  std::vector<Expected> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    out.push_back({line.substr(0, tab), std::filesystem::path(kPiglitRoot) / line.substr(tab + 1)});
  }
  return out;
}

}  // namespace

TEST(piglit_fixed_set, VerdictsEqualPiglitsOwn) {
  auto set = read_set();
  ASSERT_GE(set.size(), 40u) << "tests/piglit/fixed_set.tsv unreadable or short";
  if (!std::filesystem::exists(set.front().file)) {
    if (std::getenv("SHADEKIT_REQUIRE_PIGLIT"))
      FAIL() << "Debian's piglit is not installed (" << set.front().file << " missing); setup.sh test installs it";
    GTEST_SKIP() << "Debian's piglit is not installed (apt-get install piglit): " << set.front().file;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : set) files.push_back(e.file);
  auto results = run_shader_tests(files, {});
  ASSERT_EQ(results.size(), set.size());
  int agree = 0;
  for (std::size_t k = 0; k < set.size(); ++k) {
    std::string ours = results[k].verdict == Verdict::Pass ? "pass" : results[k].verdict == Verdict::Fail ? "fail" : "skip";
    std::string theirs = set[k].verdict == "crash" ? "fail" : set[k].verdict;
    if (ours == theirs) ++agree;
    else ADD_FAILURE() << set[k].file.string() << ": piglit " << set[k].verdict << ", shadekit " << ours << ": "
                       << results[k].message;
  }
  std::printf("piglit fixed set: %d of %zu files agree with piglit's shader_runner\n", agree, set.size());
}
