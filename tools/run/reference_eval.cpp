#include "run/reference_eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <thread>

#include "common/huge_pages.h"

namespace sk {

namespace {

// |a - b| where both are finite or equal; any other pair (NaN, an infinity on one side only)
// is an unbounded change.
double change(double a, double b) {
  if (a == b) return 0;
  if (std::isfinite(a) && std::isfinite(b)) return std::fabs(a - b);
  return INFINITY;
}

// Joint perturbations where a gate is within one ulp: every component at once to a
// neighbouring float, the signs from a hash of the case index (the same for any split over
// threads).
constexpr int kPatterns = 16;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A value a gate of the models gives (0 below the horizon), or none at all.
bool gated(double v) { return v == 0 || !std::isfinite(v); }

// Cases [lo, hi) into out (already sized).
void eval_range(const RefBinding& b, const float* inputs, int comps, int rc, bool sensitivity,
                int lo, int hi, RefValues* out) {
  const ref::RefFunction& rf = *b.rf;
  const std::size_t n = static_cast<std::size_t>(b.args), m = static_cast<std::size_t>(rc);
  std::vector<double> args(n), base(n), f(m), sum(m), d(m);
  for (int c = lo; c < hi; ++c) {
    const float* in = inputs + static_cast<std::size_t>(c) * comps;
    std::size_t a = 0;
    for (std::size_t i = 0; i < rf.params.size(); ++i)
      for (int j = 0; j < rf.params[i].components; ++j) base[a++] = in[b.offsets[i] + j];
    args = base;
    double* exact = &out->exact[static_cast<std::size_t>(c) * m];
    rf.eval(args.data(), exact);
    if (!sensitivity) continue;
    std::fill(sum.begin(), sum.end(), 0.0);
    bool gate = std::any_of(exact, exact + m, gated);
    for (std::size_t k = 0; k < n; ++k) {
      const float xf = static_cast<float>(base[k]);
      if (!std::isfinite(xf)) continue;
      std::fill(d.begin(), d.end(), 0.0);
      for (float toward : {INFINITY, -INFINITY}) {
        args[k] = std::nextafter(xf, toward);
        rf.eval(args.data(), f.data());
        for (std::size_t r = 0; r < m; ++r) d[r] = std::max(d[r], change(f[r], exact[r]));
        gate = gate || std::any_of(f.begin(), f.end(), gated);
      }
      args[k] = base[k];
      for (std::size_t r = 0; r < m; ++r) sum[r] += d[r];
    }
    // A gate that needs two inputs to move together (N.L > 0 and N.V > 0 at once) is
    // invisible one component at a time: there the joint patterns bound S too.
    for (int p = 0; gate && p < kPatterns; ++p) {
      std::uint64_t bits = splitmix64(static_cast<std::uint64_t>(c) * kPatterns + static_cast<std::uint64_t>(p));
      for (std::size_t k = 0; k < n; ++k) {
        const float xf = static_cast<float>(base[k]);
        if (std::isfinite(xf)) args[k] = std::nextafter(xf, (bits >> (k % 64)) & 1 ? INFINITY : -INFINITY);
      }
      rf.eval(args.data(), f.data());
      for (std::size_t r = 0; r < m; ++r) sum[r] = std::max(sum[r], change(f[r], exact[r]));
    }
    double* s = &out->S[static_cast<std::size_t>(c) * m];
    for (std::size_t r = 0; r < m; ++r) s[r] = std::max(sum[r], ulp_floor(exact[r]));
  }
}

}  // namespace

double ulp_floor(double v) {
  v = std::fabs(v);
  if (!(v >= FLT_MIN)) return FLT_MIN;  // 0, denormal results (GLSL may flush them), NaN
  if (std::isinf(v)) return INFINITY;
  int e = 0;
  std::frexp(v, &e);  // v = m 2^e, m in [0.5, 1): a float there is spaced 2^(e - 24)
  return std::max(std::ldexp(1.0, e - 24), static_cast<double>(FLT_MIN));
}

bool bind_reference(const std::string& ref_name, const FunctionSig& fn, RefBinding* b, std::string* error) {
  b->rf = ref::find_reference(ref_name);
  b->offsets.clear();
  b->args = 0;
  if (!b->rf) {
    *error = fmt::format("no built-in reference for {}: use oracle = \"expected\" or \"glsl:...\"", ref_name);
    return false;
  }
  for (const auto& rp : b->rf->params) {
    int k = 0, found = -1;
    for (const auto& sp : fn.params) {
      if (sp.out) continue;
      if (sp.name == rp.name && sp.type.components == rp.components && sp.type.base == 'f') found = k;
      k += sp.type.components;
    }
    if (found < 0) {
      *error = fmt::format("the reference of {} has parameter '{}' that {} lacks", ref_name, rp.name, fn.name);
      return false;
    }
    b->offsets.push_back(found);
    b->args += rp.components;
  }
  int rc = fn.void_result ? 0 : fn.result.components;
  for (const auto& p : fn.params)
    if (p.out) rc += p.type.components;
  if (b->rf->result_components != rc) {
    *error = fmt::format("the reference of {} and {} return different sizes", ref_name, fn.name);
    return false;
  }
  return true;
}

void eval_reference(const RefBinding& b, const FunctionSig& fn, const std::vector<float>& inputs,
                    int cases, bool sensitivity, RefValues* out) {
  const int rc = b.rf->result_components;
  const int comps = fn.input_components();
  const std::size_t n = static_cast<std::size_t>(cases) * static_cast<std::size_t>(rc);
  assign_huge(out->exact, n, 0.0);
  if (sensitivity) assign_huge(out->S, n, 0.0);
  else out->S.clear();
  // Each case is independent: threads only change how fast, never what.
  const long long work = static_cast<long long>(cases) * (sensitivity ? 1 + 2 * b.args : 1);
  int threads = static_cast<int>(std::min<unsigned>(8, std::max(1u, std::thread::hardware_concurrency())));
  if (work < 20000) threads = 1;
  if (threads == 1) {
    eval_range(b, inputs.data(), comps, rc, sensitivity, 0, cases, out);
    return;
  }
  std::vector<std::thread> pool;
  const int chunk = (cases + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const int lo = std::min(cases, t * chunk), hi = std::min(cases, lo + chunk);
    if (lo < hi)
      pool.emplace_back([&, lo, hi] { eval_range(b, inputs.data(), comps, rc, sensitivity, lo, hi, out); });
  }
  for (auto& th : pool) th.join();
}

}  // namespace sk
