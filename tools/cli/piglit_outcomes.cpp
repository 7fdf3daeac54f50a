// Placeholder until tools/piglit lands: .shader_test files are reported as skipped, with
// the reason. (Replaced by the piglit runner integration.)
#include "cli/test_report.h"

namespace sk::cli {

std::vector<TestOutcome> run_piglit_files(const std::vector<std::filesystem::path>& files, const RunOptions&) {
  std::vector<TestOutcome> out;
  for (const auto& f : files)
    out.push_back(TestOutcome::make(f.string(), "shader_test", "", TestOutcome::Skip, "the .shader_test runner is not built in"));
  return out;
}

}  // namespace sk::cli
