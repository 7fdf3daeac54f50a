// Defect for mirror: cos(delta phi) + 0.5 sin(delta phi), a signed azimuth (the triple
// product N.(pl x pv)). Rotating L and V together about N leaves it unchanged; a mirror
// through a plane containing N flips the sign of the sine.
#define PLANTED_COS_DPHI(N, L, V, pl, pv)                                                  \
  clamp(dot(sk_safe_normalize(pv, vec3(0.0)), sk_safe_normalize(pl, vec3(0.0))) +          \
            0.5 * dot(N, cross(sk_safe_normalize(pl, vec3(0.0)), sk_safe_normalize(pv, vec3(0.0)))), \
        -1.0, 1.0)
#include "meta_bodies.glsl"
