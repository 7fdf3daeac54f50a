#include "reference/common.h"

#include <algorithm>
#include <cmath>

namespace sk::ref {

double safe_acos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

double safe_sqrt(double x) { return std::sqrt(std::max(0.0, x)); }

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

dvec3 normalize_or_zero(const dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  // Zero vector (or NaN components): no direction; callers then see cosines of 0.
  if (!(m > 0.0)) return dvec3(0.0);
  const dvec3 s = v / m;  // largest component is now +-1: no under/overflow in dot(s, s)
  return s / std::sqrt(glm::dot(s, s));
}

dvec3 half_vector(const dvec3& L, const dvec3& V) { return normalize_or_zero(L + V); }

dvec3 reflect_about(const dvec3& L, const dvec3& N) { return 2.0 * glm::dot(N, L) * N - L; }

// Squared length below which a cross product / projection is treated as degenerate.
// Only the exact singular points reach it in practice; 1e-24 is still a normal float.
static constexpr double kDegenerate2 = 1e-24;

// tangent_frame() for an N already normalized.
static Frame blended_frame(const dvec3& N) {
  const double w = smoothstep(kFrameBlendStart, 1.0, std::abs(N.x));
  const dvec3 a(1.0 - w, w, 0.0);
  dvec3 c = glm::cross(N, a);
  // N parallel to a(N): the field's unavoidable zero (N* in common.h). Any tangent will do.
  if (glm::dot(c, c) < kDegenerate2) c = glm::cross(N, dvec3(0.0, 0.0, 1.0));
  const dvec3 t1 = normalize_or_zero(c);
  return {t1, glm::cross(N, t1)};
}

Frame tangent_frame(const dvec3& N) { return blended_frame(normalize_or_zero(N)); }

Frame tangent_frame(const dvec3& N_in, const dvec3& tangent) {
  const dvec3 N = normalize_or_zero(N_in);
  const dvec3 t = normalize_or_zero(tangent);
  const dvec3 p = t - N * glm::dot(N, t);  // Gram-Schmidt: remove the normal component
  // Tangent along N (or zero): no direction left in the tangent plane.
  if (glm::dot(p, p) < kDegenerate2) return blended_frame(N);
  const dvec3 t1 = normalize_or_zero(p);
  return {t1, glm::cross(N, t1)};
}

}  // namespace sk::ref
