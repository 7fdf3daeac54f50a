#include "reference/fresnel.h"

namespace sk::ref {

// (1 - x)^5 with x clamped to [0, 1]: a cosine above 1 must not give a negative base.
static double schlick_weight(double cos_theta) {
  const double m = 1.0 - saturate(cos_theta);
  const double m2 = m * m;
  return m2 * m2 * m;
}

double schlick(double cos_theta, double F0) {
  const double f0 = saturate(F0);
  return f0 + (1.0 - f0) * schlick_weight(cos_theta);
}

dvec3 schlick(double cos_theta, const dvec3& F0) {
  const double w = schlick_weight(cos_theta);
  const dvec3 f0 = glm::clamp(F0, dvec3(0.0), dvec3(1.0));
  return f0 + (dvec3(1.0) - f0) * w;
}

}  // namespace sk::ref
