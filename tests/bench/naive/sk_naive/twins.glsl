// Naive twins of the default model functions, for `shadekit bench models` only (never shipped):
// each is the model's formula transcribed plainly, as a textbook or a peer library writes it,
// with no guard beyond the formula's own gates (N.L > 0, N.V > 0). The bench times each beside
// its sk_ function on the same inputs and judges both against the same double reference, so
// the difference in cost is what the package's guards and accurate forms cost, and the
// difference in error and in NaN / Inf on the hard cases is what they buy.
// naive_X is the twin of sk_X (same parameters, same order).
#ifndef SK_NAIVE_TWINS_GLSL
#define SK_NAIVE_TWINS_GLSL

#include "shadekit/common.glsl"  // sk_tangent_frame only: the frame is part of the model's definition

#define NAIVE_PI 3.14159265358979

float naive_lambert(vec3 N, vec3 L) { return max(dot(N, L), 0.0); }

float naive_toon(vec3 N, vec3 L) {
  float i = max(dot(N, L), 0.0);
  return i > 0.95 ? 1.0 : (i > 0.5 ? 0.6 : (i > 0.25 ? 0.4 : 0.0));
}

float naive_phong(vec3 N, vec3 L, vec3 V, float shininess) {
  if (dot(N, L) <= 0.0) return 0.0;
  return pow(max(dot(reflect(-L, N), V), 0.0), shininess);
}

float naive_blinn_phong(vec3 N, vec3 L, vec3 V, float shininess) {
  if (dot(N, L) <= 0.0) return 0.0;
  vec3 H = normalize(L + V);
  return pow(max(dot(N, H), 0.0), shininess);
}

// Oren-Nayar 1994 eqs. 30-32 with the notes' gamma (unnormalized projections).
float naive_oren_nayar(vec3 N, vec3 L, vec3 V, float roughness) {
  float nl = dot(N, L);
  float nv = dot(N, V);
  if (nl <= 0.0) return 0.0;
  float ti = acos(nl);
  float tr = acos(max(nv, 0.0));
  float alpha = max(ti, tr);
  float beta = min(ti, tr);
  float gamma = dot(V - N * nv, L - N * nl);
  float r2 = roughness * roughness;
  float c1 = 1.0 - 0.5 * r2 / (r2 + 0.33);
  float c2 = 0.45 * r2 / (r2 + 0.09) * (gamma >= 0.0 ? sin(alpha) : sin(alpha) - pow(2.0 * beta / NAIVE_PI, 3.0));
  float c3 = 0.125 * r2 / (r2 + 0.09) * pow(4.0 * alpha * beta / (NAIVE_PI * NAIVE_PI), 2.0);
  return max(0.0, nl * (c1 + gamma * c2 * tan(beta) + (1.0 - abs(gamma)) * c3 * tan(0.5 * (alpha + beta))));
}

float naive_ashikhmin_shirley_diffuse(vec3 N, vec3 L, vec3 V, float F0) {
  return 28.0 / (23.0 * NAIVE_PI) * (1.0 - F0) * (1.0 - pow(1.0 - 0.5 * dot(N, L), 5.0)) *
         (1.0 - pow(1.0 - 0.5 * dot(N, V), 5.0));
}

float naive_ashikhmin_shirley_specular(vec3 N, vec3 L, vec3 V, float nu, float nv, float F0) {
  float nl = dot(N, L);
  float nvw = dot(N, V);
  if (nl <= 0.0 || nvw <= 0.0) return 0.0;
  vec3 t1, t2;
  sk_tangent_frame(N, t1, t2);
  vec3 H = normalize(L + V);
  float hl = dot(H, L);
  float nh = dot(N, H);
  float a = dot(H, t1);
  float b = dot(H, t2);
  float e = (nu * a * a + nv * b * b) / (1.0 - nh * nh);
  float F = F0 + (1.0 - F0) * pow(1.0 - hl, 5.0);
  return sqrt((nu + 1.0) * (nv + 1.0)) / (8.0 * NAIVE_PI) * pow(nh, e) / (hl * max(nl, nvw)) * F;
}

float naive_ward(vec3 N, vec3 L, vec3 V, float roughness) {
  float nl = dot(N, L);
  float nv = dot(N, V);
  if (nl <= 0.0 || nv <= 0.0) return 0.0;
  vec3 H = normalize(L + V);
  float c = dot(N, H);
  float tan2 = (1.0 - c * c) / (c * c);
  float r2 = roughness * roughness;
  return nl * exp(-tan2 / r2) / (4.0 * NAIVE_PI * r2 * sqrt(nl * nv));
}

float naive_ward_anisotropic(vec3 N, vec3 L, vec3 V, vec3 X, vec3 Y, float ax, float ay) {
  float nl = dot(N, L);
  float nv = dot(N, V);
  if (nl <= 0.0 || nv <= 0.0) return 0.0;
  vec3 H = normalize(L + V);
  float hx = dot(H, X) / ax;
  float hy = dot(H, Y) / ay;
  float c = dot(H, N);
  return nl * exp(-(hx * hx + hy * hy) / (c * c)) / (4.0 * NAIVE_PI * ax * ay * sqrt(nl * nv));
}

// The lecture's form: F G R / ((N.V)(N.L)) times N.L, R = exp(-tan^2/r^2) / (r^2 (N.H)^4).
float naive_cook_torrance(vec3 N, vec3 L, vec3 V, float roughness, float F0) {
  float nl = dot(N, L);
  float nv = dot(N, V);
  if (nl <= 0.0 || nv <= 0.0) return 0.0;
  vec3 H = normalize(L + V);
  float nh = dot(N, H);
  float hv = dot(H, V);
  float G = min(1.0, min(2.0 * nh * nv / hv, 2.0 * nh * nl / hv));
  float F = F0 + (1.0 - F0) * pow(1.0 - hv, 5.0);
  float r2 = roughness * roughness;
  float c2 = nh * nh;
  float R = exp(-((1.0 - c2) / c2) / r2) / (r2 * c2 * c2);
  return nl * F * G * R / (nv * nl);
}

float naive_schlick(float cos_theta, float F0) { return F0 + (1.0 - F0) * pow(1.0 - cos_theta, 5.0); }

#endif  // SK_NAIVE_TWINS_GLSL
