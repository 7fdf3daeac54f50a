// Toon shading as in the lecture: the vertex stage passes the eye-space normal and the
// vector from the vertex to the (single) light.
SK_VARYING vec3 v_normal;
SK_VARYING vec3 v_light;

void main() {
  vec4 eye = SK_MODELVIEW_MATRIX * SK_VERTEX;
  v_normal = SK_NORMAL_MATRIX * SK_NORMAL;
  vec4 lp = SK_LIGHT_SOURCE(0).position;
  v_light = lp.w == 0.0 ? lp.xyz : lp.xyz - eye.xyz;
  gl_Position = SK_FTRANSFORM();
}
