// Evaluating one GLSL function on many inputs in one draw per target: inputs go up as
// RGBA32F textures (exact texel fetches), a generated shader calls the function once per
// pixel, results come back from an RGBA32F framebuffer unclamped.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "manifest/manifest.h"
#include "run/gpu_batch.h"
#include "run/signature.h"

namespace sk {

struct EvalSpec {
  std::string module;                 // "shadekit/lambert.glsl"
  FunctionSig fn;
  Target target;
  std::vector<std::filesystem::path> include_dirs;
  Defines defines;
  // cases x fn.input_components() floats, parameters in signature order (out params skipped).
  std::vector<float> inputs;
  int cases = 0;
};

// Components of the result: the return value, then every out/inout parameter.
int result_components(const FunctionSig& fn);

// Appends the GPU jobs that evaluate spec (one per 4 result components) to *jobs; returns
// false with diagnostics if the test shader cannot be generated.
bool make_eval_jobs(const EvalSpec& spec, std::vector<GpuJob>* jobs, std::vector<Diagnostic>* diags);

// After run_gpu_jobs: gathers cases x result_components floats from the spec's jobs
// (starting at jobs[first]). False with *error when a job failed.
bool collect_eval_results(const EvalSpec& spec, const std::vector<GpuJob>& jobs,
                          std::size_t first, std::vector<float>* out, std::string* error);

// The context a target needs on a backend: the lowest GL version that has the target's GLSL
// version and RGBA32F textures and render targets (120 -> 3.0 compatibility, 150 -> 3.2 core,
// 330 -> 3.3, 450 -> 4.5 core; 100es and 300es -> ES 3.0), compatibility profile for legacy
// built-ins, core otherwise, ES on EGL only. Drivers give their highest version of that
// profile (Mesa llvmpipe: 4.5; softpipe: 3.3). On the browser backend: WebGL 1 for 100es,
// WebGL 2 for 300es, and a request it refuses for every other target.
gl::ContextRequest context_for(const Target& t, gl::Backend backend, int device);

}  // namespace sk
