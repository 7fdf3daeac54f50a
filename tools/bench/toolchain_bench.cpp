#include "bench/toolchain_bench.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "validate/mesa_check.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

}  // namespace

ToolchainBenchResult bench_toolchain(const Manifest& m, const ToolchainBenchOptions& o) {
  ToolchainBenchResult r;
  BuildOptions bo;
  double t0 = now_ms();
  PackageBuild first = build_package(m, bo);
  r.inproc_first_ms = now_ms() - t0;
  r.variants = static_cast<int>(first.programs.size());
  std::vector<double> warm, with_mesa;
  for (int i = 0; i < o.repeat; ++i) {
    t0 = now_ms();
    build_package(m, bo);
    warm.push_back(now_ms() - t0);
  }
  r.inproc_median_ms = median(warm);
  MesaValidator mesa;
  bo.mesa = &mesa;
  build_package(m, bo);  // contexts created and LLVM warmed outside the timing
  for (int i = 0; i < o.repeat; ++i) {
    t0 = now_ms();
    build_package(m, bo);
    with_mesa.push_back(now_ms() - t0);
  }
  r.inproc_mesa_median_ms = median(with_mesa);

  // The same variants on disk, one glslangValidator process per program variant (-l links
  // the stages, as the in-process build does).
  std::string err;
  if (!first.ok() || !write_package(first, o.work_dir, false, &err)) {
    r.process_note = first.ok() ? err : "the package has errors";
    return r;
  }
  if (std::system(fmt::format("command -v {} >/dev/null 2>&1", quote(o.validator)).c_str()) != 0) {
    r.process_note = o.validator + " is not installed (Debian package glslang-tools)";
    return r;
  }
  std::vector<std::string> commands;
  for (const auto& pb : first.programs) {
    fs::path dir = o.work_dir / pb.target.name();
    commands.push_back(fmt::format("{} -l {} {} >/dev/null 2>&1", quote(o.validator),
                                   quote((dir / (pb.program + ".vert")).string()),
                                   quote((dir / (pb.program + ".frag")).string())));
  }
  std::vector<double> runs;
  for (int i = 0; i < o.repeat; ++i) {
    double total = 0;
    for (const auto& c : commands) {
      t0 = now_ms();
      int st = std::system(c.c_str());
      total += now_ms() - t0;
      if (st != 0) {
        r.process_note = "glslangValidator rejected a variant: " + c;
        return r;
      }
    }
    runs.push_back(total);
  }
  r.process_median_ms = median(runs);
  r.process_ran = true;
  return r;
}

std::string ToolchainBenchResult::report() const {
  std::string s = fmt::format("variants (program x target)              {}\n", variants);
  s += fmt::format("in-process, glslang, first build          {:9.2f} ms\n", inproc_first_ms);
  s += fmt::format("in-process, glslang, warm (median)        {:9.2f} ms\n", inproc_median_ms);
  s += fmt::format("in-process, glslang + Mesa, warm (median) {:9.2f} ms\n", inproc_mesa_median_ms);
  if (!process_ran) return s + "glslangValidator processes: not run: " + process_note + "\n";
  s += fmt::format("one glslangValidator process per variant  {:9.2f} ms\n", process_median_ms);
  s += fmt::format("ratio processes / in-process (warm)       {:9.1f}x\n",
                   process_median_ms / std::max(inproc_median_ms, 1e-9));
  s += fmt::format("ratio processes / in-process (first)      {:9.1f}x\n",
                   process_median_ms / std::max(inproc_first_ms, 1e-9));
  return s;
}

}  // namespace sk
