// Shared pieces of the reference shading models: constants, guarded math, vectors, frames.
//
// Conventions (docs/shading-models.md): N surface normal, L towards the light, V towards
// the viewer, H = normalize(L + V). Every model function normalizes N, L, V (and any
// tangent) itself with normalize_or_zero(), so callers may pass unnormalized vectors; a
// zero vector stays zero, which makes every cosine 0 and every model return 0.
#pragma once
#include <glm/glm.hpp>

namespace sk::ref {

using glm::dvec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInvPi = 1.0 / kPi;

// Smallest roughness Ward and Cook-Torrance use; r (or ax, ay) below it is raised to it.
// At r = 0 both models are a Dirac delta (exp(-tan^2/r^2)/r^2); 1e-3 keeps the peak
// 1/(4 pi r^2) ~ 8e4 and the exponent tan^2/r^2 well inside float range, so the GLSL side
// mirrors this constant exactly (SK_MIN_ROUGHNESS = 1e-3).
inline constexpr double kMinRoughness = 1e-3;

// Floor of the few denominators that have a true pole at the horizon (Ashikhmin-Shirley
// (H.L) max(N.L, N.V); Cook-Torrance N.V and H.V). It only engages when those cosines are
// below ~1e-150, far below any float (float subnormals stop at 1.4e-45): there the exact
// value is +inf and the reference returns the finite value at the floor instead.
inline constexpr double kMinDenominator = 1e-300;

// Tangent frame blend (see tangent_frame()): the lecture's frame is kept exactly while
// |N.x| <= kFrameBlendStart.
inline constexpr double kFrameBlendStart = 0.9;

// max(0, x): "clamp as in Lambert".
inline double clamp_cos(double x) { return x > 0.0 ? x : 0.0; }

// Clamps to [0, 1]: the domain of F0 and of cosines fed to Schlick.
inline double saturate(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

// acos of a rounded dot product: a cosine slightly outside [-1, 1] would give NaN.
double safe_acos(double x);

// sqrt of a value that should be >= 0 but rounded slightly below (1 - c^2 at c ~ 1).
double safe_sqrt(double x);

// sin from cos for an angle in [0, pi]: sqrt(1 - c^2), guarded.
inline double sin_from_cos(double c) { return safe_sqrt(1.0 - c * c); }

// GLSL smoothstep: 0 below e0, 1 above e1, 3t^2 - 2t^3 in between.
double smoothstep(double e0, double e1, double x);

// v / |v|, computed after scaling by the largest component so that tiny (subnormal) or
// huge vectors normalize without underflow/overflow; the zero vector returns zero (GLSL's
// normalize would give NaN there).
dvec3 normalize_or_zero(const dvec3& v);

// H = normalize(L + V) for unit L, V; zero at L = -V where the half vector is undefined
// (every model documents what that means for it).
dvec3 half_vector(const dvec3& L, const dvec3& V);

// reflect(-L, N) = 2 (N.L) N - L: L mirrored about N (GLSL reflect convention).
dvec3 reflect_about(const dvec3& L, const dvec3& N);

// An orthonormal tangent frame (t1, t2) with t1 x t2 = N.
struct Frame {
  dvec3 t1;
  dvec3 t2;
};

// The lecture's frame t1 = normalize(N x (1,0,0)), t2 = N x t1, made continuous at N = +-x.
//
//   w  = smoothstep(kFrameBlendStart, 1, |N.x|)
//   a  = (1 - w, w, 0)                      // the fixed axis, blended from x to y
//   t1 = normalize(N x a),  t2 = N x t1
//
// - |N.x| <= 0.9: w = 0, a = x exactly: the lecture's frame, bit for bit.
// - Near N = +-x (|N.x| -> 1): a -> y and N x y is far from 0 there, so the frame is
//   continuous (C1: smoothstep is C1) through N = +-x; at N = +-x itself t1 = N x y = +-z
//   and t2 = N x t1 = -y.
// - Any tangent field on the sphere vanishes somewhere (hairy ball). This one vanishes
//   where N is parallel to a(N): exactly at N* = +-(0.934559, 0.355809, 0), 20.84 deg from
//   +-x in the xy plane, inside the blend band (the lecture's own zeros at +-x had to move
//   somewhere inside |N.x| > 0.9). At that one point (|N x a|^2 < 1e-24) the frame falls
//   back to t1 = normalize(N x (0,0,1)); the frame is discontinuous only there.
//
// Float friendly: one smoothstep, one mix, one cross, one normalize, one branch.
Frame tangent_frame(const dvec3& N);

// Frame from a caller-supplied tangent: t1 = Gram-Schmidt of `tangent` against N,
// t2 = N x t1. Falls back to tangent_frame(N) when the tangent is (nearly) parallel to N
// or zero (|tangent - N (N.tangent)|^2 < 1e-24 after normalizing the tangent).
Frame tangent_frame(const dvec3& N, const dvec3& tangent);

}  // namespace sk::ref
