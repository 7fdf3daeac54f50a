#include "reference/energy.h"

#include <algorithm>
#include <cmath>

#include "reference/cook_torrance.h"
#include "reference/fresnel.h"
#include "reference/lambert_phong.h"

namespace sk::ref {

namespace {

double cos_nl(const dvec3& N, const dvec3& L) { return clamp_cos(glm::dot(normalize_or_zero(N), normalize_or_zero(L))); }

}  // namespace

double phong_normalized(const dvec3& N, const dvec3& L, const dvec3& V, double shininess) {
  const double s = std::max(shininess, 0.0);
  return (s + 2.0) / (2.0 * kPi) * phong(N, L, V, s) * cos_nl(N, L);
}

double blinn_phong_normalization(double shininess) {
  const double s = std::max(shininess, 0.0);
  return (s + 2.0) * (s + 4.0) / (8.0 * kPi * (std::exp2(-0.5 * s) + s));
}

double blinn_phong_normalized(const dvec3& N, const dvec3& L, const dvec3& V, double shininess) {
  const double s = std::max(shininess, 0.0);
  return blinn_phong_normalization(s) * blinn_phong(N, L, V, s) * cos_nl(N, L);
}

double blinn_phong_normalized_approx(const dvec3& N, const dvec3& L, const dvec3& V, double shininess) {
  const double s = std::max(shininess, 0.0);
  return (s + 8.0) / (8.0 * kPi) * blinn_phong(N, L, V, s) * cos_nl(N, L);
}

double cook_torrance_walter(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double roughness, double F0) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in), V = normalize_or_zero(V_in);
  const double cos_l = glm::dot(N, L), cos_v = glm::dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;
  const dvec3 H = half_vector(L, V);
  // H.V = |L + V|/2 for unit L, V (dot(H, V) loses it to rounding at L ~ -V).
  const double cos_h = std::min(glm::dot(N, H), 1.0), h_dot_v = 0.5 * glm::length(L + V);
  const double r = std::max(roughness, kMinRoughness), r2 = r * r, c2 = cos_h * cos_h;
  if (!(c2 > 0.0)) return 0.0;
  const double tan2 = std::max(0.0, (1.0 - c2) / c2);
  const double e = std::exp(-tan2 / r2);
  if (e == 0.0) return 0.0;
  const double D = e / (kPi * r2 * c2 * c2);  // Beckmann, Walter et al. 2007 eq. 25
  // G / (N.V) by the lecture's cases (never 0/0), then D F G / (4 N.L N.V) times N.L.
  return D * schlick(h_dot_v, F0) * cook_torrance_g_over_nv(cos_h, cos_l, cos_v, h_dot_v) / 4.0;
}

double ward_normalized(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double roughness) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in), V = normalize_or_zero(V_in);
  const double cos_l = glm::dot(N, L), cos_v = glm::dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;
  const dvec3 h = L + V;
  // (h.N)^2 floored at kMinDenominator, as the GLSL floors it (the pole at L = -V grazing).
  const double hn2 = std::max(glm::dot(h, N) * glm::dot(h, N), kMinDenominator);
  const dvec3 H = normalize_or_zero(h);
  const double c2 = std::min(glm::dot(N, H) * glm::dot(N, H), 1.0);
  if (!(c2 > 0.0)) return 0.0;
  const double tan2 = std::max(0.0, (1.0 - c2) / c2);
  const double r = std::max(roughness, kMinRoughness), r2 = r * r;
  const double e = std::exp(-tan2 / r2);
  if (e == 0.0) return 0.0;
  // (h.h)/(h.N)^4 (N.L) in an order that cannot overflow where e > 0: (h.h)/(h.N)^2 ~ 1 + tan^2.
  return (glm::dot(h, h) / hn2) * e * (cos_l / hn2) / (kPi * r2);
}

}  // namespace sk::ref
