// shadekit/fresnel.glsl: the Fresnel reflectance: Schlick's approximation and the exact dielectric form.
// Source: C. Schlick, "An Inexpensive BRDF Model for Physically-based Rendering",
// Eurographics 1994, eq. 24; the lecture's fresnel(x) = F0 + (1 - F0)(1 - x)^5 with F0 = M_s.
//   sk_schlick(cos_theta, F0)       float F0 -> float
//   sk_schlick3(cos_theta, F0)      vec3 F0 (a colour, e.g. M_s) -> vec3
//   sk_schlick_pow(cos_theta, F0)   variant: (1 - x)^5 as pow(1 - x, 5.0) (compared in tests)
//   sk_fresnel_dielectric(cos_theta, eta)   the exact reflectance Schlick approximates
//   sk_fresnel_dielectric_f0(cos_theta, F0) the same with eta from F0 (an SK_FRESNEL_FN)
// cos_theta: the cosine of the incidence angle (H.V or H.L), F0 in [0, 1].
// The models (cook_torrance.glsl, ashikhmin_shirley.glsl) call SK_FRESNEL_FN, sk_schlick unless
// it is defined before this file is included (e.g. -D SK_FRESNEL_FN=sk_schlick_pow): the hook a
// scene's error budget uses to choose the form (docs/scenes.md).
// Hard cases (as the reference, tools/reference/fresnel.h):
// - cos_theta slightly above 1 (a rounded dot product) would make the base 1 - x negative
//   (pow of a negative base is NaN on Mesa): cos_theta is clamped to [0, 1], so x >= 1 gives F0;
// - cos_theta <= 0 (grazing, behind) gives 1;  F0 is clamped to [0, 1].
#ifndef SK_FRESNEL_GLSL
#define SK_FRESNEL_GLSL

#include "common.glsl"

// (1 - x)^5 with x clamped to [0, 1]: the base is never negative.
float sk_schlick_weight(float cos_theta) { return sk_pow5(1.0 - sk_saturate(cos_theta)); }

float sk_schlick(float cos_theta, float F0) {
  float f0 = sk_saturate(F0);
  return f0 + (1.0 - f0) * sk_schlick_weight(cos_theta);
}

vec3 sk_schlick3(float cos_theta, vec3 F0) {
  vec3 f0 = clamp(F0, 0.0, 1.0);
  return f0 + (vec3(1.0) - f0) * sk_schlick_weight(cos_theta);
}

// Variant with the library pow: pow(m, 5.0) = exp2(5 log2 m) on most GPUs. The base is
// clamped to [0, 1]; m = 0 (cos_theta >= 1) is selected explicitly because log2(0) = -inf
// and pow(0, y) relies on exp2(-inf) = 0.
float sk_schlick_pow(float cos_theta, float F0) {
  float f0 = sk_saturate(F0);
  float m = 1.0 - sk_saturate(cos_theta);
  float w = m > 0.0 ? pow(m, 5.0) : 0.0;
  return f0 + (1.0 - f0) * w;
}

// The exact unpolarized Fresnel reflectance of a smooth dielectric (Fresnel's equations in
// Cook and Torrance 1982's form, eq. 11 there; pbrt-v4's FrDielectric is the same quantity):
//   c = cos_theta, g^2 = eta^2 - 1 + c^2  (g = eta cos_t, Snell's law)
//   r_s = (c - g) / (c + g),  r_p = (eta^2 c - g) / (eta^2 c + g),  F = (r_s^2 + r_p^2) / 2
// eta = n_t / n_i, the index on the far side over the index on the side the light comes from
// (1.5: air to glass). A negative cos_theta means light from the far side: eta is inverted and c
// negated, as for a ray leaving the material. g^2 < 0 is total internal reflection: F = 1.
// Guards and their reasons:
// - c clamped to [-1, 1] (a rounded dot product can exceed 1);
// - g^2 as (eta - 1)(eta + 1) + c^2: at eta ~ 1 the product keeps the digits that eta^2 - 1
//   would cancel, and at the critical angle g^2 -> 0 it is as exact as its inputs allow;
// - c = 0 (grazing) with g > 0 gives r_s = r_p = -1 exactly: F = 1, the physical limit;
// - eta <= 0 is outside the domain (no medium has it): F = 1, as if nothing were transmitted.
// F for c in [0, 1] given e = eta and m = e - 1 (as accurate as the caller has it: for eta near
// 1, e - 1 recomputed from a rounded e loses its digits, and F ~ (m/2)^2 with them). With
// k = e^2 - 1 = m (m + 2) and the exact identities
//   c - g = -k / (c + g),   e^2 c - g = k (c^2 (e^2 + 1) - 1) / (e^2 c + g)
// neither numerator cancels as e -> 1 (where g -> c and e^2 c -> g); they are used there
// (|e - 1| < 0.5), the plain form elsewhere:
//   r_s = (c - g) / (c + g),  r_p = (e^2 c - g) / (e^2 c + g).
float sk_fresnel_dielectric_em1(float c, float e, float m) {
  float k = m * (m + 2.0);                   // e^2 - 1, 1 mad
  // e < 1 (from the far side): g^2 = e^2 - sin^2 as e^2 - (1 - c)(1 + c), exact at normal
  // incidence where k + c^2 would lose an e^2 below float's epsilon (F0 ~ 1)
  float g2 = m < 0.0 ? e * e - (1.0 - c) * (1.0 + c) : k + c * c;
  if (g2 <= 0.0) return 1.0;                 // total internal reflection
  float g = sqrt(g2);
  float e2c = e * e * c;
  float cg = c + g, eg = e2c + g;            // > 0: g > 0 (g2 > 0 above), c, e^2 c >= 0
  float rs, rp;
  if (abs(m) < 0.5) {
    // e near 1, where the slow form's numerators cancel (and nowhere else: for e far from 1,
    // c^2 (e^2 + 1) - 1 would cancel instead, at normal incidence)
    // shadekit-lint: ignore div-by-zero c + g > 0 (g > 0)
    rs = -k / (cg * cg);                                  // 1 div
    // shadekit-lint: ignore div-by-zero e^2 c + g > 0 (g > 0)
    rp = k * (c * c * (e * e + 1.0) - 1.0) / (eg * eg);   // 1 div; 0 at Brewster's angle
  } else {
    // shadekit-lint: ignore div-by-zero c + g > 0 (g > 0)
    rs = (c - g) / cg;                                    // 1 div
    // shadekit-lint: ignore div-by-zero e^2 c + g > 0 (g > 0)
    rp = (e2c - g) / eg;                                  // 1 div
  }
  // <= 1: at c = 0 the identities give |r| = k / g^2, one rounding from 1
  return min(0.5 * (rs * rs + rp * rp), 1.0);
}

float sk_fresnel_dielectric(float cos_theta, float eta) {
  if (!(eta > 0.0)) return 1.0;  // outside the domain (also NaN)
  float c = clamp(cos_theta, -1.0, 1.0);
  // From the far side the roles of the two media swap: 1/eta, and 1/eta - 1 = (1 - eta)/eta.
  if (c < 0.0) return sk_fresnel_dielectric_em1(-c, 1.0 / eta, (1.0 - eta) / eta);
  return sk_fresnel_dielectric_em1(c, eta, eta - 1.0);  // eta - 1: exact for eta in [0.5, 2]
}

// The same from a normal-incidence reflectance F0 in [0, 1) instead of eta (for the models'
// SK_FRESNEL_FN hook, which passes F0): eta = (1 + sqrt(F0)) / (1 - sqrt(F0)), from
// F0 = ((eta - 1) / (eta + 1))^2, and eta - 1 = 2 sqrt(F0) / (1 - sqrt(F0)) directly (F0 of
// 1e-8: eta - 1 = 2e-4, which 1 - eta from a rounded eta would give to 3e-4 relative only).
// F0 >= 1 (a perfect mirror) gives 1; F0 <= 0 gives eta = 1, F = 0 (no interface) except at
// exact grazing incidence.
float sk_fresnel_dielectric_f0(float cos_theta, float F0) {
  float s = sqrt(sk_saturate(F0));
  if (s >= 1.0) return 1.0;
  float c = clamp(cos_theta, -1.0, 1.0);
  // far side: 1/eta = (1 - s)/(1 + s), 1/eta - 1 = -2s/(1 + s)
  if (c < 0.0) return sk_fresnel_dielectric_em1(-c, (1.0 - s) / (1.0 + s), -2.0 * s / (1.0 + s));
  return sk_fresnel_dielectric_em1(c, (1.0 + s) / (1.0 - s), 2.0 * s / (1.0 - s));
}

#ifndef SK_FRESNEL_FN
#define SK_FRESNEL_FN sk_schlick
#endif

#endif  // SK_FRESNEL_GLSL
