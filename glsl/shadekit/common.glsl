// shadekit/common.glsl: constants and safe math shared by every model.
// Conventions: vectors are unit length in eye space (see docs/models/README.md).
// Every guard below exists because GLSL leaves the unguarded case undefined or NaN:
// acos/asin outside [-1, 1], sqrt of a negative, pow with a negative base or pow(0, 0),
// normalize of a zero vector.
#ifndef SK_COMMON_GLSL
#define SK_COMMON_GLSL

#ifndef SK_PI
#define SK_PI 3.14159265358979
#endif

float sk_saturate(float x) { return clamp(x, 0.0, 1.0); }

// acos of a dot product that rounding pushed just past +-1.
float sk_safe_acos(float x) { return acos(clamp(x, -1.0, 1.0)); }

// sqrt of a value that rounding pushed just below 0 (1 - c*c with |c| ~ 1).
float sk_safe_sqrt(float x) { return sqrt(max(x, 0.0)); }

// pow for bases that must be >= 0: a negative base is NaN on Mesa, and pow(0, 0) is
// undefined in GLSL; here it is 1, the limit of x^0.
float sk_safe_pow(float base, float e) {
  float b = max(base, 0.0);
  return e == 0.0 ? 1.0 : pow(b, e);
}

// x^5 by multiplication (Schlick's exponent): exact to rounding, no exp/log.
float sk_pow5(float x) {
  float x2 = x * x;
  return x2 * x2 * x;
}

// normalize that returns `fallback` for a vector too short to have a direction
// (H at L = -V, a projection at V = N).
vec3 sk_safe_normalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  return len2 > 1e-30 ? v * inversesqrt(len2) : fallback;
}

#endif  // SK_COMMON_GLSL
