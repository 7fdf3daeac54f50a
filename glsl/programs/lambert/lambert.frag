// Lambert, per pixel: ambient + M_d rho_d max(0, N.L).
#include "shadekit/lambert.glsl"

SK_VARYING vec3 v_normal;
SK_VARYING vec3 v_light;

void main() {
  // Interpolated unit vectors are not unit: normalize again.
  vec3 N = sk_safe_normalize(v_normal, vec3(0.0, 0.0, 1.0));
  vec3 L = sk_safe_normalize(v_light, N);
  vec4 ambient = SK_LIGHT_MODEL.ambient * SK_FRONT_MATERIAL.ambient +
                 SK_LIGHT_SOURCE(0).ambient * SK_FRONT_MATERIAL.ambient;
  vec4 diffuse = SK_LIGHT_SOURCE(0).diffuse * SK_FRONT_MATERIAL.diffuse * sk_lambert(N, L);
  SK_FRAG_COLOR = vec4((ambient + diffuse).rgb, SK_FRONT_MATERIAL.diffuse.a);
}
