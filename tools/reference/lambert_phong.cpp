#include "reference/lambert_phong.h"

#include <algorithm>
#include <cmath>

namespace sk::ref {

double clamped_pow(double x, double s) {
  // x <= 0: outside the lobe (and pow of a negative base is NaN in GLSL/Mesa); this is
  // also the pow(0, 0) := 0 rule.
  if (!(x > 0.0)) return 0.0;
  // Rounding can push a unit-vector cosine a hair above 1; the lobe peaks at exactly 1.
  return std::pow(std::min(x, 1.0), std::max(s, 0.0));
}

double lambert(const dvec3& N_in, const dvec3& L_in) {
  return clamp_cos(glm::dot(normalize_or_zero(N_in), normalize_or_zero(L_in)));
}

double phong(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double shininess) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  if (!(glm::dot(N, L) > 0.0)) return 0.0;  // light below the horizon
  const dvec3 R = reflect_about(L, N);
  return clamped_pow(glm::dot(R, V), shininess);
}

double blinn_phong(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double shininess) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  if (!(glm::dot(N, L) > 0.0)) return 0.0;  // light below the horizon
  const dvec3 H = half_vector(L, V);        // zero at L = -V: N.H = 0, no highlight
  return clamped_pow(glm::dot(N, H), shininess);
}

}  // namespace sk::ref
