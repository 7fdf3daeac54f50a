// Metamorphic properties of a function test (docs/function-tests.md, "Metamorphic
// properties"): a transform T of every case's inputs under which the function's contract
// says the result does not change (L and V swapped, rotated together about N, mirrored
// through a plane that contains N, re-normalized). f(Tx) is a second GPU draw, like the
// reciprocity properties' swapped batch; |f(x) - f(Tx)| is judged against the double
// reference's input-rounding sensitivity S at both points, never a bare tolerance, because
// Tx rounds to float differently from x.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "run/reference_eval.h"
#include "run/signature.h"

namespace sk {

// Test files accept these names (beside non_negative, finite, reciprocity, ...).
const std::vector<std::string>& metamorphic_properties();
bool is_metamorphic(const std::string& property);

// The bound is |f(x) - f(Tx)| <= K (S(x) + S(Tx)): each GPU value within 16 S of the exact
// value at its own float inputs (the package's E goal) at both points, plus the exact
// function's own change from x to Tx, which is Tx's rounding (at most half an ulp of each
// component): below S(Tx). 16 + 16 + 1/2, rounded up, per unit of S(x) + S(Tx).
inline constexpr double kMetamorphicK = 17;

// Swaps the vec3 parameters L and V of every case; false when fn lacks one of them.
bool swap_lv(const FunctionSig& fn, std::vector<float>* in);

// Tx of every case of `in` (cases x fn.input_components() floats) into *out. The per-case
// choices (angle, plane, scale) come from a hash of the seed and the case index. False with
// *error when fn lacks the parameters the transform needs.
bool metamorphic_transform(const std::string& property, const FunctionSig& fn, std::uint64_t seed,
                           const std::vector<float>& in, int cases, std::vector<float>* out,
                           std::string* error);

// One property's second batch: the transformed inputs, the GPU values there and the double
// reference (value and S) there.
struct MetamorphicBatch {
  std::string property;
  const std::vector<float>* inputs = nullptr;
  const std::vector<float>* gpu = nullptr;
  const RefValues* ref = nullptr;
};

// Per-property statistics over a test's values on one target.
struct MetamorphicStats {
  int failures = 0;          // values over the bound
  double max_ratio = 0;      // max |f(x) - f(Tx)| / bound over the GPU values
  double max_ref_ratio = 0;  // the same for the double reference: its own invariance
  int worst_case = -1, worst_value = 0;
  double worst_a = 0, worst_b = 0, worst_bound = 0;
  double worst_E_x = 0, worst_E_t = 0;  // E of the GPU value at x and at Tx: which side is off
};

// The values compared for value `v` of case `c` (rc result components): a = f(x), b = f(Tx)
// (swap_brdf: f(x) (N.V) and f(Tx) (N.L)); returns |a - b| / bound and updates *st.
// 0 where both are equal or NaN, or the bound is infinite; infinite for one NaN.
double judge_metamorphic(const MetamorphicBatch& b, const FunctionSig& fn, const float* x_in, int c, int v,
                         int rc, float gx, double ref_x, double S_x, MetamorphicStats* st);

// "rotation_about_n: 12 values over the bound ..., worst: x ... Tx ..." for a report.
std::string describe_metamorphic(const MetamorphicBatch& b, const MetamorphicStats& st, const FunctionSig& fn,
                                 const std::vector<float>& x_inputs);

}  // namespace sk
