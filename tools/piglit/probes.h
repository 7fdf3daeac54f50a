// Probe comparisons on an RGBA8 readback, with piglit's tolerance rule and messages.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sk::piglit::detail {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 at the bottom (GL order)
};

// Compares every pixel of the rectangle (clipped to the image) against `expected`
// (channels 3 or 4) as floats (byte / 255), failing when |observed - expected| > tolerance.
// Returns "" on a match, else piglit's message for the first mismatching pixel:
// "Probe color at (x,y)\n  Expected: r g b a\n  Observed: r g b a".
std::string probe_rect(const Image& img, int x, int y, int w, int h, const float* expected,
                       int channels, const float tolerance[4]);

}  // namespace sk::piglit::detail
