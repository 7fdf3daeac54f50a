// The assignment's uber-program, fragment stage: per-pixel lighting with the diffuse and
// specular models chosen by uniforms (or fixed by -D SK_DIFFUSE / SK_SPECULAR: see
// glsl/programs/include/models.glsl).
#include "../include/lighting.glsl"

SK_VARYING vec3 v_normal;
#ifndef SK_PROGRAM_NO_VIEW
SK_VARYING vec3 v_view;
#endif
#ifndef SK_PROGRAM_NO_LIGHT_VARYINGS
SK_VARYING vec3 v_light[SK_NUM_LIGHTS];
#endif

void main() {
  // Interpolated unit vectors are not unit (lecture): normalize again. A zero normal (a
  // degenerate triangle) falls back to facing the viewer.
  vec3 N = sk_safe_normalize(v_normal, vec3(0.0, 0.0, 1.0));
#ifdef SK_PROGRAM_NO_VIEW
  vec3 V = vec3(0.0, 0.0, 1.0);  // unused by the selected models
#else
  vec3 V = sk_safe_normalize(v_view, vec3(0.0, 0.0, 1.0));
#endif
  vec3 color = sk_program_ambient();
  for (int i = 0; i < SK_NUM_LIGHTS; ++i) {
#ifdef SK_PROGRAM_NO_LIGHT_VARYINGS
    // Directional lights only: L does not vary over the surface.
    vec3 L = sk_safe_normalize(sk_program_light_vector(SK_LIGHT_SOURCE(i).position, vec3(0.0)), N);
#else
    vec3 L = sk_safe_normalize(v_light[i], N);
#endif
    // The light is indexed here, by the loop index (GLSL ES 1.00 Appendix A.5).
    color += sk_program_light(SK_LIGHT_SOURCE(i).diffuse.rgb, SK_LIGHT_SOURCE(i).specular.rgb, N, L, V);
  }
  SK_FRAG_COLOR = vec4(color, SK_FRONT_MATERIAL.diffuse.a);
}
