#include "bench/callgrind_bench.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

#include "run/function_eval.h"

namespace sk {
namespace fs = std::filesystem;

double parse_callgrind_total(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  double total = -1;
  while (std::getline(in, line)) {
    for (const char* key : {"summary:", "totals:"})
      if (line.rfind(key, 0) == 0) {
        try {
          total = std::stod(line.substr(std::string(key).size()));
        } catch (...) {
        }
      }
  }
  return total;
}

bool callgrind_run(const std::string& self, const std::vector<std::string>& args, bool empty, const fs::path& out,
                   double* ir, std::string* error, const fs::path& cwd) {
  std::string cmd = cwd.empty() ? "" : fmt::format("cd '{}' && ", cwd.string());
  cmd += fmt::format("LP_NUM_THREADS=0 valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file='{}' '{}'",
                                out.string(), self);
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += fmt::format(" --callgrind-child {} >'{}.log' 2>&1", empty ? "empty" : "fn", out.string());
  int rc = std::system(cmd.c_str());
  *ir = parse_callgrind_total(out);
  if (rc != 0 || *ir < 0) {
    *error = fmt::format("valgrind run failed (exit {}), see {}.log", rc, out.string());
    return false;
  }
  return true;
}

int callgrind_child(const BenchImpl& impl, const Target& t, const ModelBenchOptions& o, bool empty) {
  std::vector<float> in;
  int n = 0;
  std::string err;
  if (!make_impl_inputs(impl, false, o.size * o.size, &in, &n, &err)) {
    std::cerr << err << "\n";
    return 1;
  }
  std::vector<TimedDraw> draws(1);
  std::vector<Diagnostic> diags;
  if (!make_timing_draw(impl, t, o, empty, in, &draws[0], &diags)) {
    std::cerr << "shader generation failed\n";
    return 1;
  }
  TimingOptions to;
  to.context = context_for(t, o.backend, o.device);
  to.warmup = std::max(1, o.warmup);
  to.frames = 1;
  to.isolate = false;
  to.callgrind = true;
  to.clock = TimingClock::Wall;
  TimingRun r = run_timed_draws(draws, to);
  if (!r.context_ok || !draws[0].ok) {
    std::cerr << (r.context_ok ? draws[0].error : r.context_error) << "\n";
    return 1;
  }
  std::cout << fmt::format("{} {}: one warm draw instrumented ({}x{})\n", impl.label, empty ? "empty" : "fn", o.size, o.size);
  return callgrind_available() ? 0 : 3;
}

}  // namespace sk
