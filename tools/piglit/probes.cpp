// Probe comparisons (piglit_probe_rect_rgb / _rgba semantics on an RGBA8 framebuffer).
#include "piglit/probes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sk::piglit::detail {

namespace {

std::string channels_str(const float* v, int n) {
  std::string s;
  for (int c = 0; c < n; ++c) s += fmt::format("{}{:f}", c ? " " : "", v[c]);
  return s;
}

}  // namespace

std::string probe_rect(const Image& img, int x, int y, int w, int h, const float* expected,
                       int channels, const float tolerance[4]) {
  if (w <= 0 || h <= 0) return {};
  int x0 = std::max(0, x), y0 = std::max(0, y);
  int x1 = std::min(img.width, x + w), y1 = std::min(img.height, y + h);
  if (x0 >= x1 || y0 >= y1)
    return fmt::format("Probe region ({}, {}, {}, {}) lies outside the {}x{} window", x, y, w,
                       h, img.width, img.height);
  for (int j = y0; j < y1; ++j) {
    for (int i = x0; i < x1; ++i) {
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(j) * img.width + i) * 4];
      float observed[4];
      for (int c = 0; c < 4; ++c) observed[c] = p[c] / 255.0f;
      for (int c = 0; c < channels; ++c) {
        if (std::fabs(observed[c] - expected[c]) > tolerance[c]) {
          return fmt::format("Probe color at ({},{})\n  Expected: {}\n  Observed: {}", i, j,
                             channels_str(expected, channels), channels_str(observed, channels));
        }
      }
    }
  }
  return {};
}

}  // namespace sk::piglit::detail
