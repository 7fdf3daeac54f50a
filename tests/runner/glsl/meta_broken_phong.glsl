// Defect for normalization: Phong's lobe as the textbook pow(R.V, s). 1 - R.V then carries
// the inputs' length error (|V| = 1 + e gives R.V off by e), which s = 10000 amplifies to a
// relative 1e4 e; the package's |R - V|^2 / 2 keeps it a relative e. The contract (unit
// inputs, to float precision) is broken by an ulp of normalization.
#define PLANTED_PHONG_LOBE(R, V, s) sk_clamped_pow(dot(R, V), s)
#include "meta_bodies.glsl"
