// Running function test files: inputs -> GPU (one draw per test and target, all in one
// watchdogged child per context) -> comparison with the oracle -> per-test statistics.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/target.h"
#include "gl/context.h"
#include "run/test_file.h"

namespace sk {

struct Worst {
  std::string inputs;  // "N=(0,0,1) L=(...)"
  double gpu = 0, expected = 0, rel = 0;
  double S = 0, E = 0;  // with a double reference: its input sensitivity and the error in S
  bool fails = false;   // out of tolerance (or a property broken): listed before the others
};

struct TestOutcome {
  std::string file, test, target;
  enum Verdict { Pass, Fail, Skip } verdict = Fail;
  std::string message;        // why it failed or was skipped
  int cases = 0;
  double max_rel = 0, p99_rel = 0, mean_rel = 0, max_abs = 0, max_ulp = 0;
  int nan = 0, inf = 0, negative = 0, failures = 0, property_failures = 0;
  // E = |GPU - double reference| / S over every value (docs/function-tests.md); only where a
  // double reference exists (oracle "reference", or "glsl:NAME" with NAME in the registry).
  bool has_E = false;
  double max_E = 0, p99_E = 0;
  Worst worst_E;              // the case of max_E
  // Relative error over the well-conditioned cases (N.L >= 0.05 and, with V, N.V >= 0.05;
  // values above the absolute tolerance); wc_cases = 0 where the function has no N and L.
  int wc_cases = 0;
  double wc_max_rel = 0, wc_p99_rel = 0;
  std::vector<Worst> worst;   // the worst few, worst first
  std::string replay_file;    // failing cases as `shadekit eval` CSV
  double seconds = 0;

  static TestOutcome make(std::string file, std::string test, std::string target,
                          Verdict v = Fail, std::string message = {}) {
    TestOutcome r;
    r.file = std::move(file);
    r.test = std::move(test);
    r.target = std::move(target);
    r.verdict = v;
    r.message = std::move(message);
    return r;
  }
};

struct RunOptions {
  gl::Backend backend = gl::Backend::OSMesa;
  int device = -1;
  double timeout_seconds = 60;
  std::vector<std::filesystem::path> include_dirs;
  std::filesystem::path failures_dir = "test-failures";
  // Caps each random sweep's count (0: as the file says); grids and hard-case sets keep
  // theirs. For quick runs, and the sanitized tree, whose host code is the same at any count.
  int max_cases = 0;
  // Runs every test on these targets instead of the ones its file names (empty: the file's).
  std::vector<Target> targets;
};

std::vector<TestOutcome> run_function_test_file(const std::filesystem::path& file, const RunOptions& o);

}  // namespace sk
