// Ashikhmin-Shirley anisotropic Phong BRDF (Ashikhmin and Shirley, "An Anisotropic Phong
// BRDF Model", JGT 2000, eqs. 4-5), in the lecture notes' form.
//
//   I_d/(M_d rho_d) = 28/(23 pi) (1 - F0) (1 - (1 - N.L/2)^5) (1 - (1 - N.V/2)^5)
//   I_s/(M_s rho_s) = sqrt((nu+1)(nv+1)) / (8 pi (H.L) max(N.L, N.V)) (N.H)^E F(H.L)
//   E = (nu (H.t1)^2 + nv (H.t2)^2) / (1 - (H.N)^2),  F = Schlick with F0
//
// The notes write (1 - M_s) and F0 = M_s; the library takes F0 (a scalar), the programs
// pass M_s. With F0 = 1 (a white specular light in the notes) the diffuse term is 0.
#pragma once
#include "reference/common.h"

namespace sk::ref {

// Diffuse term. Hard cases: N.L and N.V are clamped to [0, 1] (clamp as in Lambert: a
// negative cosine would make 1 - (1 - c/2)^5 negative), so back-facing L or V -> 0 and
// grazing -> 0 continuously; F0 is clamped to [0, 1]; F0 = 1 -> 0.
double ashikhmin_shirley_diffuse(const dvec3& N, const dvec3& L, const dvec3& V, double F0);

// Specular term with a caller-supplied tangent frame (t1, t2); (t1, t2, N) should be
// orthonormal (tangent_frame() builds one); t1, t2 are normalized, not orthogonalized.
// Hard cases and the values returned:
// - N.L <= 0 or N.V <= 0 -> 0 (spec). Then L + V != 0, so H is always defined.
// - E at H = N is 0/0; E is evaluated as (nu a^2 + nv b^2)/(a^2 + b^2), a = H.t1,
//   b = H.t2 (a^2 + b^2 = 1 - (H.N)^2 for an orthonormal frame, without the cancellation
//   of 1 - (H.N)^2 near H = N). E then lies in [min(nu,nv), max(nu,nv)], so the limit of
//   (N.H)^E at H = N is 1: where a^2 + b^2 = 0 the reference returns (N.H)^E := 1.
// - nu, nv in [0, 10000]; negative values are raised to 0. nu = nv = 0: E = 0, lobe 1.
// - (H.L) max(N.L, N.V) -> 0 only when both cosines -> 0 (H.L >= max(N.L, N.V)/2): a true
//   pole at the horizon; the denominator is floored at kMinDenominator (only reachable
//   for cosines < ~1e-150) to keep the value finite.
// - F0 clamped to [0, 1]; F uses H.L in (0, 1].
double ashikhmin_shirley_specular(const dvec3& N, const dvec3& L, const dvec3& V,
                                  const dvec3& t1, const dvec3& t2, double nu, double nv,
                                  double F0);

// The same with the frame tangent_frame(N) (the lecture's t1 = normalize(N x (1,0,0)),
// made continuous at N = +-x; see common.h).
double ashikhmin_shirley_specular(const dvec3& N, const dvec3& L, const dvec3& V, double nu,
                                  double nv, double F0);

}  // namespace sk::ref
