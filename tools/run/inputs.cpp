#include "run/inputs.h"

#include <fmt/format.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <map>
#include <random>

#include "common/huge_pages.h"

namespace sk {

namespace {

using V3 = std::array<double, 3>;

V3 norm(V3 v) {
  double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 0 ? V3{v[0] / l, v[1] / l, v[2] / l} : V3{0, 0, 1};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// An orthonormal frame (t, b, n) around n.
void frame(const V3& n, V3* t, V3* b) {
  V3 a = std::fabs(n[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  *t = norm(cross(a, n));
  *b = cross(n, *t);
}
// Direction at polar angle theta, azimuth phi (radians) around n.
V3 polar(const V3& n, double theta, double phi) {
  V3 t, b;
  frame(n, &t, &b);
  double s = std::sin(theta), c = std::cos(theta);
  return norm({s * std::cos(phi) * t[0] + s * std::sin(phi) * b[0] + c * n[0],
               s * std::cos(phi) * t[1] + s * std::sin(phi) * b[1] + c * n[1],
               s * std::cos(phi) * t[2] + s * std::sin(phi) * b[2] + c * n[2]});
}
// A direction whose cosine with n is exactly-ish `c` (grazing cases), azimuth phi.
V3 at_cosine(const V3& n, double c, double phi) { return polar(n, std::acos(std::clamp(c, -1.0, 1.0)), phi); }

// The spec's hard cases for (N, L, V): back-facing light or viewer, L = -V, L = V = N,
// grazing N.L or N.V of 0, +-1e-7 and +-1e-30, N parallel to x, H = N.
std::vector<std::array<V3, 3>> hard_directions() {
  const double d = M_PI / 180;
  std::vector<V3> normals = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, norm({1, 1e-4, 0}), {0, 1, 0},
                             norm({1, 2, 3})};
  std::vector<std::array<V3, 3>> out;
  for (const V3& n : normals) {
    auto add = [&](V3 l, V3 v) { out.push_back({n, l, v}); };
    V3 v45 = polar(n, 45 * d, 0);
    add(n, n);                                    // L = V = N
    add(polar(n, 45 * d, M_PI), v45);             // H = N (mirror)
    add(polar(n, 60 * d, M_PI), polar(n, 60 * d, 0));
    V3 minus_v{-v45[0], -v45[1], -v45[2]};
    add(minus_v, v45);                            // L = -V: H undefined
    add(polar(n, 120 * d, 0), v45);               // back-facing light
    add(v45, polar(n, 120 * d, M_PI));            // back-facing viewer
    add(polar(n, 180 * d, 0), n);                 // light straight below
    for (double c : {0.0, 1e-7, -1e-7, 1e-30, -1e-30, 1.2e-7}) {
      add(at_cosine(n, c, 0), v45);               // grazing light
      add(v45, at_cosine(n, c, M_PI));            // grazing viewer
      add(at_cosine(n, c, 0), at_cosine(n, c, M_PI));  // both grazing, opposite
      add(at_cosine(n, c, 0), at_cosine(n, c, 0));     // both grazing, same side
    }
    add(polar(n, 89.9 * d, 0), polar(n, 89.9 * d, 1.0));  // both near 90 degrees
  }
  return out;
}

}  // namespace

bool make_inputs(const FunctionTest& t, const FunctionSig& fn, std::vector<float>* out,
                 int* cases, std::string* error) {
  constexpr long long kLimit = 16 << 20;  // cases
  std::vector<const ParamSig*> params;
  for (const auto& p : fn.params)
    if (!p.out) params.push_back(&p);
  const int comps = fn.input_components();

  if (!t.cases.empty()) {  // explicit cases
    *cases = static_cast<int>(t.cases.size());
    assign_huge(*out, static_cast<std::size_t>(*cases) * comps, 0.0f);
    for (int c = 0; c < *cases; ++c) {
      int k = 0;
      for (const ParamSig* p : params) {
        auto it = t.cases[static_cast<std::size_t>(c)].find(p->name);
        if (it == t.cases[static_cast<std::size_t>(c)].end() || static_cast<int>(it->second.size()) != p->type.components) {
          *error = fmt::format("case {}: parameter '{}' needs {} number(s)", c + 1, p->name, p->type.components);
          return false;
        }
        for (int i = 0; i < p->type.components; ++i) (*out)[static_cast<std::size_t>(c) * comps + k++] = static_cast<float>(it->second[static_cast<std::size_t>(i)]);
      }
    }
    return true;
  }

  const bool hard = !t.hard_cases.empty();
  std::vector<std::array<V3, 3>> dirs;
  if (hard) dirs = hard_directions();
  auto is_dir = [&](const std::string& n) { return hard && (n == "N" || n == "L" || n == "V"); };
  // Grid sizes (mixed radix), in parameter order.
  std::vector<int> radix;
  if (hard) radix.push_back(static_cast<int>(dirs.size()));
  for (const ParamSig* p : params) {
    if (is_dir(p->name)) continue;
    auto it = t.inputs.find(p->name);
    if (it == t.inputs.end()) {
      *error = fmt::format("no input generator for parameter '{}' of {}", p->name, fn.name);
      return false;
    }
    const InputGen& g = it->second;
    if (g.kind == InputGen::Grid) radix.push_back(g.n);
    else if (g.kind == InputGen::Values) radix.push_back(static_cast<int>(g.value.size()));
    else if (g.kind == InputGen::Angles)
      radix.push_back(static_cast<int>(std::min<long long>(static_cast<long long>(g.theta_n) * g.phi_n, kLimit + 1)));
    else radix.push_back(1);
  }
  std::vector<const InputGen*> gens(params.size(), nullptr);
  for (std::size_t i = 0; i < params.size(); ++i)
    if (!is_dir(params[i]->name)) gens[i] = &t.inputs.at(params[i]->name);
  long long product = 1;  // saturated just above the limit: every radix is at most that
  for (int r : radix) product = std::min<long long>(product * r, kLimit + 1);
  long long total = std::max<long long>(t.count, product);
  if (total > kLimit) {
    *error = fmt::format("{}{} cases: the limit is 16777216", product > kLimit ? "more than " : "",
                         product > kLimit ? kLimit : total);
    return false;
  }
  *cases = static_cast<int>(total);
  assign_huge(*out, static_cast<std::size_t>(total) * comps, 0.0f);
  std::mt19937_64 rng(t.seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit01;
  auto sphere = [&] { return norm({gauss(rng), gauss(rng), gauss(rng)}); };
  // This case's vector values, for "around": parameter index -> value.
  std::vector<V3> current(params.size(), V3{0, 0, 1});
  std::vector<int> around_index(params.size(), -1);
  for (std::size_t i = 0; i < params.size(); ++i) {
    auto it = t.inputs.find(params[i]->name);
    if (it == t.inputs.end() || it->second.around_param.empty()) continue;
    for (std::size_t j = 0; j < params.size(); ++j)
      if (params[j]->name == it->second.around_param) around_index[i] = static_cast<int>(j);
    if (around_index[i] < 0) {
      *error = fmt::format("'{}' is around '{}', which is not a parameter", params[i]->name, it->second.around_param);
      return false;
    }
  }
  std::vector<int> digit(radix.size());
  std::vector<double> v;
  v.reserve(4);
  for (long long c = 0; c < total; ++c) {
    long long idx = c % product;
    for (std::size_t r = radix.size(); r-- > 0;) {
      digit[r] = static_cast<int>(idx % radix[r]);
      idx /= radix[r];
    }
    int k = 0;
    std::size_t ri = hard ? 1 : 0;
    for (std::size_t pi_ = 0; pi_ < params.size(); ++pi_) {
      const ParamSig* p = params[pi_];
      v.assign(static_cast<std::size_t>(p->type.components), 0.0);
      if (is_dir(p->name)) {
        const auto& trip = dirs[static_cast<std::size_t>(digit[0])];
        const V3& d = p->name == "N" ? trip[0] : p->name == "L" ? trip[1] : trip[2];
        for (int i = 0; i < 3 && i < p->type.components; ++i) v[static_cast<std::size_t>(i)] = d[static_cast<std::size_t>(i)];
      } else {
        const InputGen& g = *gens[pi_];
        int dg = digit[ri++];
        auto axis = [&]() -> V3 {
          if (around_index[pi_] >= 0) return current[static_cast<std::size_t>(around_index[pi_])];
          return g.around.size() == 3 ? norm({g.around[0], g.around[1], g.around[2]}) : V3{0, 0, 1};
        };
        switch (g.kind) {
          case InputGen::Value:
            for (std::size_t i = 0; i < v.size(); ++i) v[i] = g.value[std::min(i, g.value.size() - 1)];
            break;
          case InputGen::Uniform: v[0] = g.lo + (g.hi - g.lo) * unit01(rng); break;
          case InputGen::Values: v[0] = g.value[static_cast<std::size_t>(dg)]; break;
          case InputGen::Grid: v[0] = g.n == 1 ? g.lo : g.lo + (g.hi - g.lo) * dg / (g.n - 1); break;
          case InputGen::Sphere: {
            V3 s = sphere();
            for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(i)];
            break;
          }
          case InputGen::Hemisphere: {
            V3 a = axis(), s = sphere();
            if (dot(a, s) < 0) s = {-s[0], -s[1], -s[2]};
            for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(i)];
            break;
          }
          case InputGen::Angles: {
            int ti = dg / g.phi_n, pi = dg % g.phi_n;
            double th = g.theta_n == 1 ? g.theta_lo : g.theta_lo + (g.theta_hi - g.theta_lo) * ti / (g.theta_n - 1);
            double ph = g.phi_n == 1 ? g.phi_lo : g.phi_lo + (g.phi_hi - g.phi_lo) * pi / g.phi_n;
            V3 s = polar(axis(), th * M_PI / 180, ph * M_PI / 180);
            for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(i)];
            break;
          }
        }
      }
      if (p->type.components == 3) current[pi_] = {v[0], v[1], v[2]};
      for (double x : v) (*out)[static_cast<std::size_t>(c) * comps + k++] = static_cast<float>(x);
    }
  }
  return true;
}

}  // namespace sk
