// shadekit/phong.glsl: Phong's specular term (B. T. Phong, "Illumination for Computer Generated
// Pictures", CACM 1975; the lecture's I = M_s rho_s max(0, R.V)^s).
//   sk_phong(N, L, V, shininess) = max(0, R.V)^s,  R = reflect(-L, N) = 2 (N.L) N - L,
//   0 when N.L <= 0. N, L, V unit; shininess s in [0, 10000]. The caller multiplies by M_s rho_s.
// Hard cases (as the reference, tools/reference/lambert_phong.h):
// - N.L <= 0 -> 0 (light below the horizon); R.V <= 0 -> 0, also at s = 0 (pow(0, 0) := 0,
//   the lobe rule of sk_clamped_pow); R.V a hair above 1 -> 1; s < 0 is raised to 0.
// - Large s: x^s amplifies an absolute error e of x = R.V into a relative error s e / x. The
//   lobe is evaluated from d = 1 - R.V = |R - V|^2 / 2 (no cancellation near the peak, and
//   insensitive to the float rounding of the input lengths) with x^s = exp2(s log2(1 - d)).
#ifndef SK_PHONG_GLSL
#define SK_PHONG_GLSL

#include "common.glsl"
#include "geometry.glsl"

// k max(0, R.V)^s for k >= 0 (the lobe of sk_phong scaled, in one exp2: sk_scaled_pow_x_1m).
// The gates are selects, not early returns (here and in sk_phong_g): every lane computes the
// lobe, which is finite for any x and d (sk_log2_x_1m floors both), and the select drops it. Same
// values; on the GPU the branch-free form is the faster: sk_phong 0.0375 -> 0.0305 ns/eval,
// sk_phong_normalized 0.0510 -> 0.0469 (NVIDIA H200, driver 580.178.04, `shadekit bench models
// --backend egl --device 0 --size 1024 --frames 20 --warmup 10 --evals 64`, two runs each within
// 0.0001), llvmpipe 14.5 -> 14.4 and 16.8 -> 16.7 Ir/eval. (Blinn-Phong measured the other way,
// 0.042 -> 0.059 ns/eval with selects, and keeps its returns.)
float sk_phong_scaled(vec3 N, vec3 L, vec3 V, float shininess, float k) {
  float nl = dot(N, L);
  vec3 R = 2.0 * nl * N - L;     // reflect(-L, N)
  float x = dot(R, V);
  vec3 e = R - V;
  float d = 0.5 * dot(e, e);     // 1 - R.V for unit R, V, computed without cancellation
  float v = sk_scaled_pow_x_1m(k, x, d, max(shininess, 0.0));  // from d near the peak, else x
  return nl > 0.0 && x > 0.0 ? v : 0.0;  // light below the horizon; outside the lobe (also s = 0)
}

// The same with k = 1, where the lobe cannot flush to 0 before the value does: a plain exp2.
// Written out rather than through sk_phong_scaled or a shared lobe helper: measured on llvmpipe,
// the helper (bool with out x, d) costs 0.3-1.8 Ir/eval more (14.8-16.3 against 14.5).
float sk_phong_g(sk_geometry g, float shininess) {
  vec3 R = 2.0 * g.nl * g.N - g.L;  // reflect(-L, N)
  float x = dot(R, g.V);
  vec3 e = R - g.V;                 // 1 - R.V = |R - V|^2 / 2 below, without cancellation
  float v = exp2(max(shininess, 0.0) * sk_log2_x_1m(x, 0.5 * dot(e, e)));
  return g.nl > 0.0 && x > 0.0 ? v : 0.0;
}

float sk_phong(vec3 N, vec3 L, vec3 V, float shininess) {
  return sk_phong_g(sk_make_geometry(N, L, V), shininess);
}

// Energy-normalized Phong (Lafortune and Willems 1994, "Using the modified Phong reflectance
// model for physically based rendering", eq. 4): f_r = (s + 2)/(2 pi) max(0, R.V)^s.
// Returns f_r (N.L), the convention of the physically based models: the value times the
// light's irradiance is the reflected radiance. Unlike sk_phong (the lecture's lobe, no
// cosine, no normalization) its directional albedo is at most 1, and exactly 1 at V = N, where
// the whole lobe lies above the horizon (docs/models/phong.md, "Energy").
float sk_phong_normalized(vec3 N, vec3 L, vec3 V, float shininess) {
  float nl = dot(N, L);
  if (!(nl > 0.0)) return 0.0;                     // light below the horizon
  float s = max(shininess, 0.0);
  // k x^s as one exp2: the product would flush x^s to 0 where the value is a normal float
  return sk_phong_scaled(N, L, V, s, (s + 2.0) / (2.0 * SK_PI) * nl);  // 1 add, 1 div, 1 mul
}

#endif  // SK_PHONG_GLSL
