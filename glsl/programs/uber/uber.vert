// The assignment's uber-program, vertex stage: the eye-space normal, the vectors to each
// light and the view vector go to the fragment stage (lecture: "Toon Shading", vectors in
// window coordinates with the viewer at the origin).
#include "../include/model_ids.glsl"

#ifndef SK_NUM_LIGHTS
#define SK_NUM_LIGHTS 1
#endif

SK_VARYING vec3 v_normal;
#ifndef SK_PROGRAM_NO_VIEW
SK_VARYING vec3 v_view;
#endif
SK_VARYING vec3 v_light[SK_NUM_LIGHTS];

void main() {
  vec4 eye = SK_MODELVIEW_MATRIX * SK_VERTEX;
  v_normal = SK_NORMAL_MATRIX * SK_NORMAL;
#ifndef SK_PROGRAM_NO_VIEW
  v_view = -eye.xyz;  // the viewer sits at the origin of eye space
#endif
  for (int i = 0; i < SK_NUM_LIGHTS; ++i) {
    vec4 lp = SK_LIGHT_SOURCE(i).position;
    v_light[i] = lp.w == 0.0 ? lp.xyz : lp.xyz - eye.xyz;
  }
  gl_Position = SK_FTRANSFORM();
}
