// The CSV reader of `shadekit eval` (run/csv_io.h), against a few signatures of the shapes
// the modules have (the command reads the real one from the module through glslang): every
// input is read against each of them.
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "fuzz_support.h"
#include "run/csv_io.h"
#include "run/signature.h"

namespace {

sk::FunctionSig sig(const char* name, std::vector<std::pair<const char*, int>> params) {
  sk::FunctionSig fn;
  fn.name = name;
  for (const auto& [n, c] : params) {
    sk::ParamSig p;
    p.name = n;
    p.type.components = c > 0 ? c : -c;
    p.out = c < 0;  // negative: an out parameter (never a CSV column)
    fn.params.push_back(p);
  }
  return fn;
}

const std::vector<sk::FunctionSig>& signatures() {
  static const std::vector<sk::FunctionSig> s = {
      sig("sk_one", {{"x", 1}}),
      sig("sk_brdf", {{"N", 3}, {"L", 3}, {"V", 3}, {"roughness", 1}, {"F0", 1}}),
      sig("sk_mixed", {{"a", 4}, {"b", 2}, {"c", -3}, {"d", 1}}),
      sig("sk_none", {}),
  };
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  std::string text(skfuzz::as_text(data, size));
  for (const sk::FunctionSig& fn : signatures()) {
    std::vector<float> inputs;
    int cases = -1;
    sk::Diagnostic err;
    if (!sk::read_eval_csv(text, "in.csv", fn, &inputs, &cases, &err)) {
      SKFUZZ_CHECK(!err.message.empty() && err.file == "in.csv", "an error without a message");
      SKFUZZ_CHECK(err.line >= 0, sk::format_gcc(err));
      continue;
    }
    SKFUZZ_CHECK(cases >= 0, "negative case count");
    SKFUZZ_CHECK(inputs.size() == static_cast<std::size_t>(cases) * static_cast<std::size_t>(fn.input_components()),
                 "inputs are not cases x components");
    for (float v : inputs) {
      std::string s = sk::format_float(v);
      SKFUZZ_CHECK(!s.empty(), "format_float");
    }
  }
  return 0;
}
