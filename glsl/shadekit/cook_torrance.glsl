// shadekit/cook_torrance.glsl: the Cook-Torrance specular term.
// Source: R. L. Cook and K. E. Torrance, "A Reflectance Model for Computer Graphics",
// SIGGRAPH 1981 / ACM TOG 1982 (eqs. for G and the Beckmann D), in the lecture's form:
//   I/(M_s rho_s) = max(0, N.L) F G R / ((N.V)(N.L))
//   F = fresnel(H.V) (Schlick, F0),  G = min(1, 2(N.H)(N.V)/(H.V), 2(N.H)(N.L)/(H.V)),
//   R = exp(-(tan(alpha)/r)^2) / (r^2 (N.H)^4),  alpha = angle between N and H.
// As in the lecture R has NO 1/pi: it is pi times the usual Beckmann D (documented in
// docs/models/cook_torrance.md). The lecture puts only rho_s in front; the package multiplies
// by M_s rho_s.
//   sk_cook_torrance(N, L, V, roughness, F0): N, L, V unit; r in [0, 1]; F0 in [0, 1].
// Hard cases (as the reference, tools/reference/cook_torrance.h):
// - N.L <= 0 or N.V <= 0 -> 0; for N.L > 0, max(0,N.L)/(N.L) = 1 cancels exactly.
// - G/(N.V) = min(1, 2(N.H) min(N.V, N.L)/(H.V)) / (N.V), past the gates N.L > 0, N.V > 0 and
//   |h| > 0 (so H.V > 0); the lanes that fail a gate are dropped by the final select.
// - r below SK_MIN_ROUGHNESS = 1e-3 (r = 0 included) is raised to it.
// - tan^2 = |N x H|^2/(N.H)^2 (relative accuracy near H = N, where 1/r^2 = 1e6 amplifies
//   errors); N.H -> 0 or exp underflowing to 0 -> the limit 0 (no 0/0 with (N.H)^4 = 0).
// - F0 clamped to [0, 1].
#ifndef SK_COOK_TORRANCE_GLSL
#define SK_COOK_TORRANCE_GLSL

#include "common.glsl"
#include "fresnel.glsl"
#include "geometry.glsl"

// G/(N.V) for N.L > 0, N.V > 0, H.V > 0 (the reference's cook_torrance_g_over_nv): the two
// masking terms share 2 (N.H)/(H.V), so
//   G/(N.V) = min(1, 2 (N.H) min(N.V, N.L) / (H.V)) / (N.V)          // 2 div, 2 min, 2 mul
// Written by cases before (G = g_v with N.V cancelling exactly, G = g_l, G = 1): the same
// tests pass with the same E either way (the guard ledger, docs/bench/guards), and the cases
// cost 26.5 against 23.2 Ir/eval on llvmpipe and 0.0956 against 0.081 ns/eval on an NVIDIA H100.
float sk_cook_torrance_g_over_nv(float cos_h, float cos_l, float cos_v, float h_dot_v) {
  return min(1.0, 2.0 * cos_h * min(cos_v, cos_l) / h_dot_v) / cos_v;
}

float sk_cook_torrance_g(sk_geometry g, float roughness, float F0) {
  float cos_l = g.nl;
  float cos_v = g.nv;
  // h = L + V of the unit vectors, not normalized: H = h / |h| enters only through ratios
  float len = g.h_len;
  float hn = g.hn;                                    // = N.L + N.V > 0 past the gates
  float hn2 = hn * hn;
  float c = min(hn / len, 1.0);                       // N.H
  float h_dot_v = 0.5 * len;                          // = H.V = H.L, symmetric in L and V
  float r = max(roughness, SK_MIN_ROUGHNESS);         // r = 0 is a Dirac delta
  float r2 = r * r;
  float c2 = c * c;
  vec3 t = cross(g.N, g.h);
  float e = -(dot(t, t) / hn2) / r2;                  // -tan^2/r^2, tan^2 = |N x h|^2 / (N.h)^2
  float k = SK_FRESNEL_FN(h_dot_v, F0) * sk_cook_torrance_g_over_nv(c, cos_l, cos_v, h_dot_v);
  // R = exp(e) / (r^2 (N.H)^4) as one scaled exp (common.glsl): exp(e) alone flushes to 0
  // (r ~ 0.01, off the peak) where the value may still be a normal float.
  //   before: e > -87 ? k exp(e) / (r^2 c^4) : exp2(e / ln 2 + log2(k) - log2(r^2) - 2 log2(c^2))
  float v = sk_scaled_exp(e, k / (r2 * c2 * c2));  // 1 exp, 1 div
  // The gates as one select, not early returns: the lanes that fail them computed garbage (0/0
  // where hn2 = 0) that the select drops. Same values; NVIDIA H100: 0.1029 -> 0.0956 ns/eval
  // (-7 %), llvmpipe: 26.2 -> 26.5 Ir/eval (+1 %; the N.L, N.V gates as returns: 26.4).
  return cos_l > 0.0 && cos_v > 0.0 && hn2 > 0.0 ? v : 0.0;  // below a horizon; |h| ~ 0 (L = -V,
                                                             // grazing): R's limit 0
}

float sk_cook_torrance(vec3 N, vec3 L, vec3 V, float roughness, float F0) {
  return sk_cook_torrance_g(sk_make_geometry(N, L, V), roughness, F0);
}

// Cook-Torrance in Walter et al. 2007's form ("Microfacet Models for Refraction through Rough
// Surfaces", eq. 20 with the Beckmann D of eq. 25): f_r = D F G / (4 (N.L)(N.V)), D with its 1/pi,
// returning f_r (N.L) = D F G / (4 N.V). The lecture's R is pi D and its denominator (N.V)(N.L)
// where Walter has 4 (N.L)(N.V), so this is the lecture's value over 4 pi exactly:
//   slow form: D = exp(-tan^2/r^2) / (pi r^2 (N.H)^4), then D F G / (4 N.V)
// With the V-cavity G kept (a physically valid masking function) and F <= 1, the albedo is at
// most 1 (furnace test, docs/models/cook_torrance.md "Energy").
float sk_cook_torrance_walter(vec3 N, vec3 L, vec3 V, float roughness, float F0) {
  return sk_cook_torrance(N, L, V, roughness, F0) * (0.25 / SK_PI);  // 1 mul
}

#endif  // SK_COOK_TORRANCE_GLSL
