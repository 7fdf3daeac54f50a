#include "reference/ashikhmin_shirley.h"

#include <algorithm>
#include <cmath>

#include "reference/fresnel.h"

namespace sk::ref {

// 1 - (1 - c/2)^5 for a cosine clamped to [0, 1].
static double diffuse_falloff(double c) {
  // 1 - (1 - c/2)^5 as -expm1(5 log1p(-c/2)): the plain form cancels for small c (grazing
  // light, c ~ 6e-17: 1 - c/2 rounds to 1 in double and the falloff to 0, not to 5c/2).
  return -std::expm1(5.0 * std::log1p(-0.5 * saturate(c)));
}

double ashikhmin_shirley_diffuse(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in,
                                 double F0) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  return 28.0 / (23.0 * kPi) * (1.0 - saturate(F0)) * diffuse_falloff(glm::dot(N, L)) *
         diffuse_falloff(glm::dot(N, V));
}

double ashikhmin_shirley_specular(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in,
                                  const dvec3& t1_in, const dvec3& t2_in, double nu, double nv,
                                  double F0) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  const double cos_l = glm::dot(N, L), cos_v = glm::dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;  // light or viewer below the horizon

  const dvec3 H = half_vector(L, V);
  const double cos_h = std::min(glm::dot(N, H), 1.0);  // in (0, 1]; rounding above 1 cut
  // H.L = H.V = |L + V|/2 for unit L, V (dot(H, L) loses it to rounding at L ~ -V).
  const double h_dot_l = 0.5 * glm::length(L + V);      // in (0, 1]
  const double eu = std::max(nu, 0.0), ev = std::max(nv, 0.0);  // sqrt needs nu, nv >= 0

  // (N.H)^E with E = (nu a^2 + nv b^2)/(a^2 + b^2): the 0/0 at H = N has limit 1.
  const double a = glm::dot(H, normalize_or_zero(t1_in));
  const double b = glm::dot(H, normalize_or_zero(t2_in));
  const double tangential = a * a + b * b;
  const double lobe =
      tangential > 0.0 ? std::pow(cos_h, (eu * a * a + ev * b * b) / tangential) : 1.0;

  const double norm = std::sqrt((eu + 1.0) * (ev + 1.0)) / (8.0 * kPi);
  // Pole at the horizon (header): floor only to stay finite for subnormal cosines.
  const double denom = std::max(h_dot_l * std::max(cos_l, cos_v), kMinDenominator);
  return norm * lobe * schlick(h_dot_l, F0) / denom;
}

double ashikhmin_shirley_specular(const dvec3& N, const dvec3& L, const dvec3& V, double nu,
                                  double nv, double F0) {
  const Frame f = tangent_frame(N);
  return ashikhmin_shirley_specular(N, L, V, f.t1, f.t2, nu, nv, F0);
}

}  // namespace sk::ref
