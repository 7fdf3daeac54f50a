#include "run/metamorphic.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "reference/common.h"
#include "run/compare.h"

namespace sk {

namespace {

using glm::dvec3;

// The transforms; their index salts the per-case hash, so two properties of one test do not
// make the same choices.
const std::vector<std::string>& names() {
  static const std::vector<std::string> n = {"swap", "swap_brdf", "rotation_about_n", "mirror",
                                             "mirror_tangent", "normalization"};
  return n;
}

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A number in [0, 1) from a hash.
double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

// The 3-component float in-parameters: name -> offset in a case, in signature order.
struct Vec3Param {
  std::string name;
  int offset;
};
std::vector<Vec3Param> vec3_params(const FunctionSig& fn) {
  std::vector<Vec3Param> out;
  int k = 0;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    if (p.type.components == 3 && p.type.base == 'f') out.push_back({p.name, k});
    k += p.type.components;
  }
  return out;
}
int offset_of(const std::vector<Vec3Param>& ps, const char* name) {
  for (const auto& p : ps)
    if (p.name == name) return p.offset;
  return -1;
}

dvec3 load(const float* in, int off) { return dvec3(in[off], in[off + 1], in[off + 2]); }
void store(float* out, int off, const dvec3& v) {
  for (int i = 0; i < 3; ++i) out[off + i] = static_cast<float>(v[i]);  // round to nearest
}

// The cosine of two float 3-vectors in double, normalized as the references normalize.
double cosine(const float* in, int a, int b) {
  dvec3 u = load(in, a), w = load(in, b);
  double l = glm::length(u) * glm::length(w);
  return l > 0 ? glm::dot(u, w) / l : 0;
}

// A unit vector orthogonal to n (n unit).
dvec3 any_tangent(const dvec3& n) {
  dvec3 a = std::fabs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  return glm::normalize(glm::cross(a, n));
}

// v reflected through the plane with unit normal m.
dvec3 reflect_plane(const dvec3& v, const dvec3& m) { return v - 2.0 * glm::dot(v, m) * m; }

// The same direction with a length differing by one ulp of normalization: times 1 - 2^-24
// or 1 + 2^-24, or re-normalized in double (v/|v|, rounded again). Float rounding alone
// leaves a unit vector's length anywhere within 2^-24 of 1, so all are unit vectors as far
// as float can tell, which is what the modules' contract (common.glsl) asks for.
void renormalize(float* v, std::uint64_t h) {
  const int choice = static_cast<int>(h % 3);
  const double l = std::sqrt(static_cast<double>(v[0]) * v[0] + static_cast<double>(v[1]) * v[1] +
                             static_cast<double>(v[2]) * v[2]);
  if (!(l > 0)) return;
  const double s = choice == 0 ? 1 - 0x1.0p-24 : choice == 1 ? 1 + 0x1.0p-24 : 1 / l;
  for (int i = 0; i < 3; ++i) v[i] = static_cast<float>(static_cast<double>(v[i]) * s);
}

}  // namespace

const std::vector<std::string>& metamorphic_properties() { return names(); }

bool is_metamorphic(const std::string& property) {
  return std::find(names().begin(), names().end(), property) != names().end();
}

bool swap_lv(const FunctionSig& fn, std::vector<float>* in) {
  const auto ps = vec3_params(fn);
  const int l = offset_of(ps, "L"), v = offset_of(ps, "V"), k = fn.input_components();
  if (l < 0 || v < 0) return false;
  for (std::size_t c = 0; c < in->size() / static_cast<std::size_t>(k); ++c)
    for (int i = 0; i < 3; ++i) std::swap((*in)[c * k + l + i], (*in)[c * k + v + i]);
  return true;
}

bool metamorphic_transform(const std::string& property, const FunctionSig& fn, std::uint64_t seed,
                           const std::vector<float>& in, int cases, std::vector<float>* out,
                           std::string* error) {
  const auto ps = vec3_params(fn);
  const int n_off = offset_of(ps, "N"), l_off = offset_of(ps, "L"), v_off = offset_of(ps, "V");
  const int comps = fn.input_components();
  *out = in;
  if (property == "swap" || property == "swap_brdf") {
    if (property == "swap_brdf" && n_off < 0) {
      *error = fmt::format("{} needs a vec3 parameter N; {} has none", property, fn.name);
      return false;
    }
    if (swap_lv(fn, out)) return true;
    *error = fmt::format("{} needs vec3 parameters L and V; {} lacks one", property, fn.name);
    return false;
  }
  if (property == "normalization") {
    if (ps.empty()) {
      *error = fmt::format("normalization needs a vec3 parameter; {} has none", fn.name);
      return false;
    }
  } else if (n_off < 0 || l_off < 0) {
    *error = fmt::format("{} needs vec3 parameters N and L; {} lacks one", property, fn.name);
    return false;
  }
  const std::uint64_t salt = static_cast<std::uint64_t>(
      std::find(names().begin(), names().end(), property) - names().begin());
  // The tangent of mirror_tangent: the function's own (X or t1), else the lecture's frame of
  // N that sk_tangent_frame computes (ref::tangent_frame is the same field in double).
  const int x_off = std::max(offset_of(ps, "X"), offset_of(ps, "t1"));
  for (int c = 0; c < cases; ++c) {
    const float* x = &in[static_cast<std::size_t>(c) * comps];
    float* y = &(*out)[static_cast<std::size_t>(c) * comps];
    const std::uint64_t h = mix64(seed * 0x100000001b3ULL + (salt << 58) + static_cast<std::uint64_t>(c));
    if (property == "normalization") {
      for (std::size_t k = 0; k < ps.size(); ++k) renormalize(y + ps[k].offset, mix64(h + k + 1));
      continue;
    }
    const dvec3 n = ref::normalize_or_zero(load(x, n_off));
    if (property == "rotation_about_n") {
      // Rodrigues' rotation of every direction but N by one angle per case.
      const double a = 2 * M_PI * unit(h), ca = std::cos(a), sa = std::sin(a);
      for (const auto& p : ps) {
        if (p.offset == n_off) continue;
        const dvec3 v = load(x, p.offset);
        store(y, p.offset, v * ca + glm::cross(n, v) * sa + n * (glm::dot(n, v) * (1 - ca)));
      }
    } else if (property == "mirror") {
      // Through the plane of N and a tangent direction at an angle hashed per case.
      const dvec3 t = any_tangent(n), b = glm::cross(n, t);
      const double a = 2 * M_PI * unit(h);
      const dvec3 m = std::cos(a) * t + std::sin(a) * b;
      for (const auto& p : ps)
        if (p.offset != n_off) store(y, p.offset, reflect_plane(load(x, p.offset), m));
    } else {  // mirror_tangent: L and V only, the frame stays
      const dvec3 t1 = x_off >= 0 ? load(x, x_off) : ref::tangent_frame(load(x, n_off)).t1;
      // Alternating per case: the plane of N and t1 (normal along N x t1 = t2) or the plane
      // of N and t2 (normal along t1's part orthogonal to N). Elliptical lobes (functions of
      // (H.t1)^2 and (H.t2)^2) are symmetric under both.
      dvec3 m = (h >> 63) ? glm::cross(n, t1) : t1 - n * glm::dot(n, t1);
      if (!(glm::dot(m, m) > 1e-24)) continue;  // tangent along N: no plane, Tx = x
      m = glm::normalize(m);
      store(y, l_off, reflect_plane(load(x, l_off), m));
      if (v_off >= 0) store(y, v_off, reflect_plane(load(x, v_off), m));
    }
  }
  return true;
}

double judge_metamorphic(const MetamorphicBatch& b, const FunctionSig& fn, const float* x_in, int c, int v,
                         int rc, float gx, double ref_x, double S_x, MetamorphicStats* st) {
  const std::size_t at = static_cast<std::size_t>(c) * rc + v;
  const float gt = (*b.gpu)[at];
  const double ref_t = b.ref->exact[at], S_t = b.ref->S[at];
  double a = gx, bt = gt, ra = ref_x, rb = ref_t, bound = kMetamorphicK * (S_x + S_t);
  if (b.property == "swap_brdf") {
    // f(L, V)/(N.L) = f(V, L)/(N.V): compare f(x) (N.V) with f(Tx) (N.L), each S scaled alike.
    const auto ps = vec3_params(fn);
    const int n = offset_of(ps, "N");
    const double nl = std::fabs(cosine(x_in, n, offset_of(ps, "L")));
    const double nv = std::fabs(cosine(x_in, n, offset_of(ps, "V")));
    a *= nv, bt *= nl, ra *= nv, rb *= nl;
    // S times a cosine can fall below FLT_MIN, the floor of S itself: no finer absolute
    // difference means anything where GLSL may flush denormals.
    bound = kMetamorphicK * (std::max(S_x * nv, static_cast<double>(FLT_MIN)) + std::max(S_t * nl, static_cast<double>(FLT_MIN)));
  }
  auto ratio = [&](double p, double q) {
    if ((std::isnan(p) && std::isnan(q)) || p == q) return 0.0;
    if (std::isnan(p) || std::isnan(q)) return static_cast<double>(INFINITY);
    if (std::isinf(bound)) return 0.0;  // a pole one ulp away: rounding alone gives anything
    return bound > 0 ? std::fabs(p - q) / bound : static_cast<double>(INFINITY);
  };
  const double r = ratio(a, bt), rr = ratio(ra, rb);
  st->max_ref_ratio = std::max(st->max_ref_ratio, rr);
  if (r > 1) ++st->failures;
  if (st->worst_case < 0 || r > st->max_ratio) {
    st->max_ratio = r;
    st->worst_case = c;
    st->worst_value = v;
    st->worst_a = a;
    st->worst_b = bt;
    st->worst_bound = bound;
    st->worst_E_x = error_in_s(gx, ref_x, S_x);
    st->worst_E_t = error_in_s(gt, ref_t, S_t);
  }
  return r;
}

std::string describe_metamorphic(const MetamorphicBatch& b, const MetamorphicStats& st, const FunctionSig& fn,
                                 const std::vector<float>& x_inputs) {
  const bool brdf = b.property == "swap_brdf";
  std::string s = fmt::format("{}: {} value(s) over the bound {:g} (S(x) + S(Tx)){}, max |f(x) - f(Tx)| / bound {:.3g}"
                              " (the double reference: {:.3g})",
                              b.property, st.failures, kMetamorphicK, brdf ? " with f and S times the cosines" : "",
                              st.max_ratio, st.max_ref_ratio);
  if (st.failures == 0 || st.worst_case < 0) return s;
  const std::size_t k = static_cast<std::size_t>(st.worst_case) * static_cast<std::size_t>(fn.input_components());
  s += fmt::format("\n    {} worst: x {} -> {:.9g}; Tx {} -> {:.9g}; |difference| {:.3g}, bound {:.3g}; E at x {:.3g},"
                   " at Tx {:.3g}", b.property, describe_inputs(fn, &x_inputs[k]), st.worst_a,
                   describe_inputs(fn, &(*b.inputs)[k]), st.worst_b, std::fabs(st.worst_a - st.worst_b), st.worst_bound,
                   st.worst_E_x, st.worst_E_t);
  return s;
}

}  // namespace sk
