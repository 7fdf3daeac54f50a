// Function test files (run/test_file.h, docs/function-tests.md), read from a file in the
// private temporary folder, then every test's inputs made (run/inputs.h) as the runner does
// before anything reaches the GPU. The function's signature, which the runner reads from the
// module through glslang, is made here from the test itself: N, L, V for the hard cases, one
// parameter per [test.inputs] key and per explicit case's key (vec3 for direction
// generators and three-number values, float otherwise). Random sweeps are cut to 512 cases
// and grids of more than 10^4 cases left out (legal, but slow for a fuzzer).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "fuzz_support.h"
#include "run/inputs.h"
#include "run/signature.h"
#include "run/test_file.h"

namespace {

void add_param(sk::FunctionSig* fn, const std::string& name, int components) {
  for (const auto& p : fn->params)
    if (p.name == name) return;
  sk::ParamSig p;
  p.name = name;
  p.type.components = std::clamp(components, 1, 4);
  fn->params.push_back(p);
}

sk::FunctionSig signature_of(const sk::FunctionTest& t) {
  sk::FunctionSig fn;
  fn.name = t.function;
  if (!t.hard_cases.empty())
    for (const char* n : {"N", "L", "V"}) add_param(&fn, n, 3);
  for (const auto& [name, g] : t.inputs) {
    bool dir = g.kind == sk::InputGen::Sphere || g.kind == sk::InputGen::Hemisphere ||
               g.kind == sk::InputGen::Angles;
    int n = dir ? 3 : g.kind == sk::InputGen::Value ? static_cast<int>(std::min<std::size_t>(g.value.size(), 4)) : 1;
    add_param(&fn, name, n);
  }
  if (!t.cases.empty())
    for (const auto& [name, values] : t.cases[0])
      if (name != "expected") add_param(&fn, name, static_cast<int>(std::min<std::size_t>(values.size(), 4)));
  sk::ParamSig out;
  out.name = "result_out";
  out.out = true;
  fn.params.push_back(out);
  return fn;
}

// The grid's size as make_inputs counts it, in doubles (no overflow here).
double grid_cases(const sk::FunctionTest& t, const sk::FunctionSig& fn) {
  double n = t.hard_cases.empty() ? 1 : 100;
  for (const auto& p : fn.params) {
    auto it = t.inputs.find(p.name);
    if (it == t.inputs.end()) continue;
    const sk::InputGen& g = it->second;
    if (g.kind == sk::InputGen::Grid) n *= g.n;
    else if (g.kind == sk::InputGen::Values) n *= static_cast<double>(g.value.size());
    else if (g.kind == sk::InputGen::Angles) n *= static_cast<double>(g.theta_n) * g.phi_n;
  }
  return std::fabs(n);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  std::filesystem::path p = skfuzz::write_temp("tests/fuzz.toml", skfuzz::as_text(data, size));
  sk::TestFile f;
  try {
    f = sk::load_test_file(p);
  } catch (const sk::InputError& e) {
    SKFUZZ_CHECK(!e.diag.message.empty(), "InputError without a message");
    SKFUZZ_CHECK(e.diag.line >= 0 && e.diag.column >= 0, sk::format_gcc(e.diag));
    return 0;
  }
  for (sk::FunctionTest t : f.tests) {
    SKFUZZ_CHECK(t.count >= 0 && t.count <= (16 << 20), "count out of range");
    SKFUZZ_CHECK(t.line >= 1, "test line");
    t.count = std::min(t.count, 512);
    sk::FunctionSig fn = signature_of(t);
    double grid = grid_cases(t, fn);
    if (grid > 1e4 && grid <= (16 << 20)) continue;
    std::vector<float> inputs;
    int cases = -1;
    std::string error;
    if (!sk::make_inputs(t, fn, &inputs, &cases, &error)) {
      SKFUZZ_CHECK(!error.empty(), "make_inputs failed without a message");
      continue;
    }
    SKFUZZ_CHECK(cases >= 0, "negative case count");
    SKFUZZ_CHECK(inputs.size() == static_cast<std::size_t>(cases) * static_cast<std::size_t>(fn.input_components()),
                 "inputs are not cases x components");
  }
  return 0;
}
