#include "reference/fresnel.h"

#include <cmath>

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

// The textbook form through Snell's law (sin_t = sin_i / eta), on purpose not the GLSL's
// g = sqrt(eta^2 - 1 + c^2) form: the two agree only if the algebra between them is right.
double fresnel_dielectric(double cos_theta, double eta) {
  if (!(eta > 0.0)) return 1.0;
  double ci = cos_theta < -1.0 ? -1.0 : cos_theta > 1.0 ? 1.0 : cos_theta;
  double e = eta;
  if (ci < 0.0) {
    e = 1.0 / e;
    ci = -ci;
  }
  // cos_t = g / e with g^2 = e^2 - sin^2(theta_i): not 1 - sin^2(theta_t), which cancels at
  // grazing incidence for e ~ 1 (c = 1e-7: 1 - c^2 keeps 2 of its 16 digits there). Written
  // (e - 1)(e + 1) + c^2 for e >= 1 (a sum of non-negative terms) and e^2 - (1 - c)(1 + c)
  // for e < 1 (exact at normal incidence, where e^2 may be far below double's epsilon).
  const double g2 = e >= 1.0 ? (e - 1.0) * (e + 1.0) + ci * ci : e * e - (1.0 - ci) * (1.0 + ci);
  if (g2 <= 0.0) return 1.0;  // total internal reflection
  const double ct = std::sqrt(g2) / e;
  const double r_perp = (ci - e * ct) / (ci + e * ct);  // s-polarized
  const double r_parl = (e * ci - ct) / (e * ci + ct);  // p-polarized
  return 0.5 * (r_perp * r_perp + r_parl * r_parl);
}

double fresnel_dielectric_f0(double cos_theta, double F0) {
  const double s = std::sqrt(saturate(F0));
  if (s >= 1.0) return 1.0;
  return fresnel_dielectric(cos_theta, (1.0 + s) / (1.0 - s));
}

}  // namespace sk::ref
