// The classic models: Lambert diffuse, Phong and Blinn-Phong specular.
// Each returns the geometric factor (the spec's I without M * rho).
#pragma once
#include "reference/common.h"

namespace sk::ref {

// max(0, x)^s with the package's pow rule: 0 whenever x <= 0, for every s >= 0.
// That defines pow(0, 0) := 0 (C's pow would say 1): at s = 0 the lobe is 1 where its
// cosine is positive and 0 elsewhere -- the s -> 0+ limit of max(0, x)^s, and what the
// fixed pipeline does (specular only when N.H > 0; D3D's `lit` likewise). s < 0 is outside
// the domain and is raised to 0.
double clamped_pow(double x, double s);

// Lambert (1760): max(0, N.L).
// Hard cases: N.L <= 0 (back-facing light, grazing) -> 0. V is unused.
double lambert(const dvec3& N, const dvec3& L);

// Phong (1975): max(0, R.V)^s with R = reflect(-L, N); 0 when N.L <= 0.
// Hard cases: N.L <= 0 -> 0; R.V <= 0 -> 0 (pow rule, also at s = 0); R.V slightly above 1
// cannot happen after the clamp to [0, 1]; s = 10000 underflows smoothly to 0 off the peak.
// V below the horizon is not excluded (the spec only gates on N.L).
double phong(const dvec3& N, const dvec3& L, const dvec3& V, double shininess);

// Blinn (1977): max(0, N.H)^s; 0 when N.L <= 0.
// Hard cases: N.L <= 0 -> 0; L = -V (H undefined, zero vector) -> N.H = 0 -> 0 by the pow
// rule; N.H <= 0 (viewer far below the horizon) -> 0.
double blinn_phong(const dvec3& N, const dvec3& L, const dvec3& V, double shininess);

}  // namespace sk::ref
