#include "bench/watch_bench.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include "shadekit/watch.h"

namespace sk {
namespace fs = std::filesystem;

double WatchBenchRow::median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

std::string WatchBenchResult::report() const {
  if (!error.empty()) return "bench watch: " + error + "\n";
  std::string s = "save -> new sources (shadekit::Watcher, glslang validation and reflection, no Mesa)\n";
  s += fmt::format("{:<24} {:>8} {:>8} {:>6} {:>10} {:>8} {:>8} {:>14}\n", "module saved", "programs", "builds",
                   "saves", "median ms", "min ms", "max ms", "median CPU ms");
  for (const auto& r : rows) {
    auto [lo, hi] = std::minmax_element(r.ms.begin(), r.ms.end());
    s += fmt::format("{:<24} {:>8} {:>8} {:>6} {:>10.1f} {:>8.1f} {:>8.1f} {:>14.1f}\n", r.module, r.programs,
                     r.results, r.ms.size(), WatchBenchRow::median(r.ms), r.ms.empty() ? 0 : *lo,
                     r.ms.empty() ? 0 : *hi, WatchBenchRow::median(r.cpu_ms));
  }
  return s;
}

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An editor's save: the whole new text into a temporary file beside the module, then a
// rename over it.
void save(const fs::path& file, const std::string& text) {
  fs::path tmp = file;
  tmp += ".bench-save";
  std::ofstream(tmp, std::ios::binary) << text;
  fs::rename(tmp, file);
}

double cpu_now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

}  // namespace

WatchBenchResult bench_watch(const WatchBenchOptions& o) {
  WatchBenchResult res;
  std::error_code ec;
  fs::path src = fs::absolute(o.manifest, ec).parent_path();
  fs::path work = o.work_dir.empty() ? fs::temp_directory_path() / fmt::format("shadekit-bench-watch-{}", getpid())
                                     : fs::absolute(o.work_dir);
  fs::remove_all(work, ec);
  fs::create_directories(work, ec);
  fs::copy_file(o.manifest, work / "manifest.toml", ec);
  if (!ec) fs::copy(src / "glsl", work / "glsl", fs::copy_options::recursive, ec);
  if (ec) {
    res.error = fmt::format("cannot copy the package to {}: {}", work.string(), ec.message());
    return res;
  }
  shadekit::Package package = shadekit::Package::from_manifest((work / "manifest.toml").string());
  shadekit::WatchOptions wo;
  wo.targets = o.targets;
  wo.build.reflection = o.reflection;
  shadekit::Watcher watcher(package, wo);
  if (!package.ok() || !watcher.ok()) {
    res.error = package.ok() ? watcher.error() : shadekit::format_diagnostic(package.diagnostics().front());
    fs::remove_all(work, ec);
    return res;
  }
  for (const auto& m : o.modules) {
    fs::path file = work / "glsl" / m;
    std::string original = read_all(file);
    WatchBenchRow row;
    row.module = m;
    for (int i = 0; i <= o.saves; ++i) {
      // A different comment each time: the text really changes, and the sources with it.
      std::string text = original + fmt::format("// bench save {}\n", i);
      auto start = std::chrono::steady_clock::now();
      double cpu_start = cpu_now_ms();
      save(file, text);
      auto u = watcher.wait(10000);
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (!u || u->results.empty()) {
        res.error = fmt::format("no rebuild seen within 10 s of saving {}", m);
        break;
      }
      row.programs = u->programs.size();
      row.results = u->results.size();
      if (i > 0) {  // the first save warms glslang up: not timed
        row.ms.push_back(ms);
        row.cpu_ms.push_back(cpu_now_ms() - cpu_start);
      }
    }
    save(file, original);
    watcher.wait(10000);
    res.rows.push_back(std::move(row));
    if (!res.error.empty()) break;
  }
  fs::remove_all(work, ec);
  return res;
}

}  // namespace sk
