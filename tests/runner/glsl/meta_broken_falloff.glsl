// Defect for swap: Ashikhmin-Shirley's diffuse with exponent 4 in the viewer's falloff,
// 1 - (1 - N.V/2)^4 (a typo), so f(L, V) != f(V, L) unless N.L = N.V.
#define PLANTED_FALLOFF_V(c) planted_falloff4(c)
float planted_falloff4(float c) {
  float h = 0.5 * clamp(c, 0.0, 1.0);
  float m = 1.0 - h;
  return h * (1.0 + m * (1.0 + m * (1.0 + m)));
}
#include "meta_bodies.glsl"
