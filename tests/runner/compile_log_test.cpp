// A driver's compile log for a function test's shader comes back read to module:line: ANGLE's
// (glslang's "ERROR: 0:N:" form, the browser backend) and Mesa's ("0:N(C): error:"), through
// the line map of the generated fragment text (run/function_eval.h, collect_eval_results).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run/function_eval.h"
#include "run/signature.h"

namespace {

namespace fs = std::filesystem;

// The jobs of sk_probe_loop (tests/browser_backend/sk_probe/loop.glsl) on 100es, and the line
// of the fragment text that holds the module's `for`.
struct Probe {
  sk::EvalSpec spec;
  std::vector<sk::GpuJob> jobs;
  int for_line = 0;    // in the generated fragment text
  int module_line = 0; // in loop.glsl
};

Probe make_probe() {
  Probe p;
  const fs::path dir = fs::path(SHADEKIT_SOURCE_DIR) / "tests/browser_backend";
  std::vector<sk::Diagnostic> diags;
  auto sigs = sk::read_signatures("sk_probe/loop.glsl", {dir}, &diags);
  EXPECT_EQ(sigs.size(), 1u);
  if (sigs.empty()) return p;
  p.spec.module = "sk_probe/loop.glsl";
  p.spec.fn = sigs.front();
  p.spec.target = *sk::parse_target("100es");
  p.spec.include_dirs = {dir};
  p.spec.inputs = {3.0f};
  p.spec.cases = 1;
  EXPECT_TRUE(sk::make_eval_jobs(p.spec, &p.jobs, &diags));
  std::istringstream text(p.jobs.at(0).fragment);
  int n = 0;
  for (std::string l; std::getline(text, l);)
    if (++n && l.find("for (float i") != std::string::npos) p.for_line = n;
  std::ifstream module(dir / "sk_probe/loop.glsl");
  n = 0;
  for (std::string l; std::getline(module, l);)
    if (++n && l.find("for (float i") != std::string::npos) p.module_line = n;
  return p;
}

TEST(runnerCompileLog, AngleAndMesaLogsReadBackToTheModuleLine) {
  Probe p = make_probe();
  ASSERT_GT(p.for_line, 0);
  ASSERT_GT(p.module_line, 0);
  // "file:line: error:" (ANGLE's log has no column) or "file:line:col: error:" (Mesa's).
  const std::string where = fmt::format("sk_probe/loop.glsl:{}:", p.module_line);
  for (const std::string& log :
       {fmt::format("compile failed (fragment shader)\nERROR: 0:{}: 'i' : Loop index cannot be compared with "
                    "non-constant expression\n", p.for_line),
        fmt::format("compile failed: 0:{}(3): error: loop index compared with a parameter\n", p.for_line)}) {
    for (auto& j : p.jobs) {
      j.ok = false;
      j.error = log;
    }
    std::vector<float> out;
    std::string error;
    EXPECT_FALSE(sk::collect_eval_results(p.spec, p.jobs, 0, &out, &error));
    EXPECT_EQ(error.rfind(log, 0), 0u) << error;  // the log as it came, first
    const auto at = error.find(where);
    ASSERT_NE(at, std::string::npos) << error;
    EXPECT_NE(error.find(" error: ", at), std::string::npos) << error;
  }
  // Any other failure is passed on as it is.
  for (auto& j : p.jobs) j.error = "the page's readback is not 4 floats";
  std::vector<float> out;
  std::string error;
  EXPECT_FALSE(sk::collect_eval_results(p.spec, p.jobs, 0, &out, &error));
  EXPECT_EQ(error, "the page's readback is not 4 floats");
}

}  // namespace
