// shadekit bench runner: checked evaluations per second of the function-test runner
// (input generation, upload, one draw, readback and comparison with the double reference).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "run/function_test.h"

namespace sk {

struct RunnerBenchResult {
  int cases = 0, repeat = 0;
  std::string target;
  double median_seconds = 0;  // one whole test file: generation, GPU child, comparison
  double evals_per_second() const { return median_seconds > 0 ? cases / median_seconds : 0; }
  std::string report() const;
};

// Runs a generated Lambert test of `cases` cases `repeat` times on `target`.
RunnerBenchResult bench_runner(int cases, int repeat, const std::string& target, const RunOptions& o);

}  // namespace sk
