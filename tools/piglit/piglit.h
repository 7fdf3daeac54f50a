// Running piglit .shader_test files (a subset of piglit's shader_runner) on headless Mesa:
// in this process (run_shader_test_here) or all in one forked child under a per-file
// watchdog (run_shader_tests). One GL context per API profile is reused per process.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "gl/context.h"

namespace sk::piglit {

enum class Verdict { Pass, Fail, Skip };
const char* verdict_name(Verdict v);  // "PASS", "FAIL", "SKIP"

struct ShaderTestResult {
  std::filesystem::path path;
  Verdict verdict = Verdict::Fail;
  // Why: the first failing probe in piglit's style ("Probe color at (x,y)\n  Expected: ...
  // \n  Observed: ..."), a compile/link log, a skip reason, "timeout: ...", or for a
  // malformed file "FILE:LINE: error: ...".
  std::string message;
  int line = 0;            // line of the failing / skipping command (0: none)
  double seconds = 0;      // wall time of this file
  bool timed_out = false;
  bool malformed = false;  // rejected by the parser (verdict Fail)
};

struct PiglitOptions {
  double timeout_seconds = 20;   // per file (isolated runs only)
  gl::Backend desktop_backend = gl::Backend::OSMesa;  // for COMPAT / CORE; ES always uses EGL
  int egl_device = -1;           // EGL: -1 = Mesa surfaceless
};

// Runs one file in this process (no watchdog), reusing this process's contexts.
ShaderTestResult run_shader_test_here(const std::filesystem::path& file,
                                      const PiglitOptions& opts = {});

// Runs every file in one forked child (contexts created there, results in shared memory).
// A file still running after timeout_seconds is killed and reported as a "timeout" fail;
// the remaining files run in a fresh child. Results are in input order.
std::vector<ShaderTestResult> run_shader_tests(const std::vector<std::filesystem::path>& files,
                                               const PiglitOptions& opts = {});

}  // namespace sk::piglit
