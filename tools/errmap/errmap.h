// `shadekit errmap`: the input-rounding-aware error E = |GPU - reference| / S of a module
// function over the slice view (theta_h, theta_d) of BRDF Explorer (errmap/grid.h), one map per
// parameter combination. The GPU values come from the function-test evaluator (one draw for
// every map, run/function_eval through run/gpu_batch), the reference and S from the double
// references (run/reference_eval, tools/reference). docs/errmap.md.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "errmap/grid.h"
#include "manifest/manifest.h"
#include "run/function_eval.h"
#include "run/reference_eval.h"

namespace sk::errmap {

struct Request {
  std::string module;                 // "shadekit/cook_torrance.glsl"
  FunctionSig fn;
  std::string reference;              // registry name of the exact function (default fn.name)
  Target target;
  std::vector<std::filesystem::path> include_dirs;
  Defines defines;
  // fn's float parameters besides N, L, V, in signature order, with their values: every
  // combination is one map (the last parameter varies fastest).
  std::vector<std::string> param_names;
  std::vector<std::vector<double>> param_values;
  int size = 90;                      // cells per axis: 90 / size degrees each
  double phi_d = 90;                  // degrees
  double phi_h = 0;                   // degrees (anisotropic functions)
};

// Checks fn: returns a float; vec3 N and L (and V, optional); every other parameter a float.
// Fills req->param_names. False with *error (one line) otherwise.
bool check_signature(Request* req, std::string* error);

// Every combination of req.param_values, last parameter fastest.
std::vector<std::vector<double>> combinations(const Request& req);

// One map: the grid's inside cells with their values (the outside cells have none).
struct Map {
  std::vector<double> params;         // the combination (as given; the GPU sees floats)
  std::vector<float> gpu;             // per cell of `cells` (0 for outside cells)
  std::vector<double> exact, S, E;    // the reference, its S, and E (error_in_s)
};

struct Prepared {
  std::vector<Cell> cells;            // make_grid(size, phi_d)
  std::vector<std::size_t> inside;    // indices of the inside cells
  std::vector<std::vector<double>> combos;
  EvalSpec spec;                      // every map's inside cells, map-major
  RefBinding binding;
};

// Grid, inputs and the reference binding; false with *error when the reference does not fit.
bool prepare(const Request& req, Prepared* p, std::string* error);

// The GPU jobs of p.spec; false with diagnostics when the shader cannot be generated.
bool make_jobs(const Prepared& p, std::vector<GpuJob>* jobs, std::vector<Diagnostic>* diags);

// After run_gpu_jobs: the GPU values, the reference on the same float inputs, S and E.
// False with *error when a job failed.
bool collect(const Prepared& p, const std::vector<GpuJob>& jobs, std::vector<Map>* maps, std::string* error);

}  // namespace sk::errmap
