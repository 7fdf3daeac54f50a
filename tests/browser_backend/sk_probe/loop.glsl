// A loop whose bound is a parameter: GLSL ES 1.00 Appendix A forbids it, WebGL 1 (ANGLE)
// enforces it, glslang and Mesa accept it. The browser backend must fail the job with ANGLE's
// compile log, read back to this line (real_chromium_test.sh).
#ifndef SK_PROBE_LOOP_GLSL
#define SK_PROBE_LOOP_GLSL
float sk_probe_loop(float x) {
  float s = 0.0;
  for (float i = 0.0; i < x; i += 1.0) s += i;
  return s;
}
#endif
