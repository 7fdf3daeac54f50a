// shadekit/lambert.glsl: Lambert's diffuse term (lecture: "Iluminacao padrao do pipeline").
//   sk_lambert(N, L) = max(0, N.L)
// N, L unit vectors. Light below the horizon gives 0 (the clamp of the lecture's L.N).
// The caller multiplies by M_d * rho_d.
#ifndef SK_LAMBERT_GLSL
#define SK_LAMBERT_GLSL

#include "common.glsl"
#include "geometry.glsl"

float sk_lambert_g(sk_geometry g) { return max(g.nl, 0.0); }

float sk_lambert(vec3 N, vec3 L) { return max(dot(N, L), 0.0); }

#endif  // SK_LAMBERT_GLSL
