// The assignment's uber-program, vertex stage: the eye-space normal, the vectors to each
// light and the view vector go to the fragment stage (lecture: "Toon Shading", vectors in
// window coordinates with the viewer at the origin).
#include "../include/model_ids.glsl"
#include "../include/light_vector.glsl"

SK_VARYING vec3 v_normal;
#ifndef SK_PROGRAM_NO_VIEW
SK_VARYING vec3 v_view;
#endif
#ifndef SK_PROGRAM_NO_LIGHT_VARYINGS
SK_VARYING vec3 v_light[SK_NUM_LIGHTS];
#endif

void main() {
  vec4 eye = SK_MODELVIEW_MATRIX * SK_VERTEX;
  v_normal = SK_NORMAL_MATRIX * SK_NORMAL;
#ifndef SK_PROGRAM_NO_VIEW
  v_view = -eye.xyz;  // the viewer sits at the origin of eye space
#endif
#ifndef SK_PROGRAM_NO_LIGHT_VARYINGS
  for (int i = 0; i < SK_NUM_LIGHTS; ++i) v_light[i] = sk_program_light_vector(SK_LIGHT_SOURCE(i).position, eye.xyz);
#endif
  gl_Position = SK_FTRANSFORM();
}
