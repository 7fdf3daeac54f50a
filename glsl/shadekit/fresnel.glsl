// shadekit/fresnel.glsl: Schlick's approximation of the Fresnel reflectance.
// Source: C. Schlick, "An Inexpensive BRDF Model for Physically-based Rendering",
// Eurographics 1994, eq. 24; the lecture's fresnel(x) = F0 + (1 - F0)(1 - x)^5 with F0 = M_s.
//   sk_schlick(cos_theta, F0)       float F0 -> float
//   sk_schlick3(cos_theta, F0)      vec3 F0 (a colour, e.g. M_s) -> vec3
//   sk_schlick_pow(cos_theta, F0)   variant: (1 - x)^5 as pow(1 - x, 5.0) (compared in tests)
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

#ifndef SK_FRESNEL_FN
#define SK_FRESNEL_FN sk_schlick
#endif

#endif  // SK_FRESNEL_GLSL
