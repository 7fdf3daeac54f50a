// Ward's anisotropic elliptical Gaussian (Ward, "Measuring and Modeling Anisotropic
// Reflection", SIGGRAPH 1992, eqs. 4-5); the anisotropic form as written by Walter
// ("Notes on the Ward BRDF", 2005, eq. 3).
//
//   isotropic:   max(0,N.L) exp(-tan^2(alpha)/r^2) / (4 pi r^2 sqrt((N.L)(N.V)))
//   anisotropic: max(0,N.L) exp(-((H.X/ax)^2 + (H.Y/ay)^2)/(H.N)^2)
//                            / (4 pi ax ay sqrt((N.L)(N.V)))
//   alpha = angle between N and H, tan^2(alpha) = (1 - (N.H)^2)/(N.H)^2.
//
// The notes put only M_s in front; the package multiplies by M_s rho_s like every model.
//
// Hard cases and the values returned:
// - N.L <= 0 or N.V <= 0 -> 0 (spec). Then L + V != 0 and N.H > 0.
// - r (ax, ay) below kMinRoughness = 1e-3, r = 0 included, is raised to kMinRoughness.
// - max(0,N.L)/sqrt((N.L)(N.V)) = sqrt(N.L)/sqrt(N.V), evaluated as that ratio of square
//   roots: no product of two small cosines underflows and no quotient overflows, so the
//   value is finite for every positive N.L, N.V (it has a true pole as N.V -> 0, which the
//   spec's rule cuts to 0 at N.V = 0).
// - N.H -> 0 (only when both L and V graze): tan^2 -> inf and exp -> 0; where (N.H)^2
//   underflows to 0 the reference returns the limit 0 instead of evaluating inf/0.
#pragma once
#include "reference/common.h"

namespace sk::ref {

double ward(const dvec3& N, const dvec3& L, const dvec3& V, double roughness);

// X, Y: the tangent directions of ax, ay (normalized here; expected orthogonal to N and to
// each other -- used as given, not orthogonalized). ax = ay = r equals ward(r) for an
// orthonormal (X, Y, N).
double ward_anisotropic(const dvec3& N, const dvec3& L, const dvec3& V, const dvec3& X,
                        const dvec3& Y, double ax, double ay);

}  // namespace sk::ref
