// A planted sk_lambert with a real defect: 1e-5 too large everywhere (about 80 ulps where
// N.L is of order 1), far beyond what the rounding of N and L can cause.
#ifndef PLANTED_LAMBERT_OFF_GLSL
#define PLANTED_LAMBERT_OFF_GLSL

float sk_lambert(vec3 N, vec3 L) { return max(dot(N, L), 0.0) * 1.00001; }

#endif
