// The fixed colour scales of the error maps (docs/errmap.md): log10 E from 1e-1 to 1e4, cool
// colours up to E = 16 (the suite's tolerance) and warm ones above it, so every cell over 16
// stands out; the value in log10 over eight decades below the map's largest value. Special
// cells have colours of their own: outside the hemisphere, non-finite E, a value of 0.
#pragma once
#include <array>
#include <cstdint>

namespace sk::errmap {

using Rgb = std::array<std::uint8_t, 3>;

constexpr double kLogEMin = -1.0, kLogEMax = 4.0;   // the E scale: 1e-1 .. 1e4
constexpr double kETolerance = 16.0;                 // the break of the E scale
constexpr int kValueDecades = 8;                     // the value scale's span

constexpr Rgb kOutside{128, 128, 128};   // L or V on or below the horizon
constexpr Rgb kNotFinite{255, 0, 255};   // E infinite or NaN (a GPU NaN, a finite GPU value at a pole)
constexpr Rgb kZeroValue{0, 0, 0};       // a value of exactly 0 inside the hemisphere

// E (>= 0, finite) on the scale: E <= 1e-1 (0 included) gets the bottom colour, E >= 1e4 the
// top one; continuous in log10 E except for the jump at E = 16.
Rgb e_colour(double E);

// A value on the scale [10^(top - kValueDecades), 10^top]: below it (but above 0) the bottom
// colour, 0 kZeroValue; negative or NaN values kNotFinite.
Rgb value_colour(double v, int top_decade);

// The smallest integer decade t with 10^t >= max_value (0 when max_value <= 0).
int top_decade(double max_value);

}  // namespace sk::errmap
