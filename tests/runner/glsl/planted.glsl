// Planted functions for the test runner's own tests: an exact function, a copy that is one
// ulp off, and a copy that returns NaN in exactly one case of a million.
#ifndef PLANTED_GLSL
#define PLANTED_GLSL

float exact_scale(float x) { return x * 0.5; }

// No arithmetic: what goes up as a texel must come back from the framebuffer bit for bit.
float identity(float x) { return x; }

#if SK_GLSL_VERSION >= 330 || (SK_ES && SK_GLSL_VERSION >= 300)

// One ulp above x * 0.5 for every positive normal x (the bit pattern + 1).
float off_by_one_ulp(float x) { return uintBitsToFloat(floatBitsToUint(x * 0.5) + 1u); }

// NaN for the single input x == 777777 (inputs are 0 .. 999999), exact elsewhere.
float one_nan_in_a_million(float x) {
  float nan_value = uintBitsToFloat(0x7fc00000u);
  return x == 777777.0 ? nan_value : x * 0.5;
}

#endif  // bit casts need GLSL 3.30 / ES 3.00

#endif
