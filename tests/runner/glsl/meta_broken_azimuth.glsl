// Defect for rotation_about_n: the azimuth difference taken from eye-space x and y instead of
// the tangent plane of N. Right only for N = z; otherwise it changes when L and V rotate
// together about N.
#define PLANTED_COS_DPHI(N, L, V, pl, pv) cos(atan(L.y, L.x) - atan(V.y, V.x))
#include "meta_bodies.glsl"
