// The browser backend of run_gpu_jobs: GPU jobs drawn in headless Chromium's WebGL (ANGLE on
// SwiftShader), driven over the DevTools protocol. WebGL 1 runs 1.00 ES programs, WebGL 2
// runs 3.00 ES ones; same inputs, same float readback, same job results as the GL backends.
#pragma once
#include <vector>

#include "run/gpu_batch.h"

namespace sk::browser {

// o.context: backend Browser, profile ES, major = WebGL version. One browser serves every call
// of a process (started at the first, ended at exit or after a job it had to kill); each job
// is bounded by o.timeout_seconds, and a job whose page logged a warning, an error or an
// exception fails with those lines.
GpuRunResult run_browser_jobs(std::vector<GpuJob>& jobs, const GpuOptions& o);

// Ends the browser kept between calls now (the next call starts a fresh one).
void end_browser();

}  // namespace sk::browser
