// `shadekit albedo`: the directional albedo rho(theta_v) of a module function, computed on the
// GPU (the function as the GLSL module computes it) by the rule of albedo/quadrature.h: one
// pixel per (parameter values, theta_v) case, a fragment shader that loops over the nodes,
// results read back from an RGBA32F framebuffer through run/gpu_batch (child process,
// watchdog). docs/albedo.md.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "manifest/manifest.h"
#include "run/gpu_batch.h"
#include "run/signature.h"

namespace sk::albedo {

struct Request {
  std::string module;                 // "shadekit/phong.glsl"
  FunctionSig fn;
  Target target;
  std::vector<std::filesystem::path> include_dirs;
  Defines defines;
  // The function's float parameters (besides N, L, V) in signature order, with their values:
  // every combination is one curve (the last parameter varies fastest).
  std::vector<std::string> param_names;
  std::vector<std::vector<double>> param_values;
  std::vector<double> theta_v;        // degrees, each in [0, 90)
  int nodes = 128;                    // --nodes N (even): rules (N/2, 2N), (N, 4N), (2N, 8N)
};

// Checks fn for `albedo`: vec3 parameters N and L (and optionally V), every other parameter
// a float. Fills req->param_names. False with *error (one line) otherwise.
bool check_signature(Request* req, std::string* error);

// Parameter combinations (curves), each param_names.size() values as given (the GPU and the
// reference see them rounded to float).
std::vector<std::vector<double>> combinations(const Request& req);
inline int case_count(const Request& req) {
  return static_cast<int>(combinations(req).size() * req.theta_v.size());
}

// Three jobs (guard, coarse, fine); false with diagnostics when the shader cannot be generated.
bool make_jobs(const Request& req, std::vector<GpuJob>* jobs, std::vector<Diagnostic>* diags);

struct CaseResult {
  double albedo = 0;       // the fine rule (double accumulation where the target has double)
  double coarse = 0;       // the coarse rule
  double guard = 0;        // the guard rule
  double quadrature = 0;   // error_estimate(guard, coarse, fine)
  double rounding = 0;     // bound on the float rounding of nodes, weights and the sum
  double error = 0;        // quadrature + rounding: the stated error of `albedo`
  bool nonfinite = false;  // a term was NaN or Inf: albedo and error are NaN
  bool negative = false;   // some terms were negative (the function went below 0)
};

// Case c = curve * theta_v.size() + k. False with *error when a job failed.
bool collect(const Request& req, const std::vector<GpuJob>& jobs, std::vector<CaseResult>* out,
             std::string* error);

// Whether the target accumulates in double (desktop GLSL >= 4.00).
bool accumulates_in_double(const Target& t);

}  // namespace sk::albedo
