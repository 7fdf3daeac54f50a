#ifndef HANG_GLSL
#define HANG_GLSL

// A function that takes far longer than any watchdog timeout on a large draw: llvmpipe ends
// any one loop after 65536 iterations, so a truly infinite loop cannot be written for it;
// 65536 dependent sin() per pixel over a million pixels is minutes of work instead.
float never_returns(float x) {
  float y = x;
  for (int i = 0; i < 100000000; ++i) y = sin(y) * 1.5 + 0.5;
  return y;
}

float half_of(float x) { return x * 0.5; }

#endif
