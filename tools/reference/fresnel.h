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

}  // namespace sk::ref
