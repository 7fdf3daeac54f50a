// The guard ledger's ablations, for `shadekit bench models --guards` and
// tests/bench/guards/ledger.py only (never shipped): each ablate_<model>__<guard> is sk_<model>
// (same parameters, same order) with exactly one guard or accurate form taken out, so that the
// bench gives what that one guard costs (callgrind Ir and ns per evaluation against sk_<model>)
// and the ledger, running sk_<model>'s own function tests on it, what it buys (the tests that
// fail without it, and their E). Where the model's entry point on sk_geometry can take the
// ablation, it is used unchanged; the others are the shipped body minus the one guard, which is
// named beside the line it changes ("removed:"). The naive twins (tests/bench/naive) take out
// every guard at once.
#ifndef SK_GUARDS_ABLATIONS_GLSL
#define SK_GUARDS_ABLATIONS_GLSL

#include "shadekit/blinn_phong.glsl"
#include "shadekit/cook_torrance.glsl"
#include "shadekit/phong.glsl"
#include "shadekit/ward.glsl"

// sk_make_geometry with h the plain sum L + V instead of sk_half_sum(L, V).
sk_geometry ablate_plain_geometry(vec3 N, vec3 L, vec3 V) {
  vec3 h = L + V;  // removed: sk_half_sum's length correction
  return sk_geometry(N, L, V, dot(N, L), dot(N, V), h, dot(N, h), length(h));
}

// --- Phong ---------------------------------------------------------------------------------

// The lobe as pow: x^s = exp2(s log2(x)) from x = R.V, not from d = |R - V|^2 / 2 through the
// log2(1 - d) series.
float ablate_phong__accurate_lobe(vec3 N, vec3 L, vec3 V, float shininess) {
  float nl = dot(N, L);
  vec3 R = 2.0 * nl * N - L;
  float x = dot(R, V);
  float v = exp2(max(shininess, 0.0) * log2(max(x, 1.17549435e-38)));  // removed: sk_log2_x_1m(x, |R - V|^2 / 2)
  return nl > 0.0 && x > 0.0 ? v : 0.0;
}

// --- Blinn-Phong ---------------------------------------------------------------------------

float ablate_blinn_phong__accurate_lobe(vec3 N, vec3 L, vec3 V, float shininess) {
  sk_geometry g = sk_make_geometry(N, L, V);
  if (!(g.nl > 0.0)) return 0.0;
  vec3 H = sk_half_normalize(g.h);
  float x = dot(g.N, H);
  if (!(x > 0.0)) return 0.0;
  return exp2(max(shininess, 0.0) * log2(x));  // removed: sk_log2_x_1m(x, |H - N|^2 / 2)
}

float ablate_blinn_phong__half_sum(vec3 N, vec3 L, vec3 V, float shininess) {
  return sk_blinn_phong_g(ablate_plain_geometry(N, L, V), shininess);
}

// --- Ward ----------------------------------------------------------------------------------

float ablate_ward__scaled_exp(vec3 N, vec3 L, vec3 V, float roughness) {
  sk_geometry g = sk_make_geometry(N, L, V);
  if (!(g.nl > 0.0) || !(g.nv > 0.0)) return 0.0;
  float hn = g.nl + g.nv;
  float hn2 = hn * hn;
  if (!(hn2 > 0.0)) return 0.0;
  vec3 t = cross(g.N, g.L + g.V);
  float tan2 = dot(t, t) / hn2;
  float r = max(roughness, SK_MIN_ROUGHNESS);
  float r2 = r * r;
  return sqrt(g.nl) / (sqrt(g.nv) * (4.0 * SK_PI * r2)) * exp(-tan2 / r2);  // removed: sk_scaled_exp
}

// tan^2 = (1 - c^2)/c^2 from c = N.H, not |N x h|^2 / (N.h)^2.
float ablate_ward__tan2_cross(vec3 N, vec3 L, vec3 V, float roughness) {
  sk_geometry g = sk_make_geometry(N, L, V);
  if (!(g.nl > 0.0) || !(g.nv > 0.0)) return 0.0;
  float c = (g.nl + g.nv) / length(g.L + g.V);
  float c2 = c * c;
  if (!(c2 > 0.0)) return 0.0;
  float tan2 = (1.0 - c2) / c2;  // removed: dot(cross(N, h), cross(N, h)) / (N.h)^2
  float r = max(roughness, SK_MIN_ROUGHNESS);
  float r2 = r * r;
  return sk_scaled_exp(-tan2 / r2, sqrt(g.nl) / (sqrt(g.nv) * (4.0 * SK_PI * r2)));
}

// --- Ward, anisotropic -----------------------------------------------------------------------

float ablate_ward_anisotropic__scaled_exp(vec3 N, vec3 L, vec3 V, vec3 X, vec3 Y, float ax, float ay) {
  float cos_l = dot(N, L);
  float cos_v = dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;
  vec3 h = L + V;
  float hn = cos_l + cos_v;
  float c2 = hn * hn;
  if (!(c2 > 0.0)) return 0.0;
  float rx = max(ax, SK_MIN_ROUGHNESS);
  float ry = max(ay, SK_MIN_ROUGHNESS);
  float hx = dot(h, X) / rx;
  float hy = dot(h, Y) / ry;
  float k = sqrt(cos_l) / (sqrt(cos_v) * (4.0 * SK_PI * rx * ry));
  return k * exp(-(hx * hx + hy * hy) / c2);  // removed: sk_scaled_exp
}

// --- Cook-Torrance -------------------------------------------------------------------------

float ablate_cook_torrance__half_sum(vec3 N, vec3 L, vec3 V, float roughness, float F0) {
  return sk_cook_torrance_g(ablate_plain_geometry(N, L, V), roughness, F0);
}

// The body of sk_cook_torrance_g with the change of ablation `which` (a literal at every call:
// the compiler folds the selects): 1 plain exp, 3 Schlick unclamped. (2 was G / (N.V) without
// its cases, which became the shipped form.)
float ablate_cook_torrance(vec3 N, vec3 L, vec3 V, float roughness, float F0, int which) {
  sk_geometry g = sk_make_geometry(N, L, V);
  float cos_l = g.nl;
  float cos_v = g.nv;
  float len = g.h_len;
  float hn = g.hn;
  float hn2 = hn * hn;
  float c = min(hn / len, 1.0);
  float h_dot_v = 0.5 * len;
  float r = max(roughness, SK_MIN_ROUGHNESS);
  float r2 = r * r;
  float c2 = c * c;
  vec3 t = cross(g.N, g.h);
  float e = -(dot(t, t) / hn2) / r2;
  float G = sk_cook_torrance_g_over_nv(c, cos_l, cos_v, h_dot_v);
  float F = which == 3 ? F0 + (1.0 - F0) * sk_pow5(1.0 - h_dot_v) : SK_FRESNEL_FN(h_dot_v, F0);
  float k = F * G;
  float v = which == 1 ? k / (r2 * c2 * c2) * exp(e) : sk_scaled_exp(e, k / (r2 * c2 * c2));
  return cos_l > 0.0 && cos_v > 0.0 && hn2 > 0.0 ? v : 0.0;
}

// removed: sk_scaled_exp (k exp(e) as one product)
float ablate_cook_torrance__scaled_exp(vec3 N, vec3 L, vec3 V, float roughness, float F0) {
  return ablate_cook_torrance(N, L, V, roughness, F0, 1);
}

// removed: Schlick's clamps of F0 and H.V to [0, 1]
float ablate_cook_torrance__fresnel_clamps(vec3 N, vec3 L, vec3 V, float roughness, float F0) {
  return ablate_cook_torrance(N, L, V, roughness, F0, 3);
}

#endif  // SK_GUARDS_ABLATIONS_GLSL
