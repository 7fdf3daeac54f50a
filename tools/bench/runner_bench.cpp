#include "bench/runner_bench.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include "common/source_file.h"

namespace sk {
namespace fs = std::filesystem;

RunnerBenchResult bench_runner(int cases, int repeat, const std::string& target, const RunOptions& o) {
  RunnerBenchResult r;
  r.cases = cases;
  r.repeat = repeat;
  r.target = target;
  fs::path dir = fs::temp_directory_path() / fmt::format("shadekit-runner-bench-{}", static_cast<long>(::getpid()));
  fs::path file = dir / "lambert_bench.toml";
  std::string text = fmt::format(
      "module = \"shadekit/lambert.glsl\"\ntargets = [\"{}\"]\n[[test]]\nname = \"bench\"\n"
      "function = \"sk_lambert\"\ncount = {}\ntolerance = {{ rel = 1e-5, abs = 1e-7 }}\n"
      "[test.inputs]\nN = {{ sphere = true }}\nL = {{ hemisphere = \"N\" }}\n",
      target, cases);
  std::string err;
  write_file_atomic(file, text, &err);
  std::vector<double> times;
  for (int i = 0; i < repeat + 1; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    auto out = run_function_test_file(file, o);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (i > 0) times.push_back(s);  // the first run warms the caches
    if (out.empty() || out[0].verdict != TestOutcome::Pass) {
      r.median_seconds = 0;
      break;
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    r.median_seconds = times[times.size() / 2];
  }
  return r;
}

std::string RunnerBenchResult::report() const {
  if (median_seconds <= 0) return "runner bench: the benchmark test did not pass\n";
  return fmt::format(
      "function-test runner, sk_lambert on {}, {} cases, median of {} runs\n"
      "  whole test (inputs, GPU child process, draw, readback, reference comparison): {:.3f} s\n"
      "  checked evaluations per second: {:.0f}\n",
      target, cases, repeat, median_seconds, evals_per_second());
}

}  // namespace sk
