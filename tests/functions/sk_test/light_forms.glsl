// Test wrappers (tests/functions/light_forms.toml): the models' entry points on the shared
// per-light geometry (shadekit/geometry.glsl) called from (N, L, V), so the runner can feed them,
// and the programs' pattern (one geometry, a diffuse and a specular term of it) beside the same
// two terms computed separately. Found on the include path because the test runner adds a test
// file's own folder after the -I folders.
#ifndef SK_TEST_LIGHT_FORMS_GLSL
#define SK_TEST_LIGHT_FORMS_GLSL

#include "shadekit/lambert.glsl"
#include "shadekit/toon.glsl"
#include "shadekit/phong.glsl"
#include "shadekit/blinn_phong.glsl"
#include "shadekit/oren_nayar.glsl"
#include "shadekit/ashikhmin_shirley.glsl"
#include "shadekit/ward.glsl"
#include "shadekit/cook_torrance.glsl"

float sk_test_lambert_g(vec3 N, vec3 L, vec3 V) { return sk_lambert_g(sk_make_geometry(N, L, V)); }
float sk_test_lambert(vec3 N, vec3 L, vec3 V) { return sk_lambert(N, L); }
float sk_test_toon_g(vec3 N, vec3 L, vec3 V) { return sk_toon_g(sk_make_geometry(N, L, V)); }
float sk_test_toon(vec3 N, vec3 L, vec3 V) { return sk_toon(N, L); }
float sk_test_phong_g(vec3 N, vec3 L, vec3 V, float s) { return sk_phong_g(sk_make_geometry(N, L, V), s); }
float sk_test_blinn_phong_g(vec3 N, vec3 L, vec3 V, float s) {
  return sk_blinn_phong_g(sk_make_geometry(N, L, V), s);
}
float sk_test_oren_nayar_g(vec3 N, vec3 L, vec3 V, float r) { return sk_oren_nayar_g(sk_make_geometry(N, L, V), r); }
float sk_test_oren_nayar_paper_g(vec3 N, vec3 L, vec3 V, float r) {
  return sk_oren_nayar_paper_g(sk_make_geometry(N, L, V), r);
}
float sk_test_oren_nayar_qualitative_g(vec3 N, vec3 L, vec3 V, float r) {
  return sk_oren_nayar_qualitative_g(sk_make_geometry(N, L, V), r);
}
float sk_test_ashikhmin_shirley_diffuse_g(vec3 N, vec3 L, vec3 V, float F0) {
  return sk_ashikhmin_shirley_diffuse_g(sk_make_geometry(N, L, V), F0);
}
float sk_test_ashikhmin_shirley_specular_g(vec3 N, vec3 L, vec3 V, float nu, float nv, float F0) {
  return sk_ashikhmin_shirley_specular_g(sk_make_geometry(N, L, V), nu, nv, F0);
}
float sk_test_ward_g(vec3 N, vec3 L, vec3 V, float r) { return sk_ward_g(sk_make_geometry(N, L, V), r); }
float sk_test_cook_torrance_g(vec3 N, vec3 L, vec3 V, float r, float F0) {
  return sk_cook_torrance_g(sk_make_geometry(N, L, V), r, F0);
}

// One light as the programs evaluate it: diffuse and specular on one geometry, against the
// two (N, L, V) calls (weights 1 and 1/8 keep both terms visible in the sum).
float sk_test_pair_shared(vec3 N, vec3 L, vec3 V, float r, float F0) {
  sk_geometry g = sk_make_geometry(N, L, V);
  return sk_oren_nayar_g(g, r) + 0.125 * sk_cook_torrance_g(g, r, F0);
}
float sk_test_pair_separate(vec3 N, vec3 L, vec3 V, float r, float F0) {
  return sk_oren_nayar(N, L, V, r) + 0.125 * sk_cook_torrance(N, L, V, r, F0);
}
float sk_test_pair2_shared(vec3 N, vec3 L, vec3 V, float r, float F0) {
  sk_geometry g = sk_make_geometry(N, L, V);
  return sk_ashikhmin_shirley_diffuse_g(g, F0) + sk_blinn_phong_g(g, 1.0 / r) + sk_ward_g(g, r);
}
float sk_test_pair2_separate(vec3 N, vec3 L, vec3 V, float r, float F0) {
  return sk_ashikhmin_shirley_diffuse(N, L, V, F0) + sk_blinn_phong(N, L, V, 1.0 / r) + sk_ward(N, L, V, r);
}

#endif  // SK_TEST_LIGHT_FORMS_GLSL
