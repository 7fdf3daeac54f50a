// Registry of the reference functions under their GLSL names: the contract the GLSL modules
// follow (same name, same parameters in the same order) and that the GPU tests iterate.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sk::ref {

struct Param {
  std::string name;
  int components;  // 1 = float, 3 = vec3
};

struct RefFunction {
  std::string glsl_name;
  std::vector<Param> params;
  int result_components;  // 1 = float, 3 = vec3
  // args: the parameters flattened in order (a vec3 takes 3 doubles);
  // result: result_components doubles.
  std::function<void(const double* args, double* result)> eval;
  // The value has no limit at L = -V on the horizon (N.L = N.V = 0): H = normalize(L + V) is
  // undefined there and a 1/(N.L), 1/(N.V) or 1/(H.L) factor is not cancelled, so points next
  // to it take any value from 0 up. Parameters N, L, V.
  bool backscatter_horizon_pole = false;
};

// nullptr when no reference has that name.
const RefFunction* find_reference(std::string_view glsl_name);

// Every reference, in a fixed order.
const std::vector<RefFunction>& all_references();

// Number of doubles eval() reads: the sum of the parameters' components.
int arg_count(const RefFunction& f);

}  // namespace sk::ref
