// Planted copies of five models for the runner's metamorphic tests (tests/runner/meta_*.toml).
// Each keeps the registry's name, so the double reference (and its S) binds by name. A
// PLANTED_* macro defined before this file is included swaps in one defect; without any,
// every function is the package's formulation (glsl/shadekit), which the properties must pass.
#ifndef PLANTED_META_BODIES_GLSL
#define PLANTED_META_BODIES_GLSL

#include "shadekit/common.glsl"
#include "shadekit/fresnel.glsl"

// cos(delta phi) of Oren-Nayar's qualitative model, from the projections onto the tangent
// plane of N (pl, pv).
#ifndef PLANTED_COS_DPHI
#define PLANTED_COS_DPHI(N, L, V, pl, pv) \
  clamp(dot(sk_safe_normalize(pv, vec3(0.0)), sk_safe_normalize(pl, vec3(0.0))), -1.0, 1.0)
#endif
// Ashikhmin-Shirley's tangent frame (the lecture's, sk_tangent_frame).
#ifndef PLANTED_FRAME
#define PLANTED_FRAME(N, t1, t2) sk_tangent_frame(N, t1, t2)
#endif
// Ashikhmin-Shirley diffuse: the viewer's falloff 1 - (1 - N.V/2)^5.
#ifndef PLANTED_FALLOFF_V
#define PLANTED_FALLOFF_V(c) planted_falloff5(c)
#endif
// Ward: max(0, N.L)/sqrt((N.L)(N.V)).
#ifndef PLANTED_WARD_COSINES
#define PLANTED_WARD_COSINES(cos_l, cos_v) (sqrt(cos_l) / sqrt(cos_v))
#endif
// Phong's lobe max(0, R.V)^s, from d = 1 - R.V = |R - V|^2 / 2.
#ifndef PLANTED_PHONG_LOBE
#define PLANTED_PHONG_LOBE(R, V, s) planted_phong_lobe(R, V, s)
#endif

float sk_oren_nayar_qualitative(vec3 N, vec3 L, vec3 V, float roughness) {
  float ci = dot(N, L);
  if (!(ci > 0.0)) return 0.0;
  float cv = dot(N, V);
  float cr = sk_saturate(cv);
  float si = length(cross(N, L));
  float sr = cv > 0.0 ? length(cross(N, V)) : 1.0;
  float ti = atan(si, ci);
  float tr = cv > 0.0 ? atan(sr, cv) : 0.5 * SK_PI;
  vec3 pl = L - N * ci;
  vec3 pv = V - N * cv;
  float cos_dphi = PLANTED_COS_DPHI(N, L, V, pl, pv);
  float r2 = roughness * roughness;
  float a = 1.0 - 0.5 * r2 / (r2 + 0.33);
  float b = 0.45 * r2 / (r2 + 0.09);
  float sin_a = ti > tr ? si : sr;
  float sin_b = ti > tr ? sr : si;
  return ci * a + b * max(0.0, cos_dphi) * sin_a * (sin_b * (ci / max(ci, cr)));
}

float planted_falloff5(float c) {
  float h = 0.5 * sk_saturate(c);
  float m = 1.0 - h;
  return h * (1.0 + m * (1.0 + m * (1.0 + m * (1.0 + m))));
}

float sk_ashikhmin_shirley_diffuse(vec3 N, vec3 L, vec3 V, float F0) {
  return 28.0 / (23.0 * SK_PI) * (1.0 - sk_saturate(F0)) * planted_falloff5(dot(N, L)) *
         PLANTED_FALLOFF_V(dot(N, V));
}

float sk_ashikhmin_shirley_specular(vec3 N, vec3 L, vec3 V, float nu, float nv, float F0) {
  vec3 t1, t2;
  PLANTED_FRAME(N, t1, t2);
  float cos_l = dot(N, L);
  float cos_v = dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;
  vec3 H = sk_safe_normalize(L + V, N);
  float cos_h = min(dot(N, H), 1.0);
  float h_dot_l = dot(H, L);
  float eu = max(nu, 0.0);
  float ev = max(nv, 0.0);
  float a = dot(H, t1);
  float b = dot(H, t2);
  float tangential = a * a + b * b;
  float lobe = 1.0;
  if (tangential > 0.0) lobe = sk_pow_1m(tangential / (1.0 + max(cos_h, 0.0)), (eu * a * a + ev * b * b) / tangential);
  float denom = max(h_dot_l * max(cos_l, cos_v), SK_MIN_DENOMINATOR);
  return sqrt((eu + 1.0) * (ev + 1.0)) / (8.0 * SK_PI) * lobe * sk_schlick(h_dot_l, F0) / denom;
}

float sk_ward(vec3 N, vec3 L, vec3 V, float roughness) {
  float cos_l = dot(N, L);
  float cos_v = dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;
  vec3 H = sk_safe_normalize(L + V, N);
  float c = min(dot(N, H), 1.0);
  float c2 = c * c;
  if (!(c2 > 0.0)) return 0.0;
  vec3 t = cross(N, H);
  float r = max(roughness, SK_MIN_ROUGHNESS);
  float r2 = r * r;
  return PLANTED_WARD_COSINES(cos_l, cos_v) * exp(-dot(t, t) / c2 / r2) / (4.0 * SK_PI * r2);
}

float planted_phong_lobe(vec3 R, vec3 V, float s) {
  vec3 e = R - V;
  return sk_pow_1m(0.5 * dot(e, e), s);
}

float sk_phong(vec3 N, vec3 L, vec3 V, float shininess) {
  float nl = dot(N, L);
  if (!(nl > 0.0)) return 0.0;
  vec3 R = 2.0 * nl * N - L;
  if (!(dot(R, V) > 0.0)) return 0.0;
  return PLANTED_PHONG_LOBE(R, V, max(shininess, 0.0));
}

#endif  // PLANTED_META_BODIES_GLSL
