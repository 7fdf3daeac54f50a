// A function every backend evaluates to exactly 0.5 (the fake browser's answer too), for the
// browser backend's protocol tests (protocol_test.sh).
#ifndef SK_PROBE_HALF_GLSL
#define SK_PROBE_HALF_GLSL
float sk_probe_half(float x) { return 0.5 + 0.0 * x; }
#endif
