// shadekit/common.glsl: constants, safe math and the tangent frame shared by every model.
// Conventions (docs/shading-models.md, docs/models/README.md): N, L, V (and tangents) are unit
// vectors in eye space; L points to the light, V to the viewer; H = normalize(L + V), formed
// from sk_half_sum(L, V) (the sum of the unit vectors the inputs round, near backscatter). The
// modules do not normalize their inputs (the fragment stage does, once): the double references
// in tools/reference normalize, and the tests feed unit vectors rounded to float.
// Every guard below exists because GLSL leaves the unguarded case undefined or NaN:
// acos/asin outside [-1, 1], sqrt of a negative, pow with a negative base or pow(0, 0),
// normalize of a zero vector, a cross product that vanishes.
// Valid on GLSL 1.20, 3.30, 4.50, ES 1.00 and ES 3.00: no integers mixed with floats, no
// bit casts, no loops.
#ifndef SK_COMMON_GLSL
#define SK_COMMON_GLSL

#ifndef SK_PI
#define SK_PI 3.14159265358979
#endif

// Smallest roughness of Ward and Cook-Torrance (the reference's kMinRoughness): at r = 0 both
// are a Dirac delta; r = 1e-3 keeps the peak 1/(4 pi r^2) ~ 8e4 and tan^2/r^2 inside float.
#define SK_MIN_ROUGHNESS 1e-3

// Floor of the denominators with a true pole at the horizon (Ashikhmin-Shirley's
// (H.L) max(N.L, N.V), Cook-Torrance's N.V): the largest numerator over them is
// sqrt(10001^2)/(8 pi) ~ 398, and 398 / 1e-35 = 4e37 < FLT_MAX, so the result stays finite.
// The reference's floor is 1e-300 (double): they differ only where the exact value is
// above ~4e37, which float cannot hold anyway.
#define SK_MIN_DENOMINATOR 1e-35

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

// normalize that returns `fallback` for the zero vector (H at L = -V, a projection at V = N),
// as the reference's normalize_or_zero: v is first divided by its largest |component|, so a
// tiny but nonzero vector (L + V = 1e-16 for two opposite grazing directions: dot(v, v)
// would underflow below 1e-38) still gets its direction.
vec3 sk_safe_normalize(vec3 v, vec3 fallback) {
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m > 0.0)) return fallback;  // zero (or NaN): no direction
  vec3 s = v / m;                   // largest component +-1: dot(s, s) in [1, 3]
  return s * inversesqrt(dot(s, s));
}

// L + V for the half vector, as the sum of the unit vectors L/|L| + V/|V| to first order in
// the inputs' length error. Unit vectors rounded to float are 1 +- ~3e-8 long (their largest
// component's rounding, while the other components resolve the direction far more finely), and
// near backscatter (L ~ -V) normalize(L + V) would turn that into a direction error of
// e/|L + V| (docs/function-tests.md, "Backscatter"). With e_L = (|L|^2 - 1)/2:
//   L (1 - e_L) + V (1 - e_V) = (1 - (e_L + e_V)/2)(L + V) - (e_L - e_V)/2 (L - V),
// the first part only scales H; and e_L - e_V = (|L|^2 - |V|^2)/2 = (L - V).(L + V)/2 exactly,
// whose float evaluation errs relative to |L + V| (L + V is exact where it cancels): no
// dot(L, L) - 1, whose own rounding (6e-8) is the size of the excess.
vec3 sk_half_sum(vec3 L, vec3 V) {
  vec3 s = L + V;
  vec3 d = L - V;
  return s - (0.25 * dot(d, s)) * d;  // 1 dot, 2 vec mad
}

// normalize(h) for the half vector's h = L + V (sk_half_sum) once N.L > 0 and N.V > 0, where
// N.h = N.L + N.V > 0, so h != 0. Only a |h| below ~3e-19 (L = -V within a few float steps, both
// grazing) would underflow dot(h, h): the floor 1e-37 then returns h scaled up but shorter than 1,
// still along h, with no inf or NaN (h = 0 gives 0). That is the backscatter pole (docs/function-tests.md), where
// no float evaluation resolves the value. sk_safe_normalize's division by the largest component
// (3 abs, 2 max, 1 div more) bought nothing else here.
vec3 sk_half_normalize(vec3 h) { return h * inversesqrt(max(dot(h, h), 1e-37)); }  // 1 dot, 1 rsq

// The lobe rule of Phong and Blinn-Phong (the reference's clamped_pow): max(0, x)^s with
// 0 whenever x <= 0 -- also at s = 0, which defines pow(0, 0) := 0 (the s -> 0+ limit of the
// lobe, and what the fixed pipeline does); x a hair above 1 is cut to 1; s < 0 is raised to 0.
float sk_clamped_pow(float x, float s) {
  if (!(x > 0.0)) return 0.0;  // outside the lobe; also pow of a negative base (NaN on Mesa)
  return pow(min(x, 1.0), max(s, 0.0));
}

// log2(1 - d) for d in [0, 0.25], accurate when d is small and known to full relative precision
// (GLSL has no log1p: log2(1.0 - d) would lose d's low digits in the rounding of 1 - d).
// Series of 2 atanh(z), z = d / (2 - d) <= 1/7 (truncation < 2e-10 relative).
float sk_log2_1m_series(float d) {
  // shadekit-lint: ignore div-by-zero d <= 0.25 by contract (the callers' d > 0.25 test): 2 - d >= 1.75
  float z = d / (2.0 - d);
  float z2 = z * z;
  float p = 1.0 + z2 * (1.0 / 3.0 + z2 * (1.0 / 5.0 + z2 * (1.0 / 7.0 + z2 * (1.0 / 9.0 + z2 * (1.0 / 11.0)))));
  return -2.0 * 1.44269504088896 * z * p;  // log2(1 - d) = -2 atanh(z) / ln 2; 1 div, 7 mad
}

// log2(1 - d) for d in [0, 1): the series up to 0.25; above, 1 - d is exact enough and log2 is
// used directly (1e-30: log2(0) = -inf, then 0 * -inf).
float sk_log2_1m(float d) {
  return d > 0.25 ? log2(max(1.0 - d, 1e-30)) : sk_log2_1m_series(d);
}

// x^s for x = 1 - d in (0, 1], s >= 0, given d = 1 - x accurately (a lobe near its peak,
// where s up to 10000 amplifies any rounding of x by s). exp2(0 * finite) = 1: x^0 = 1.
float sk_pow_1m(float d, float s) { return exp2(s * sk_log2_1m(clamp(d, 0.0, 1.0))); }

// log2(x) given x in (0, 1] and d = 1 - x, each as accurate as the caller has it: near the
// peak (d <= 0.25) from d, elsewhere from x itself, where 1 - d would lose x's digits (at a
// grazing N.H ~ 6e-17, d rounds to 1 and 1 - d to 0). x below FLT_MIN counts as FLT_MIN.
// (A cut at d = 1/32 with a division-free Taylor series of log(1 - d) measured E up to 12.6 on
// llvmpipe, from x's rounding at |R - V| = 1/4: not taken.)
// Not through sk_log2_1m: its own d > 0.25 test is dead here, but a GPU that evaluates both
// sides of a select would pay its log2 as well (llvmpipe: sk_phong 21.0 -> 14.5 Ir/eval).
float sk_log2_x_1m(float x, float d) {
  return d > 0.25 ? log2(max(x, 1.17549435e-38)) : sk_log2_1m_series(max(d, 0.0));
}

// k 2^t for k >= 0, t <= 0, with no separate underflow of 2^t: a lobe's 2^t (exponents in the
// thousands, small roughness off the peak) flushes to 0 below t = -126 where k 2^t may still be a
// normal float (k up to ~1e35 next to the horizon poles). As (k a) a with a = 2^(t/2) <= 1:
// whenever the value k a^2 is a normal float, so is k a (>= k a^2), and so is a (= sqrt(value/k)
// >= 2^-126 for k < 2^126), so nothing flushes early; the price is about one ulp more of relative
// error than k exp2(t) (a is rounded, then squared).
// Below t = -260 the value is under FLT_MIN for every finite k (< 2^128): 0, also for a k that
// overflowed (no 0 * inf).
//   before: exp2(t + log2(k))                      (1 log2 more; log2(0) undefined in GLSL)
//   tried:  exp2(t + c) (k 2^-c), c = 64 when t < -32, an exact shift: 8-9 Ir/eval more than this
//           on llvmpipe (sk_ward 24.0 against 16.0)
float sk_scaled_exp2(float t, float k) {
  float a = exp2(0.5 * t);  // 1 exp2, 3 mul
  float v = (k * a) * a;
  return t > -260.0 ? v : 0.0;
}

// k exp(e) the same way (e <= 0): exp(e) is exp2(e / ln 2) on the GPU anyway.
float sk_scaled_exp(float e, float k) { return sk_scaled_exp2(e * 1.44269504, k); }

// k x^s for k >= 0, x = 1 - d in (0, 1], s >= 0 (sk_log2_x_1m), without the underflow of x^s
// alone (s in the thousands) where k x^s is still a normal float.
float sk_scaled_pow_x_1m(float k, float x, float d, float s) {
  return sk_scaled_exp2(s * sk_log2_x_1m(x, d), k);  // 1 exp2
}

// The lecture's tangent frame t1 = normalize(N x (1,0,0)), t2 = N x t1, made continuous at
// N = +-x (the reference's tangent_frame, tools/reference/common.h):
//   w = smoothstep(0.9, 1, |N.x|),  a = (1 - w, w, 0),  t1 = normalize(N x a),  t2 = N x t1.
// |N.x| <= 0.9: exactly the lecture's frame. At N = +-x: t1 = N x y = +-z, t2 = -y.
// The field vanishes where N is parallel to a(N), N* = +-(0.934559, 0.355809, 0) (hairy
// ball: some point must); there (|N x a|^2 < 1e-24) the frame falls back to N x (0,0,1).
// A zero N gives a zero frame (no NaN).
void sk_tangent_frame(vec3 N, out vec3 t1, out vec3 t2) {
  float w = smoothstep(0.9, 1.0, abs(N.x));
  vec3 c = cross(N, vec3(1.0 - w, w, 0.0));
  if (dot(c, c) < 1e-24) c = cross(N, vec3(0.0, 0.0, 1.0));  // N parallel to a(N): N*
  t1 = sk_safe_normalize(c, vec3(0.0));
  t2 = cross(N, t1);
}

// Frame from a caller-supplied tangent (e.g. a mesh's tangent attribute): t1 = the tangent
// made orthogonal to N (Gram-Schmidt), t2 = N x t1. A tangent along N or zero
// (|t - N (N.t)|^2 < 1e-24 after normalizing) falls back to sk_tangent_frame(N).
void sk_tangent_frame_from_tangent(vec3 N, vec3 tangent, out vec3 t1, out vec3 t2) {
  vec3 t = sk_safe_normalize(tangent, vec3(0.0));
  vec3 p = t - N * dot(N, t);
  if (dot(p, p) < 1e-24) {
    sk_tangent_frame(N, t1, t2);
  } else {
    t1 = normalize(p);
    t2 = cross(N, t1);
  }
}

#endif  // SK_COMMON_GLSL
