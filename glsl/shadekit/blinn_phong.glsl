// shadekit/blinn_phong.glsl: Blinn's specular term (J. F. Blinn, "Models of Light Reflection
// for Computer Synthesized Pictures", SIGGRAPH 1977; the lecture's I = M_s rho_s max(0, N.H)^s,
// the term OpenGL's fixed pipeline evaluates per vertex).
//   sk_blinn_phong(N, L, V, shininess) = max(0, N.H)^s,  H = normalize(L + V),  0 when N.L <= 0.
// N, L, V unit; shininess s in [0, 10000]. The caller multiplies by M_s rho_s.
// Hard cases (as the reference, tools/reference/lambert_phong.h):
// - N.L <= 0 -> 0; L = -V: H undefined (L + V = 0) -> no highlight, 0; N.H <= 0 -> 0, also at
//   s = 0 (pow(0, 0) := 0); N.H a hair above 1 -> 1; s < 0 is raised to 0.
// - Large s amplifies the rounding of N.H by s: the lobe uses d = 1 - N.H = |H - N|^2 / 2
//   (no cancellation near the peak) and x^s = exp2(s log2(1 - d)) (common.glsl).
#ifndef SK_BLINN_PHONG_GLSL
#define SK_BLINN_PHONG_GLSL

#include "common.glsl"
#include "geometry.glsl"

float sk_blinn_phong_g(sk_geometry g, float shininess) {
  if (!(g.nl > 0.0)) return 0.0;                    // light below the horizon
  vec3 H = sk_half_normalize(g.h);                  // zero at L = -V (N.V may be < 0): N.H = 0 below
  float x = dot(g.N, H);
  if (!(x > 0.0)) return 0.0;                       // outside the lobe (pow rule: also s = 0)
  vec3 e = H - g.N;
  // x^s from d = 1 - N.H without cancellation near the peak, from x itself elsewhere
  return exp2(max(shininess, 0.0) * sk_log2_x_1m(x, 0.5 * dot(e, e)));
}

float sk_blinn_phong(vec3 N, vec3 L, vec3 V, float shininess) {
  return sk_blinn_phong_g(sk_make_geometry(N, L, V), shininess);
}

// Energy-normalized Blinn-Phong: f_r = k(s) max(0, N.H)^s, returning f_r (N.L) (the
// physically based models' convention). k(s) makes the albedo exactly 1 at V = N, where it is
// largest:
//   k(s) = (s + 2)(s + 4) / (8 pi (2^(-s/2) + s))
// (the integral of (N.H)^s (N.L) over the hemisphere at V = N, with N.H = cos(theta_l / 2)).
// k(0) = 1/pi: Lambert. The common shortcut (s + 8)/(8 pi) is sk_blinn_phong_normalized_approx.
float sk_blinn_phong_normalized(vec3 N, vec3 L, vec3 V, float shininess) {
  float nl = dot(N, L);
  if (!(nl > 0.0)) return 0.0;                     // light below the horizon
  float s = max(shininess, 0.0);
  float k = (s + 2.0) * (s + 4.0) / (8.0 * SK_PI * (exp2(-0.5 * s) + s));  // 1 exp2, 1 div
  return k * sk_blinn_phong(N, L, V, s) * nl;
}

// The same with the usual approximation k = (s + 8)/(8 pi) (Akenine-Moller et al., Real-Time
// Rendering): cheaper, but NOT energy conserving: it exceeds the exact k by up to 7.5 % (at
// s ~ 10), so the albedo at V = N reaches 1.075 (measured by the furnace test; the page shows it).
float sk_blinn_phong_normalized_approx(vec3 N, vec3 L, vec3 V, float shininess) {
  float nl = dot(N, L);
  if (!(nl > 0.0)) return 0.0;                     // light below the horizon
  float s = max(shininess, 0.0);
  return (s + 8.0) / (8.0 * SK_PI) * sk_blinn_phong(N, L, V, s) * nl;
}

#endif  // SK_BLINN_PHONG_GLSL
