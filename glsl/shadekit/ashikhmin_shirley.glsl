// shadekit/ashikhmin_shirley.glsl: the Ashikhmin-Shirley anisotropic Phong BRDF.
// Source: M. Ashikhmin and P. Shirley, "An Anisotropic Phong BRDF Model", Journal of Graphics
// Tools 5(2), 2000, eqs. 4 (specular) and 5 (diffuse), in the lecture's form:
//   I_d/(M_d rho_d) = 28/(23 pi) (1 - F0) (1 - (1 - N.L/2)^5) (1 - (1 - N.V/2)^5)
//   I_s/(M_s rho_s) = sqrt((nu+1)(nv+1)) / (8 pi (H.L) max(N.L, N.V)) (N.H)^E F(H.L)
//   E = (nu (H.t1)^2 + nv (H.t2)^2) / (1 - (H.N)^2),  F = Schlick with F0.
// The lecture writes (1 - M_s) and F0 = M_s: a white specular light (M_s = 1) makes the
// coupled diffuse term 0. Functions:
//   sk_ashikhmin_shirley_diffuse(N, L, V, F0)
//   sk_ashikhmin_shirley_specular(N, L, V, nu, nv, F0)       frame sk_tangent_frame(N)
//   sk_ashikhmin_shirley_specular_frame(N, L, V, t1, t2, nu, nv, F0)   caller's frame
// N, L, V unit; (t1, t2, N) orthonormal; nu, nv in [0, 10000]; F0 in [0, 1].
// Hard cases (as the reference, tools/reference/ashikhmin_shirley.h):
// - Diffuse: N.L, N.V clamped to [0, 1] (a negative cosine would make the factor negative);
//   1 - (1 - c/2)^5 is evaluated as (c/2)(1 + m + m^2 + m^3 + m^4), m = 1 - c/2: no
//   cancellation at grazing c. F0 clamped; F0 = 1 -> 0.
// - Specular: N.L <= 0 or N.V <= 0 -> 0 (then L + V != 0, H is defined).
// - E at H = N is 0/0: E = (nu a^2 + nv b^2)/(a^2 + b^2), a = H.t1, b = H.t2 (no cancellation
//   in 1 - (H.N)^2); E lies in [min(nu,nv), max(nu,nv)] and (N.H)^E := 1 where a^2 + b^2 = 0.
//   (N.H)^E = exp2(E log2(1 - d)) with d = 1 - N.H = (a^2 + b^2)/(1 + N.H): E up to 10000
//   would amplify the rounding of N.H.
// - nu, nv < 0 raised to 0 (sqrt). The pole (H.L) max(N.L, N.V) -> 0 (both grazing) is
//   floored at SK_MIN_DENOMINATOR (common.glsl) so the value stays finite.
#ifndef SK_ASHIKHMIN_SHIRLEY_GLSL
#define SK_ASHIKHMIN_SHIRLEY_GLSL

#include "common.glsl"
#include "fresnel.glsl"
#include "geometry.glsl"

// 1 - (1 - c/2)^5 for c clamped to [0, 1], factored: (1 - m)(1 + m + m^2 + m^3 + m^4).
float sk_as_diffuse_falloff(float c) {
  float h = 0.5 * sk_saturate(c);
  float m = 1.0 - h;
  return h * (1.0 + m * (1.0 + m * (1.0 + m * (1.0 + m))));
}

float sk_ashikhmin_shirley_diffuse_g(sk_geometry g, float F0) {
  return 28.0 / (23.0 * SK_PI) * (1.0 - sk_saturate(F0)) * sk_as_diffuse_falloff(g.nl) *
         sk_as_diffuse_falloff(g.nv);
}

float sk_ashikhmin_shirley_diffuse(vec3 N, vec3 L, vec3 V, float F0) {
  return sk_ashikhmin_shirley_diffuse_g(sk_make_geometry(N, L, V), F0);
}

// On the shared geometry, with the caller's frame (t1, t2, N).
float sk_ashikhmin_shirley_specular_frame_g(sk_geometry g, vec3 t1, vec3 t2, float nu, float nv,
                                            float F0) {
  float cos_l = g.nl;
  float cos_v = g.nv;
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;  // light or viewer below the horizon
  vec3 H = sk_half_normalize(g.h);                   // h != 0 here, maybe tiny
  float cos_h = min(dot(g.N, H), 1.0);                // rounding above 1 cut
  // H.L = H.V = |L + V|/2 for unit L, V: the same number for both, so the value is
  // reciprocal in float too (dot(H, L) and dot(H, V) differ by (|L|^2 - |V|^2)/(2|L + V|)).
  float h_dot_l = 0.5 * g.h_len;
  float eu = max(nu, 0.0);
  float ev = max(nv, 0.0);
  float a = dot(H, t1);
  float b = dot(H, t2);
  float tangential = a * a + b * b;                   // 1 - (N.H)^2 without cancellation
  float norm = sqrt((eu + 1.0) * (ev + 1.0)) / (8.0 * SK_PI);
  float denom = max(h_dot_l * max(cos_l, cos_v), SK_MIN_DENOMINATOR);  // pole at the horizon
  float k = norm * SK_FRESNEL_FN(h_dot_l, F0) / denom;
  if (!(tangential > 0.0)) return k;                  // limit of (N.H)^E at H = N: 1
  float E = (eu * a * a + ev * b * b) / tangential;
  // k (N.H)^E in one exp2: (N.H)^E alone flushes to 0 (E up to 1e4) where the value is still
  // a normal float; 1 - N.H = tangential / (1 + N.H) without cancellation.
  return sk_scaled_pow_x_1m(k, cos_h, tangential / (1.0 + max(cos_h, 0.0)), E);
}

float sk_ashikhmin_shirley_specular_frame(vec3 N, vec3 L, vec3 V, vec3 t1, vec3 t2, float nu,
                                          float nv, float F0) {
  return sk_ashikhmin_shirley_specular_frame_g(sk_make_geometry(N, L, V), t1, t2, nu, nv, F0);
}

float sk_ashikhmin_shirley_specular_g(sk_geometry g, float nu, float nv, float F0) {
  vec3 t1, t2;
  sk_tangent_frame(g.N, t1, t2);
  return sk_ashikhmin_shirley_specular_frame_g(g, t1, t2, nu, nv, F0);
}

float sk_ashikhmin_shirley_specular(vec3 N, vec3 L, vec3 V, float nu, float nv, float F0) {
  return sk_ashikhmin_shirley_specular_g(sk_make_geometry(N, L, V), nu, nv, F0);
}

#endif  // SK_ASHIKHMIN_SHIRLEY_GLSL
