// The double references (tools/reference) on a test's float inputs: the exact value of every
// case and its sensitivity S to the rounding of the inputs (docs/function-tests.md, "E").
#pragma once
#include <string>
#include <vector>

#include "reference/registry.h"
#include "run/signature.h"

namespace sk {

// A registry reference bound to a GLSL function's inputs by parameter name.
struct RefBinding {
  const ref::RefFunction* rf = nullptr;
  std::vector<int> offsets;  // per reference parameter: its first component in a case's inputs
  int args = 0;              // doubles the reference reads
};

// Binds the reference named `ref_name` to fn's in-parameters. False with *error when the
// registry has no such reference, a parameter is missing or the result sizes differ.
bool bind_reference(const std::string& ref_name, const FunctionSig& fn, RefBinding* b, std::string* error);

struct RefValues {
  std::vector<double> exact;  // cases x result components
  std::vector<double> S;      // same layout: change forced by one ulp of input rounding
};

// Evaluates the reference on `cases` cases of fn's inputs (cases x fn.input_components()
// floats) and, with `sensitivity`, S for every result component:
//   S = max(sum over input components i of max(|f(x_i+) - f(x)|, |f(x_i-) - f(x)|),
//           [near a gate] max over 16 sign patterns p of |f(x_p) - f(x)|,  floor)
// x_i+ and x_i- are x with component i replaced by its neighbouring floats; "near a gate":
// f(x) or one of those f(x_i+-) is 0 or not finite (the models' gates give 0); x_p is x with
// every component moved to its upper or lower neighbour at once (signs hashed from the case
// index). A move that crosses a gate is bisected to it, the largest change on the way counting
// (next to a pole at the gate's edge those values are what the box holds). A NaN or one-sided
// infinite change counts as infinite, and so does a box within a float step of L = -V on the
// horizon for a reference flagged backscatter_horizon_pole (its value has no limit there).
// floor = ulp_floor(f(x)).
// Work is split over threads; the values do not depend on how.
void eval_reference(const RefBinding& b, const FunctionSig& fn, const std::vector<float>& inputs,
                    int cases, bool sensitivity, RefValues* out);

// One float ulp of |v| (the spacing above it), never below FLT_MIN (the smallest normal).
double ulp_floor(double v);

}  // namespace sk
