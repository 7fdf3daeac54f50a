// Toon shading (the lecture's toonShading): Lambert's cosine quantized to four levels.
#pragma once
#include "reference/common.h"

namespace sk::ref {

// The lecture's step function, strict '>' comparisons:
//   i > 0.95 -> 1.0;  i > 0.5 -> 0.6;  i > 0.25 -> 0.4;  else 0.0.
// Exactly at a threshold the lower level applies (0.95 -> 0.6, 0.5 -> 0.4, 0.25 -> 0.0).
// The thresholds are the double values of the decimal literals; the GLSL float literals
// differ from them by < 1 float ulp, so GPU tests keep away from the edges except in the
// dedicated +-1 ulp cases.
double toon_level(double intensity);

// toon_level(max(0, N.L)). Hard cases: N.L <= 0 -> 0.0; N.L slightly above 1 -> 1.0.
double toon(const dvec3& N, const dvec3& L);

}  // namespace sk::ref
