// Planted copies of sk_lambert for the runner's E tests (they bind the registry's double
// reference by name): the exact form and a fast variant measured against it.
#ifndef PLANTED_LAMBERT_GLSL
#define PLANTED_LAMBERT_GLSL

float sk_lambert(vec3 N, vec3 L) { return max(dot(N, L), 0.0); }

// The same value through a different expression (no reference of its own).
float lambert_variant(vec3 N, vec3 L) { return max(N.z * L.z + (N.x * L.x + N.y * L.y), 0.0); }

#endif
