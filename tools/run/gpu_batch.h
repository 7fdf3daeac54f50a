// Runs GPU draws in a child process under a watchdog: a shader that never terminates (or a
// driver that hangs) costs a timeout and a message naming the job, never a hung run.
// The parent prepares every shader text; the child only creates the context and draws.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/line_map.h"
#include "gl/context.h"

namespace sk {

struct GpuJob {
  std::string name;                // for messages ("sk_lambert on 450")
  std::string vertex, fragment;    // complete shader texts
  int width = 1, height = 1;       // output size; inputs have the same size
  std::vector<std::vector<float>> inputs;  // RGBA32F textures, bound to units 0.. as sk_in0..
  // The fragment text's line map, where the job came from generated sources: a compile log
  // is then read back to module:line (function_eval.h, collect_eval_results).
  std::shared_ptr<const LineMap> fragment_map;
  // Filled by run_gpu_jobs:
  std::vector<float> output;       // width*height*4 floats, row-major from row 0
  bool ok = false;
  std::string error;               // compile/link log, GL error, timeout, ...
  bool timed_out = false;
};

struct GpuOptions {
  gl::ContextRequest context;
  double timeout_seconds = 60;     // per job
  bool isolate = true;             // false: run in this process (no watchdog; for debugging)
};

struct GpuRunResult {
  bool context_ok = false;
  std::string context_error;       // no GL available, context refused, ...
  std::string renderer;
};

// Runs jobs in order. Jobs after a timed-out one run in a fresh child. With a Browser context
// the jobs run in headless Chromium instead (browser/browser_jobs.h).
GpuRunResult run_gpu_jobs(std::vector<GpuJob>& jobs, const GpuOptions& opts);

}  // namespace sk
