// Timing draws in a child process under a watchdog (the pattern of run/gpu_batch.h): each
// draw is a full-screen quad over RGBA32F input textures, or a sphere lit through a
// ShadingState, into an RGBA32F framebuffer. Warm-up frames first, then timed frames:
// glFinish + a steady wall clock on llvmpipe (GL_TIME_ELAPSED is useless there), or
// GL_TIME_ELAPSED queries on a real GPU. In callgrind mode the process must run under
// valgrind --tool=callgrind --instr-atstart=no: one warm draw is instrumented.
#pragma once
#include <string>
#include <vector>

#include "gl/context.h"
#include "render/shading_state.h"

namespace sk {

struct TimedDraw {
  std::string name;                        // for messages
  std::string vertex, fragment;            // complete shader texts
  int width = 1024, height = 1024;
  std::vector<std::vector<float>> inputs;  // quad: RGBA32F textures sk_in0.. (width*height*4)
  std::vector<std::pair<std::string, float>> uniforms_f;  // extra float uniforms (quad)
  bool sphere = false;                     // a unit sphere lit with `state` instead of the quad
  bool legacy = false;                     // sphere: legacy built-ins (1.20, compat)
  ShadingState state;
  // Filled by run_timed_draws:
  bool ok = false;
  std::string error;
  std::vector<double> frame_ns;            // one per timed frame
  long long covered = 0;                   // pixels the draw wrote (sphere: alpha > 0)
};

enum class TimingClock { Auto, Wall, Query };

struct TimingOptions {
  gl::ContextRequest context;
  int warmup = 2, frames = 10;
  TimingClock clock = TimingClock::Auto;   // Auto: queries unless the renderer is llvmpipe
  double timeout_seconds = 120;            // per draw
  bool isolate = true;                     // false: in this process (callgrind mode)
  bool callgrind = false;                  // instrument one warm draw (client requests)
};

struct TimingRun {
  bool context_ok = false;
  std::string context_error, renderer, version;
  bool used_queries = false;
};

TimingRun run_timed_draws(std::vector<TimedDraw>& draws, const TimingOptions& o);

// True when this binary was built with valgrind/callgrind.h.
bool callgrind_available();

// Median, min, max, quartiles of a sample (empty: zeros).
struct Spread {
  double median = 0, min = 0, max = 0, q1 = 0, q3 = 0;
};
Spread spread_of(std::vector<double> v);

}  // namespace sk
