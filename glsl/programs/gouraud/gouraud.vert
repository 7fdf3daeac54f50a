// Gouraud shading: the same models evaluated per vertex, the colour interpolated. With the
// default models (Lambert + Blinn-Phong), an infinite viewer (V = (0, 0, 1), as
// GL_LIGHT_MODEL_LOCAL_VIEWER = false) and no attenuation, this is what OpenGL's
// fixed-function lighting computes: the colour is clamped to [0, 1] per vertex as there.
// -D SK_SELECT_AT_RUNTIME keeps every model and the selector uniforms (models.glsl), the
// per-vertex counterpart of the uber-program.
#ifndef SK_SELECT_AT_RUNTIME
#ifndef SK_DIFFUSE
#define SK_DIFFUSE SK_DIFFUSE_LAMBERT
#endif
#ifndef SK_SPECULAR
#define SK_SPECULAR SK_SPECULAR_BLINN_PHONG
#endif
#endif
#include "../include/lighting.glsl"

SK_VARYING vec3 v_color;

void main() {
  vec4 eye = SK_MODELVIEW_MATRIX * SK_VERTEX;
  vec3 N = sk_safe_normalize(SK_NORMAL_MATRIX * SK_NORMAL, vec3(0.0, 0.0, 1.0));
#ifdef SK_LOCAL_VIEWER
  vec3 V = sk_safe_normalize(-eye.xyz, vec3(0.0, 0.0, 1.0));
#else
  vec3 V = vec3(0.0, 0.0, 1.0);  // infinite viewer
#endif
  vec3 color = sk_program_ambient();
  for (int i = 0; i < SK_NUM_LIGHTS; ++i) {
    vec3 L = sk_safe_normalize(sk_program_light_vector(SK_LIGHT_SOURCE(i).position, eye.xyz), N);
    color += sk_program_light(SK_LIGHT_SOURCE(i).diffuse.rgb, SK_LIGHT_SOURCE(i).specular.rgb, N, L, V);
  }
  v_color = clamp(color, 0.0, 1.0);
  gl_Position = SK_FTRANSFORM();
}
