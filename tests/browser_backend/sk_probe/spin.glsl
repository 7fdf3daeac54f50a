// A function that never returns for x > 0 (y runs up to +inf, and inf > 0 stays true): the
// browser backend must give up on it after --timeout and end the browser (real_chromium_test.sh).
#ifndef SK_PROBE_SPIN_GLSL
#define SK_PROBE_SPIN_GLSL
float sk_probe_spin(float x) {
  float y = x;
  while (y > 0.0) y = y * 2.0 + 1.0;
  return y;
}
#endif
