#include "bench/bench_error.h"

#include <cmath>

#include "run/compare.h"

namespace sk {

RefValues bench_reference(const FunctionSig& fn, const RefEval& ref, bool backscatter_horizon_pole,
                          const std::vector<float>& inputs, int cases, bool with_s) {
  ref::RefFunction rf;
  rf.glsl_name = fn.name;
  rf.result_components = 1;
  rf.eval = ref;
  rf.backscatter_horizon_pole = backscatter_horizon_pole;
  RefBinding b;
  b.rf = &rf;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    rf.params.push_back({p.name, p.type.components});
    b.offsets.push_back(b.args);
    b.args += p.type.components;
  }
  RefValues v;
  eval_reference(b, fn, inputs, cases, with_s, &v);
  return v;
}

ErrorStats error_stats(const FunctionSig& fn, const std::vector<float>& inputs, int cases, const std::vector<float>& gpu,
                       const RefValues& exact, bool with_s, double abs_floor) {
  ErrorStats s;
  s.cases = cases;
  s.has_E = with_s;
  const int comps = fn.input_components();
  const int n = vec3_offset(fn, "N"), l = vec3_offset(fn, "L"), v = vec3_offset(fn, "V");
  std::vector<double> rels, wc, es;
  rels.reserve(static_cast<std::size_t>(cases));
  if (with_s) es.reserve(static_cast<std::size_t>(cases));
  for (int c = 0; c < cases; ++c) {
    const float g = gpu[static_cast<std::size_t>(c)];
    if (std::isnan(g)) ++s.nan;
    else if (std::isinf(g)) ++s.inf;
    else if (g < 0) ++s.neg;
    const double w = exact.exact[static_cast<std::size_t>(c)];
    if (with_s) es.push_back(error_in_s(g, w, exact.S[static_cast<std::size_t>(c)]));
    if (!(std::fabs(w) > abs_floor)) continue;  // NaN references are skipped too
    const double rel = std::isfinite(g) ? std::fabs(g - w) / std::fabs(w) : INFINITY;
    rels.push_back(rel);
    const float* in = &inputs[static_cast<std::size_t>(c) * comps];
    if (n >= 0 && l >= 0 && cosine(in + n, in + l) >= 0.05 && (v < 0 || cosine(in + n, in + v) >= 0.05))
      wc.push_back(rel);
  }
  s.rel_cases = static_cast<long long>(rels.size());
  s.wc_cases = static_cast<long long>(wc.size());
  max_p99(rels, &s.max_rel, &s.p99_rel);
  max_p99(wc, &s.wc_max_rel, &s.wc_p99_rel);
  max_p99(es, &s.max_E, &s.p99_E);
  return s;
}

}  // namespace sk
