// shadekit/oren_nayar.glsl: Oren-Nayar rough diffuse reflection.
// Source: M. Oren and S. K. Nayar, "Generalization of Lambert's Reflectance Model",
// SIGGRAPH 1994, eqs. 30-32 (full model) and section 4.4 (qualitative model), in the lecture's
// form (docs/shading-models.md):
//   I/(M_d rho_d) = max(0, N.L) (C1 + chi + eps),  chi = gamma C2 tan(beta),
//   eps = (1 - |gamma|) C3 tan((alpha + beta)/2),  alpha/beta = max/min(theta_i, theta_r),
//   C1 = 1 - 0.5 r^2/(r^2 + 0.33),  C2 = 0.45 r^2/(r^2 + 0.09) (sin(alpha) [- (2 beta/pi)^3 if gamma < 0]),
//   C3 = 1/8 r^2/(r^2 + 0.09) (4 alpha beta/pi^2)^2.
// Functions (all (N, L, V, roughness); N, L, V unit, roughness r in [0, 1]):
//   sk_oren_nayar              notes form: gamma = (V - N(V.N)).(L - N(L.N)) (unnormalized)
//   sk_oren_nayar_paper        paper form: gamma = cos(delta phi) (normalized projections)
//   sk_oren_nayar_qualitative  max(0,N.L) (A + B max(0, cos dphi) sin(alpha) tan(beta))
//   sk_oren_nayar_fast         retired: the same as sk_oren_nayar (no trigonometric calls in
//                              either), kept as a name for the programs and scenes that select it
// Hard cases (as the reference, tools/reference/oren_nayar.h):
// - N.L <= 0 -> 0. r = 0 -> max(0, N.L) exactly (C2 = C3 = 0, C1 = 1).
// - Angles as atan(|N x X|, N.X): accurate near 0, where acos(1 - e) loses half its digits,
//   and never an acos of a cosine > 1. Viewer below the horizon: theta_r := pi/2 (N.V := 0),
//   continuous across N.V = 0.
// - tan near pi/2: only N.L tan(beta) = sin(beta) N.L/cos(beta) (cos(beta) >= N.L) and
//   N.L tan((a+b)/2) = N.L (sin_i + sin_r)/(N.L + cos_r) appear; both bounded, no tan call.
// - V = N or L = N: beta = 0, the value is N.L C1; the paper form's undefined azimuth is 0.
// - The full model dips below 0 for r > ~0.665 near grazing forward scattering: max(0, .).
// Fast variant: the sines come from |N x X| (sin = length of the cross product, exact identity),
// and the two angles needed by C2 and C3 from Abramowitz-Stegun 4.4.46, acos(c) =
// sqrt(1 - c) P7(c) (|error| <= 2e-8 rad on [0, 1]), with sqrt(1 - c) = sin/sqrt(1 + c)
// (no cancellation at c ~ 1).
#ifndef SK_OREN_NAYAR_GLSL
#define SK_OREN_NAYAR_GLSL

#include "common.glsl"
#include "geometry.glsl"

// acos(c) for c in [0, 1] given s = sin = sqrt(1 - c^2) >= 0, without acos/atan:
// Abramowitz and Stegun 4.4.46, |error| <= 2e-8 rad.
float sk_acos_poly(float c, float s) {
  float p = 1.5707963050 + c * (-0.2145988016 + c * (0.0889789874 + c * (-0.0501743046 +
            c * (0.0308918810 + c * (-0.0170881256 + c * (0.0066700901 + c * -0.0012624911))))));
  return s * inversesqrt(1.0 + c) * p;  // sqrt(1 - c) = s / sqrt(1 + c): no cancellation
}

// max(0, N.L) (C1 + chi + eps) given the geometry (the reference's full_model).
//   ci = N.L > 0, cr = clamp(N.V, 0, 1), si/sr the sines, ti/tr the angles.
//   one_minus_abs_gamma = 1 - |gamma|, passed in because near gamma = -+1 it must come from an
//   identity, not from 1 - |gamma| (see sk_oren_nayar_one_minus_abs_gamma).
float sk_oren_nayar_full(float ci, float cr, float si, float sr, float ti, float tr,
                         float gamma, float one_minus_abs_gamma, float roughness) {
  float alpha = max(ti, tr);
  float beta = min(ti, tr);
  float sin_a = ti > tr ? si : sr;
  float sin_b = ti > tr ? sr : si;
  float nl_tan_beta = sin_b * (ci / max(ci, cr));      // cos(beta) = max(ci, cr) >= ci > 0
  float nl_tan_half = (si + sr) * (ci / (ci + cr));    // denominator >= ci > 0
  float r2 = roughness * roughness;
  float c1 = 1.0 - 0.5 * r2 / (r2 + 0.33);
  float k = r2 / (r2 + 0.09);
  // gamma < 0: sin(alpha) - (2 beta/pi)^3 cancels as both angles near pi/2 (grazing backward
  // scattering), where the sum below nearly cancels too; in float (2 beta/pi)^3 alone is off by
  // ~3 ulp of 1 there. With u = 1 - 2 beta/pi = 2 (pi/2 - beta)/pi, computed from the
  // complement angle (acos(sin beta): accurate as beta -> pi/2), and
  // 1 - sin(alpha) = cos(alpha)^2 / (1 + sin(alpha)):
  //   sin(alpha) - (2 beta/pi)^3 = u (3 - 3u + u^2) - cos(alpha)^2 / (1 + sin(alpha)).
  float c2 = 0.45 * k * sin_a;
  if (gamma < 0.0) {
    float cos_a = min(ci, cr), cos_b = max(ci, cr);         // alpha: the larger angle
    // pi/2 - beta = acos(sin(beta)) directly (2/pi (pi/2 - beta) would lose it to rounding)
    float u = 2.0 / SK_PI * sk_acos_poly(min(sin_b, 1.0), cos_b);
    c2 = 0.45 * k * (u * (3.0 - u * (3.0 - u)) - cos_a * cos_a / (1.0 + sin_a));  // 4 mad, 1 div
  }
  float ab = 4.0 * alpha * beta / (SK_PI * SK_PI);
  float c3 = 0.125 * k * ab * ab;
  float value = ci * c1 + gamma * c2 * nl_tan_beta + one_minus_abs_gamma * c3 * nl_tan_half;
  return max(0.0, value);  // the formula dips below 0 near grazing forward scattering
}

// 1 - |gamma| for gamma = pv.pl, the projections pl = L - N (N.L), pv = V - N (N.V) of unit
// vectors (|pl|^2 = 1 - (N.L)^2). Near gamma = -+1 (L and V on opposite or the same side, both
// grazing) gamma is stationary: input rounding hardly moves it, while its float dot product
// carries ~6e-8 of rounding, and eps multiplies 1 - |gamma| by C3 tan((alpha + beta)/2), ~60 at
// 89 degrees: that alone cost E = 64 in the grazing corner of the error maps. The identity
//   1 - s gamma = (|pl - s pv|^2 + (1 - |pl|^2) + (1 - |pv|^2)) / 2,  s = sign(gamma),
// with 1 - |pl|^2 = (N.L)^2 has an error proportional to |pl - s pv|, as input rounding does.
float sk_oren_nayar_one_minus_abs_gamma(vec3 pl, vec3 pv, float gamma, float cl, float cv) {
  vec3 d = pl - (gamma < 0.0 ? -pv : pv);
  return 0.5 * (dot(d, d) + cl * cl + cv * cv);  // 2 mad, 1 dot
}

// cos(delta phi): dot of the normalized projections; 0 where one vanishes (V = N, L = N),
// and its 1 - |cos(delta phi)| as |nl - s nv|^2 / 2 (unit nl, nv; the reason as above).
float sk_oren_nayar_cos_dphi(vec3 pl, vec3 pv, out float one_minus_abs) {
  vec3 nl = sk_safe_normalize(pl, vec3(0.0)), nv = sk_safe_normalize(pv, vec3(0.0));
  float c = clamp(dot(nv, nl), -1.0, 1.0);
  vec3 d = nl - (c < 0.0 ? -nv : nv);
  // A vanished projection has no azimuth (c := 0), so 1 - |c| = 1, not |nl|^2 / 2.
  bool both = dot(nl, nl) > 0.5 && dot(nv, nv) > 0.5;
  one_minus_abs = both ? min(0.5 * dot(d, d), 1.0) : 1.0;
  return c;
}

// The angles the three forms share: sines from cross products, angles from sk_acos_poly.
// Returns false when N.L <= 0. Outputs as in sk_oren_nayar_full.
bool sk_oren_nayar_angles(sk_geometry g, out float ci, out float cr, out float si, out float sr,
                          out float ti, out float tr) {
  ci = g.nl;
  float cv = g.nv;
  cr = sk_saturate(cv);
  si = length(cross(g.N, g.L));
  // The angles from sk_acos_poly (|error| <= 2e-8 rad), not the driver's atan(si, ci): GLSL
  // leaves atan's precision to the implementation, and llvmpipe's costs the full model up to
  // E = 252 at grazing backward scattering (against 5 with the polynomial; docs/models).
  ti = ci > 0.0 ? sk_acos_poly(min(ci, 1.0), si) : 0.5 * SK_PI;
  // Viewer below the horizon: treated as grazing (theta_r = pi/2, sin = 1).
  sr = cv > 0.0 ? length(cross(g.N, g.V)) : 1.0;
  tr = cv > 0.0 ? sk_acos_poly(min(cv, 1.0), sr) : 0.5 * SK_PI;
  return ci > 0.0;
}

float sk_oren_nayar_g(sk_geometry g, float roughness) {
  float ci, cr, si, sr, ti, tr;
  if (!sk_oren_nayar_angles(g, ci, cr, si, sr, ti, tr)) return 0.0;  // below horizon
  float cv = g.nv;
  vec3 pl = g.L - g.N * ci, pv = g.V - g.N * cv;
  float gamma = clamp(dot(pv, pl), -1.0, 1.0);  // rounding only
  float g1 = min(sk_oren_nayar_one_minus_abs_gamma(pl, pv, gamma, ci, cv), 1.0);
  return sk_oren_nayar_full(ci, cr, si, sr, ti, tr, gamma, g1, roughness);
}

float sk_oren_nayar(vec3 N, vec3 L, vec3 V, float roughness) {
  return sk_oren_nayar_g(sk_make_geometry(N, L, V), roughness);
}

float sk_oren_nayar_paper_g(sk_geometry g, float roughness) {
  float ci, cr, si, sr, ti, tr;
  if (!sk_oren_nayar_angles(g, ci, cr, si, sr, ti, tr)) return 0.0;  // below horizon
  float g1;
  float gamma = sk_oren_nayar_cos_dphi(g.L - g.N * ci, g.V - g.N * g.nv, g1);
  return sk_oren_nayar_full(ci, cr, si, sr, ti, tr, gamma, g1, roughness);
}

float sk_oren_nayar_paper(vec3 N, vec3 L, vec3 V, float roughness) {
  return sk_oren_nayar_paper_g(sk_make_geometry(N, L, V), roughness);
}

float sk_oren_nayar_qualitative_g(sk_geometry g, float roughness) {
  float ci, cr, si, sr, ti, tr;
  if (!sk_oren_nayar_angles(g, ci, cr, si, sr, ti, tr)) return 0.0;  // below horizon
  float unused;
  float cos_dphi = sk_oren_nayar_cos_dphi(g.L - g.N * ci, g.V - g.N * g.nv, unused);
  float r2 = roughness * roughness;
  float a = 1.0 - 0.5 * r2 / (r2 + 0.33);
  float b = 0.45 * r2 / (r2 + 0.09);
  float sin_a = ti > tr ? si : sr;
  float sin_b = ti > tr ? sr : si;
  return ci * a + b * max(0.0, cos_dphi) * sin_a * (sin_b * (ci / max(ci, cr)));
}

float sk_oren_nayar_qualitative(vec3 N, vec3 L, vec3 V, float roughness) {
  return sk_oren_nayar_qualitative_g(sk_make_geometry(N, L, V), roughness);
}

// Notes form without trigonometric calls. Since every form takes its angles from
// sk_acos_poly (the driver's atan was the less accurate, see sk_oren_nayar_angles), this is
// sk_oren_nayar itself, kept under its name for the programs and scenes that select it.
float sk_oren_nayar_fast(vec3 N, vec3 L, vec3 V, float roughness) {
  return sk_oren_nayar(N, L, V, roughness);
}

#endif  // SK_OREN_NAYAR_GLSL
