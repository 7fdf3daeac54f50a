// Schlick's approximation of the Fresnel reflectance (Schlick 1994, eq. 24):
//   F(x) = F0 + (1 - F0) (1 - x)^5,  x the cosine of the incidence angle.
#pragma once
#include "reference/common.h"

namespace sk::ref {

// Hard cases:
// - x slightly above 1 (a rounded dot product): x is clamped to [0, 1], so the base
//   1 - x is never negative; x >= 1 gives exactly F0.
// - x <= 0 (grazing or behind): clamped to 0, F = 1.
// - F0 outside [0, 1] is clamped to [0, 1] (outside the domain; keeps F in [F0, 1]).
// - F0 = 0: (1 - x)^5; F0 = 1: 1 everywhere.
double schlick(double cos_theta, double F0);

// The same per channel, F0 a colour (the notes bind F0 = M_s).
dvec3 schlick(double cos_theta, const dvec3& F0);

// The exact unpolarized reflectance of a smooth dielectric interface (Fresnel's equations;
// Cook and Torrance 1982, eq. 11):
//   g = sqrt(eta^2 - 1 + c^2),  r_s = (c - g)/(c + g),  r_p = (eta^2 c - g)/(eta^2 c + g),
//   F = (r_s^2 + r_p^2) / 2
// eta = n_t / n_i. Hard cases:
// - c < 0: light from the far side, eta -> 1/eta and c -> -c;
// - g^2 <= 0: total internal reflection, F = 1;
// - c = 0 (grazing) with g > 0: F = 1 exactly; eta = 1: F = 0 except at c = 0;
// - c outside [-1, 1] is clamped; eta <= 0 (no such medium) gives 1.
double fresnel_dielectric(double cos_theta, double eta);

// eta from a normal-incidence reflectance: (1 + sqrt(F0)) / (1 - sqrt(F0)); F0 >= 1 gives 1.
double fresnel_dielectric_f0(double cos_theta, double F0);

}  // namespace sk::ref
