// shadekit/toon.glsl: toon (cel) shading, the lecture's toonShading: Lambert's cosine
// quantized to four levels.
//   sk_toon(N, L) = toon(max(0, N.L)),  toon(i) = 1.0 if i > 0.95; 0.6 if i > 0.5;
//                                                 0.4 if i > 0.25; else 0.0
// N, L unit (the lecture's code has the typo dot(N), L): it means dot(N, L)).
// The caller multiplies by M_d rho_d.
// Hard cases: strict '>' as in the lecture: exactly at a threshold the lower level applies
// (0.95 -> 0.6, 0.5 -> 0.4, 0.25 -> 0.0). The float literals 0.95, 0.5, 0.25 compare with every
// float intensity exactly as the reference's doubles do (no float lies between 0.95f and
// 0.95). N.L <= 0 -> 0.0; N.L slightly above 1 -> 1.0. No guard is needed: no division, no
// transcendental.
#ifndef SK_TOON_GLSL
#define SK_TOON_GLSL

#include "common.glsl"
#include "geometry.glsl"

float sk_toon_level(float intensity) {
  if (intensity > 0.95) return 1.0;
  if (intensity > 0.5) return 0.6;
  if (intensity > 0.25) return 0.4;
  return 0.0;
}

float sk_toon(vec3 N, vec3 L) { return sk_toon_level(max(dot(N, L), 0.0)); }

float sk_toon_g(sk_geometry g) { return sk_toon_level(max(g.nl, 0.0)); }

#endif  // SK_TOON_GLSL
