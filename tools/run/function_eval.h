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

// The context a target needs on a backend: compatibility for legacy built-ins, core 4.5
// otherwise, GLES 3 for ES (EGL only).
gl::ContextRequest context_for(const Target& t, gl::Backend backend, int device);

}  // namespace sk
