// Lambert, per pixel: the vertex stage passes the eye-space normal and light vector.
SK_VARYING vec3 v_normal;
SK_VARYING vec3 v_light;

void main() {
  vec4 eye = SK_MODELVIEW_MATRIX * SK_VERTEX;
  v_normal = SK_NORMAL_MATRIX * SK_NORMAL;
  vec4 lp = SK_LIGHT_SOURCE(0).position;
  // w = 0: a directional light; w = 1: a point light (positions are in eye space).
  v_light = lp.w == 0.0 ? lp.xyz : lp.xyz - eye.xyz;
  gl_Position = SK_FTRANSFORM();
}
