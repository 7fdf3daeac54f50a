// shadekit bench watch: from a file save (a temporary file renamed over a module, as
// editors do) to the rebuilt sources handed back by shadekit::Watcher, on a copy of the
// bundled package. Part of the shadekit executable (it uses the run-time API).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sk {

struct WatchBenchOptions {
  std::filesystem::path manifest = "manifest.toml";  // the package copied (with its glsl/)
  std::vector<std::string> modules{"shadekit/lambert.glsl", "shadekit/common.glsl"};  // under glsl/
  std::vector<std::string> targets;  // empty: each program's (the manifest's)
  bool reflection = true;
  int saves = 20;  // timed saves per module, after one untimed warm-up save
  std::filesystem::path work_dir;  // empty: a folder under the system's temporary folder
};

struct WatchBenchRow {
  std::string module;
  std::size_t programs = 0, results = 0;  // affected programs, program x target rebuilt
  std::vector<double> ms;                 // per save, wall clock
  std::vector<double> cpu_ms;             // per save, this process's CPU time (all threads):
                                          // what the save costs without other load
  static double median(std::vector<double> v);
};

struct WatchBenchResult {
  std::vector<WatchBenchRow> rows;
  std::string error;  // set when the bench could not run
  std::string report() const;
};

WatchBenchResult bench_watch(const WatchBenchOptions& o);

}  // namespace sk
