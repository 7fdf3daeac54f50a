// piglit .shader_test files as test outcomes: all files of a run go to one watchdogged
// child (tools/piglit), verdicts pass / fail / skip with piglit's messages.
#include "cli/test_report.h"
#include "piglit/piglit.h"

namespace sk::cli {

std::vector<TestOutcome> run_piglit_files(const std::vector<std::filesystem::path>& files, const RunOptions& o) {
  piglit::PiglitOptions po;
  po.timeout_seconds = o.timeout_seconds;
  po.desktop_backend = o.backend;
  po.egl_device = o.device;
  std::vector<TestOutcome> out;
  for (const auto& r : piglit::run_shader_tests(files, po)) {
    auto v = r.verdict == piglit::Verdict::Pass   ? TestOutcome::Pass
             : r.verdict == piglit::Verdict::Fail ? TestOutcome::Fail
                                                  : TestOutcome::Skip;
    std::string msg = r.message;
    if (r.line > 0 && !r.malformed) msg = "line " + std::to_string(r.line) + ": " + msg;
    TestOutcome t = TestOutcome::make(r.path.string(), "shader_test", "piglit", v, msg);
    t.seconds = r.seconds;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace sk::cli
