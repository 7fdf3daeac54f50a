#include "errmap/colour.h"

#include <algorithm>
#include <cmath>

namespace sk::errmap {

namespace {

struct Stop {
  double at;  // position on the scale
  Rgb rgb;
};

// Linear interpolation in sRGB between the stops (sorted by `at`), clamped at both ends.
template <std::size_t N>
Rgb ramp(const Stop (&stops)[N], double x) {
  if (x <= stops[0].at) return stops[0].rgb;
  for (std::size_t i = 1; i < N; ++i) {
    if (x > stops[i].at) continue;
    const double t = (x - stops[i - 1].at) / (stops[i].at - stops[i - 1].at);
    Rgb out{};
    for (std::size_t c = 0; c < 3; ++c)
      out[c] = static_cast<std::uint8_t>(
          std::lround(stops[i - 1].rgb[c] + t * (stops[i].rgb[c] - stops[i - 1].rgb[c])));
    return out;
  }
  return stops[N - 1].rgb;
}

const double kLogTolerance = std::log10(kETolerance);

// Up to E = 16: dark blue to pale cyan (as good as float inputs allow, or nearly).
const Stop kCool[] = {{kLogEMin, {20, 12, 70}}, {0.0, {40, 90, 170}}, {kLogTolerance, {170, 225, 235}}};
// Above 16: yellow through orange to dark red at 1e4.
const Stop kWarm[] = {{kLogTolerance, {255, 225, 40}}, {2.5, {240, 120, 20}}, {kLogEMax, {150, 0, 20}}};
// The value: dark purple to pale yellow (0 at the bottom, 1 at the top of the span).
const Stop kValue[] = {{0.0, {45, 10, 80}}, {0.4, {150, 45, 120}}, {0.75, {240, 130, 50}}, {1.0, {255, 245, 190}}};

}  // namespace

Rgb e_colour(double E) {
  if (!(E <= 1e300)) return kNotFinite;  // inf, NaN
  if (E > kETolerance) return ramp(kWarm, std::log10(E));
  return ramp(kCool, E > 0 ? std::log10(E) : kLogEMin);
}

Rgb value_colour(double v, int top) {
  if (std::isnan(v) || v < 0 || std::isinf(v)) return kNotFinite;
  if (v == 0) return kZeroValue;
  return ramp(kValue, (std::log10(v) - (top - kValueDecades)) / kValueDecades);
}

int top_decade(double max_value) {
  if (!(max_value > 0) || std::isinf(max_value)) return 0;
  int t = static_cast<int>(std::ceil(std::log10(max_value)));
  if (std::pow(10.0, t - 1) >= max_value) --t;  // log10 rounded up across an exact power
  return t;
}

}  // namespace sk::errmap
