#include "reference/toon.h"

namespace sk::ref {

double toon_level(double intensity) {
  if (intensity > 0.95) return 1.0;
  if (intensity > 0.5) return 0.6;
  if (intensity > 0.25) return 0.4;
  return 0.0;
}

double toon(const dvec3& N, const dvec3& L) {
  return toon_level(clamp_cos(glm::dot(normalize_or_zero(N), normalize_or_zero(L))));
}

}  // namespace sk::ref
