// The bench's error figures for one implementation and target: against the double reference of
// the formula it claims, on the float inputs the GPU saw (docs/function-tests.md): E over every
// case (the regular domain and the hard-case set), and relative error over the
// well-conditioned cases (N.L, N.V >= 0.05), where relative error is meaningful.
#pragma once
#include <functional>
#include <vector>

#include "run/reference_eval.h"
#include "run/signature.h"

namespace sk {

using RefEval = std::function<void(const double* args, double* result)>;

struct ErrorStats {
  long long cases = 0, rel_cases = 0;
  double max_rel = 0, p99_rel = 0;  // over |reference| above the test's abs tolerance
  bool has_E = false;               // E computed (the reference's S)
  double max_E = 0, p99_E = 0;
  long long wc_cases = 0;           // well-conditioned values (0: no N and L, or none there)
  double wc_max_rel = 0, wc_p99_rel = 0;
  long long nan = 0, inf = 0, neg = 0;  // of the GPU values
};

// The reference's exact values and S on `cases` cases of fn's inputs, for a formula given as a
// function of fn's in-parameters in order (a registry reference or a peer's own formula).
// backscatter_horizon_pole: the registry's flag (reference/registry.h), for S where the value has
// no limit. One result component. Without with_s only the exact values (S empty).
RefValues bench_reference(const FunctionSig& fn, const RefEval& ref, bool backscatter_horizon_pole,
                          const std::vector<float>& inputs, int cases, bool with_s = true);

// The GPU values' statistics. With_s: `exact` has S (E computed); without, only exact values.
ErrorStats error_stats(const FunctionSig& fn, const std::vector<float>& inputs, int cases, const std::vector<float>& gpu,
                       const RefValues& exact, bool with_s, double abs_floor);

}  // namespace sk
