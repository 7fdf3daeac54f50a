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

// Iterations of the bisection toward a gate: the segment's own length (an ulp of the
// inputs) halved 64 times, down to double's resolution of the cosines on it.
constexpr int kBisections = 64;

// along = the far end of a segment from base whose gate status differs from base's (gated_base).
// Walks toward the crossing; every value met widens *sum (the change from exact) component-wise.
// *f is scratch. along is left at the far end's last point.
void bisect_to_gate(const ref::RefFunction& rf, const std::vector<double>& base, std::vector<double>& along,
                    bool gated_base, const double* exact, std::vector<double>* sum, std::vector<double>* f) {
  const std::vector<double> far = along;
  double lo = 0, hi = 1;  // status(lo) = gated_base, status(hi) = !gated_base
  for (int it = 0; it < kBisections; ++it) {
    const double t = 0.5 * (lo + hi);
    if (!(t > lo && t < hi)) break;
    for (std::size_t k = 0; k < base.size(); ++k) along[k] = base[k] + t * (far[k] - base[k]);
    rf.eval(along.data(), f->data());
    bool g = false;
    for (std::size_t r = 0; r < f->size(); ++r) {
      (*sum)[r] = std::max((*sum)[r], change((*f)[r], exact[r]));
      g = g || gated((*f)[r]);
    }
    (g == gated_base ? lo : hi) = t;
  }
}

// The spacing of floats at x (the larger side).
double float_spacing(double x) {
  const float xf = static_cast<float>(x);
  return std::max(static_cast<double>(std::nextafter(xf, INFINITY)) - xf,
                  xf - static_cast<double>(std::nextafter(xf, -INFINITY)));
}

// Whether the rounding box of the inputs (each component one float step either way) comes
// within a float step of L = -V with N.L and N.V both as small as the steps can make them: the
// steps of a unit vector's largest components resolve its direction (a tiny component's own
// step is finer than anything its vector can resolve). There H = (L + V)/|L + V| can point
// anywhere and N.L, N.V can both be positive with |L + V| down to the float sum's size (1e-16
// and less): a model with the backscatter-horizon pole takes every value from 0 to beyond
// float's range on the box. N, L, V at offsets n, l, v of args.
bool box_reaches_backscatter_horizon(const std::vector<double>& args, std::size_t n, std::size_t l, std::size_t v) {
  double nl = 0, nv = 0, reach_l = 0, reach_v = 0, big_l = 0, big_v = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    big_l = std::max(big_l, std::fabs(args[l + i]));
    big_v = std::max(big_v, std::fabs(args[v + i]));
  }
  const double dir = float_spacing(big_l) + float_spacing(big_v);
  for (std::size_t i = 0; i < 3; ++i) {
    const double N = args[n + i], L = args[l + i], V = args[v + i];
    if (std::fabs(L + V) > dir) return false;
    nl += N * L, nv += N * V;
    reach_l += std::fabs(N) * float_spacing(L) + std::fabs(L) * float_spacing(N);
    reach_v += std::fabs(N) * float_spacing(V) + std::fabs(V) * float_spacing(N);
  }
  return std::fabs(nl) <= reach_l && std::fabs(nv) <= reach_v;
}

// Offset of parameter name in the flattened arguments, or -1.
int param_offset(const ref::RefFunction& rf, const char* name) {
  int a = 0;
  for (const auto& p : rf.params) {
    if (p.name == name && p.components == 3) return a;
    a += p.components;
  }
  return -1;
}

// Cases [lo, hi) into out (already sized).
void eval_range(const RefBinding& b, const float* inputs, int comps, int rc, bool sensitivity,
                int lo, int hi, RefValues* out) {
  const ref::RefFunction& rf = *b.rf;
  const std::size_t n = static_cast<std::size_t>(b.args), m = static_cast<std::size_t>(rc);
  std::vector<double> args(n), base(n), f(m), sum(m), d(m);
  const int on = param_offset(rf, "N"), ol = param_offset(rf, "L"), ov = param_offset(rf, "V");
  const bool pole = rf.backscatter_horizon_pole && on >= 0 && ol >= 0 && ov >= 0;
  for (int c = lo; c < hi; ++c) {
    const float* in = inputs + static_cast<std::size_t>(c) * comps;
    std::size_t a = 0;
    for (std::size_t i = 0; i < rf.params.size(); ++i)
      for (int j = 0; j < rf.params[i].components; ++j) base[a++] = in[b.offsets[i] + j];
    args = base;
    double* exact = &out->exact[static_cast<std::size_t>(c) * m];
    rf.eval(args.data(), exact);
    if (!sensitivity) continue;
    // No limit within the box: rounding alone can give any value (S infinite, as for a pole
    // one step away).
    if (pole && box_reaches_backscatter_horizon(base, static_cast<std::size_t>(on), static_cast<std::size_t>(ol),
                                                static_cast<std::size_t>(ov))) {
      std::fill_n(&out->S[static_cast<std::size_t>(c) * m], m, INFINITY);
      continue;
    }
    std::fill(sum.begin(), sum.end(), 0.0);
    const bool gated_here = std::any_of(exact, exact + m, gated);
    bool gate = gated_here;
    for (std::size_t k = 0; k < n; ++k) {
      const float xf = static_cast<float>(base[k]);
      if (!std::isfinite(xf)) continue;
      std::fill(d.begin(), d.end(), 0.0);
      for (float toward : {INFINITY, -INFINITY}) {
        args[k] = std::nextafter(xf, toward);
        rf.eval(args.data(), f.data());
        for (std::size_t r = 0; r < m; ++r) d[r] = std::max(d[r], change(f[r], exact[r]));
        const bool g = std::any_of(f.begin(), f.end(), gated);
        // Across a gate (see bisect_to_gate); the other inputs stay as they are.
        if (g != gated_here) bisect_to_gate(rf, base, args, gated_here, exact, &d, &f);
        gate = gate || g;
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
      // The pattern's corner is across the gate: the segment to it lies in the rounding box,
      // and so do the points next to the gate on it. Where the gate is a pole's edge (1/(N.L)
      // (N.V) at both horizons, 1/sqrt((N.L)(N.V))), only those show how far the value goes:
      // bisect to the gate, keeping the largest change on the way.
      if (std::any_of(f.begin(), f.end(), gated) != gated_here)
        bisect_to_gate(rf, base, args, gated_here, exact, &sum, &f);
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
