// Cook-Torrance specular (Cook and Torrance, "A Reflectance Model for Computer Graphics",
// 1982), in the lecture notes' form:
//
//   I/(M_s rho_s) = max(0, N.L) F G R / ((N.V)(N.L))
//   F = fresnel(H.V) (Schlick, F0)
//   G = min(1, 2 (N.H)(N.V)/(H.V), 2 (N.H)(N.L)/(H.V))
//   R = exp(-(tan(alpha)/r)^2) / (r^2 (N.H)^4),  alpha = angle between N and H
//
// R is Beckmann's distribution WITHOUT its 1/pi (the notes' form, kept): this R is pi
// times the usual D. The notes put only rho_s in front; the package multiplies by M_s rho_s.
//
// Hard cases and the values returned:
// - N.L <= 0 or N.V <= 0 -> 0 (spec). For N.L > 0, max(0,N.L)/(N.L) = 1 cancels exactly.
// - G/(N.V) is evaluated by cases, never as 0/0 or x/0:
//     G = 2(N.H)(N.V)/(H.V) -> G/(N.V) = 2(N.H)/(H.V)            (N.V cancels)
//     G = 2(N.H)(N.L)/(H.V) -> 2(N.H)/(H.V) * (N.L/N.V), N.L < N.V here (ratio < 1)
//     G = 1                 -> 1/(N.V), N.V >= (H.V)/(2 N.H) here
//   so G/(N.V) <= 2(N.H)/(H.V) stays finite as N.V -> 0 with L fixed (limit 2(N.H)/(H.V)).
//   Both N.L and N.V -> 0 with L -> -V is a true pole (H.V -> 0): H.V and N.V are floored
//   at kMinDenominator (only reachable for cosines < ~1e-150) to keep the value finite.
// - r below kMinRoughness = 1e-3 (r = 0 included) is raised to it; r = 1 is ordinary.
// - N.H -> 0: exp(-tan^2/r^2) decays faster than (N.H)^-4 grows; where the exponential
//   underflows to 0 the reference returns 0 (avoids 0/0 when (N.H)^4 underflows too).
// - F0 clamped to [0, 1]; F0 = 0 gives F = (1 - H.V)^5, F0 = 1 gives F = 1.
#pragma once
#include "reference/common.h"

namespace sk::ref {

double cook_torrance(const dvec3& N, const dvec3& L, const dvec3& V, double roughness,
                     double F0);

// G/(N.V) of the header, for N.L > 0, N.V > 0; exposed for the tests.
double cook_torrance_g_over_nv(double cos_h, double cos_l, double cos_v, double h_dot_v);

}  // namespace sk::ref
