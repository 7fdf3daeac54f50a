// Defect for swap_brdf: Ward's max(0, N.L)/sqrt((N.L)(N.V)) written as N.L/sqrt(N.V) (the
// sqrt(N.L) of the denominator forgotten): f/(N.L) is no longer symmetric in L and V.
#define PLANTED_WARD_COSINES(cos_l, cos_v) (cos_l / sqrt(cos_v))
#include "meta_bodies.glsl"
