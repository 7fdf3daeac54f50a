#include "reference/cook_torrance.h"

#include <algorithm>
#include <cmath>

#include "reference/fresnel.h"

namespace sk::ref {

double cook_torrance_g_over_nv(double cos_h, double cos_l, double cos_v, double h_dot_v) {
  // H.V >= (N.L + N.V)/2 > 0; the floor only matters for subnormal cosines (pole).
  const double masking = 2.0 * cos_h / std::max(h_dot_v, kMinDenominator);  // G_v / (N.V)
  const double g_v = masking * cos_v, g_l = masking * cos_l;
  if (g_v <= g_l && g_v <= 1.0) return masking;  // G = g_v: N.V cancels exactly
  if (g_l <= 1.0) return masking * (cos_l / cos_v);  // G = g_l < g_v, so N.L/N.V < 1
  return 1.0 / std::max(cos_v, kMinDenominator);     // G = 1 <= g_v bounds N.V from below
}

double cook_torrance(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double roughness,
                     double F0) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  const double cos_l = glm::dot(N, L), cos_v = glm::dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;  // light or viewer below the horizon

  const dvec3 H = half_vector(L, V);
  const double cos_h = std::min(glm::dot(N, H), 1.0);  // > 0 here; rounding above 1 cut
  // H.V = |L + V|/2 for unit L, V: dot(H, V) would lose it to rounding at L ~ -V (the
  // normalization of L and V is not exact in double either).
  const double h_dot_v = 0.5 * glm::length(L + V);

  // R: Beckmann without 1/pi, tan^2 = (1 - c^2)/c^2.
  const double r = std::max(roughness, kMinRoughness);  // r = 0 is a Dirac delta
  const double r2 = r * r;
  const double c2 = cos_h * cos_h;
  if (!(c2 > 0.0)) return 0.0;  // N.H underflowed: the limit of R is 0
  const double tan2 = std::max(0.0, (1.0 - c2) / c2);
  const double gauss = std::exp(-tan2 / r2);
  if (gauss == 0.0) return 0.0;  // exp underflowed: limit 0, and (N.H)^4 may be 0 too
  const double R = gauss / (r2 * c2 * c2);

  return schlick(h_dot_v, F0) * cook_torrance_g_over_nv(cos_h, cos_l, cos_v, h_dot_v) * R;
}

}  // namespace sk::ref
