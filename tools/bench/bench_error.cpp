#include "bench/bench_error.h"

#include <algorithm>
#include <cmath>

#include "run/compare.h"

namespace sk {

namespace {

// Max and 99th percentile of v (reordered); both 0 when empty.
void max_p99(std::vector<double>& v, double* max, double* p99) {
  *max = *p99 = 0;
  if (v.empty()) return;
  auto at = v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size() - 1, v.size() * 99 / 100));
  std::nth_element(v.begin(), at, v.end());
  *p99 = *at;
  *max = *std::max_element(at, v.end());
}

int vec3_at(const FunctionSig& fn, const char* name) {
  int k = 0;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    if (p.name == name && p.type.components == 3) return k;
    k += p.type.components;
  }
  return -1;
}

double cosine(const float* a, const float* b) {
  double d = 0, la = 0, lb = 0;
  for (int i = 0; i < 3; ++i) d += double(a[i]) * b[i], la += double(a[i]) * a[i], lb += double(b[i]) * b[i];
  return la > 0 && lb > 0 ? d / std::sqrt(la * lb) : 0;
}

}  // namespace

RefValues bench_reference(const FunctionSig& fn, const RefEval& ref, bool backscatter_horizon_pole,
                          const std::vector<float>& inputs, int cases) {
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
  eval_reference(b, fn, inputs, cases, true, &v);
  return v;
}

ErrorStats error_stats(const FunctionSig& fn, const std::vector<float>& inputs, int cases, const std::vector<float>& gpu,
                       const RefValues& exact, bool with_s, double abs_floor) {
  ErrorStats s;
  s.cases = cases;
  s.has_E = with_s;
  const int comps = fn.input_components();
  const int n = vec3_at(fn, "N"), l = vec3_at(fn, "L"), v = vec3_at(fn, "V");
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
