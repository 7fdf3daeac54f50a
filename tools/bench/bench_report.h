// Output of shadekit bench models: markdown tables (stdout and DIR/README.md), JSON, CSV and
// the speed-vs-error SVG.
#pragma once
#include <string>
#include <vector>

#include "bench/model_bench.h"
#include "bench/uber_bench.h"

namespace sk {

struct BenchReport {
  const ModelBenchRun* models = nullptr;
  const std::vector<UberRow>* uber = nullptr;
  std::string peer_status;
  std::vector<std::string> peer_packages;
  std::string command, backend, machine, date, uber_renderer;
  int size = 1024, frames = 10, warmup = 2, evals = 8, callgrind_size = 0;
};

std::string report_markdown(const BenchReport& r, bool readme);
std::string report_json(const BenchReport& r);
std::string report_csv(const BenchReport& r);
std::string report_svg(const BenchReport& r);  // small multiples: a panel per model, ns/eval against error

}  // namespace sk
