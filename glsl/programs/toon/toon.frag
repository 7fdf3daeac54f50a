// Toon shading as in the lecture: I = M_d rho_d toon(max(0, N.L)), with the thresholds
// 0.95 / 0.5 / 0.25 -> 1.0 / 0.6 / 0.4 / 0.0 (glsl/shadekit/toon.glsl). The lecture's
// `dot(N), L)` typo is read as dot(N, L).
#include "shadekit/toon.glsl"

SK_VARYING vec3 v_normal;
SK_VARYING vec3 v_light;

void main() {
  vec3 N = sk_safe_normalize(v_normal, vec3(0.0, 0.0, 1.0));
  vec3 L = sk_safe_normalize(v_light, N);
  vec4 Id = SK_LIGHT_SOURCE(0).diffuse;
  vec4 rd = SK_FRONT_MATERIAL.diffuse;
  SK_FRAG_COLOR = vec4((Id * rd * sk_toon(N, L)).rgb, rd.a);
}
