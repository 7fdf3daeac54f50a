// Oren-Nayar rough diffuse reflection (Oren and Nayar, SIGGRAPH 1994, eqs. 30-32 and the
// qualitative model of their section 4.4), in the lecture notes' form.
//
//   I/(M rho) = max(0, N.L) (C1 + chi + eps)
//   chi = gamma C2 tan(beta),  eps = (1 - |gamma|) C3 tan((alpha + beta) / 2)
//   alpha = max(theta_i, theta_r),  beta = min(theta_i, theta_r)
//   C1 = 1 - 0.5 r^2/(r^2 + 0.33)
//   C2 = 0.45 r^2/(r^2 + 0.09) sin(alpha)                       gamma >= 0
//        0.45 r^2/(r^2 + 0.09) (sin(alpha) - (2 beta/pi)^3)     gamma <  0
//   C3 = 1/8 r^2/(r^2 + 0.09) (4 alpha beta / pi^2)^2
//
// Domain rules and hard cases shared by the three forms:
// - N.L <= 0 -> 0 (clamp as in Lambert). Nothing else gates the result.
// - r = 0: C1 = 1, C2 = C3 = 0 and the result is max(0, N.L) exactly (Lambert).
// - The angles are acos(N.L), acos(N.V), evaluated as atan2(|N x X|, N.X) (the same angle,
//   accurate near 0 where acos(1 - e) loses half its digits; no acos of a cosine > 1).
// - Viewer below the horizon (N.V < 0): theta_r is clamped to pi/2 (N.V to 0), as if the
//   viewer were grazing, so the value is continuous across N.V = 0; gamma still uses the
//   projection of V as written. L = -V thus gives a finite value.
// - tan near pi/2: only the products max(0,N.L) tan(beta) and max(0,N.L) tan((a+b)/2)
//   appear. Since beta <= theta_i, cos(beta) >= N.L, and
//     N.L tan(beta)        = sin(beta) (N.L / cos(beta))                 in [0, 1]
//     N.L tan((a + b) / 2) = N.L (sin_i + sin_r) / (N.L + cos_r)         in [0, 2]
//   (tan((a+b)/2) = (sin a + sin b)/(cos a + cos b)): computed in these bounded forms, with
//   no tan and no division by a vanishing cosine. Their limits as both angles -> pi/2
//   depend on the path (e.g. L = V -> horizon: both -> 1), so the result at the horizon is
//   discontinuous by nature; at N.L = 0 exactly the clamp gives 0.
// - V = N or L = N: beta = 0, so chi = eps = 0 whatever gamma is: the value is N.L C1.
// - The full model can go negative: for r > ~0.665 with both angles near pi/2 and gamma < 0
//   (forward scattering) C1 + chi tends to C1 - (6/pi) 0.45 r^2/(r^2+0.09) < 0. The spec
//   requires non-negative results, so the full forms return max(0, ...) of the product.
#pragma once
#include "reference/common.h"

namespace sk::ref {

// Default ("notes form"): gamma = (V - N(V.N)) . (L - N(L.N)), the unnormalized projections
// (= sin theta_i sin theta_r cos dphi). Continuous at V = N and L = N (gamma -> 0).
double oren_nayar(const dvec3& N, const dvec3& L, const dvec3& V, double roughness);

// "Paper form": gamma = cos dphi, the dot product of the normalized projections. At V = N
// or L = N the azimuth is undefined: gamma := 0 there (the term it multiplies is 0 anyway,
// beta = 0, so the value equals the limit N.L C1).
double oren_nayar_paper(const dvec3& N, const dvec3& L, const dvec3& V, double roughness);

// "Qualitative" model: max(0, N.L) (A + B max(0, cos dphi) sin(alpha) tan(beta)),
// A = 1 - 0.5 r^2/(r^2 + 0.33), B = 0.45 r^2/(r^2 + 0.09); cos dphi as in the paper form.
// Non-negative by construction; same angle and tan handling as above.
double oren_nayar_qualitative(const dvec3& N, const dvec3& L, const dvec3& V, double roughness);

}  // namespace sk::ref
