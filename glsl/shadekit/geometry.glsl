// shadekit/geometry.glsl: the per-light geometry every model starts from, computed once.
// In the spirit of Filament's per-pixel parameters: a diffuse and a specular term of the same
// light would otherwise each form N.L, N.V and the half vector. Each model has an entry point on
// it beside its (N, L, V) one, sk_<model>_g(g, ...), and the (N, L, V) form is that entry point
// on sk_make_geometry(N, L, V): the two give the same bits (tests/functions/light_forms.toml).
//   g.N, g.L, g.V   the inputs (unit vectors, as every model takes them)
//   g.nl, g.nv      N.L and N.V, not clamped
//   g.h             sk_half_sum(L, V): L + V of the unit vectors the inputs round, not normalized
//   g.hn            N.h (= N.L + N.V to rounding)
//   g.h_len         |h| = 2 H.V = 2 H.L
// Fields a program's models never read cost nothing: the compiler removes them.
#ifndef SK_GEOMETRY_GLSL
#define SK_GEOMETRY_GLSL

#include "common.glsl"

struct sk_geometry {
  vec3 N;
  vec3 L;
  vec3 V;
  float nl;
  float nv;
  vec3 h;
  float hn;
  float h_len;
};

sk_geometry sk_make_geometry(vec3 N, vec3 L, vec3 V) {
  vec3 h = sk_half_sum(L, V);
  return sk_geometry(N, L, V, dot(N, L), dot(N, V), h, dot(N, h), length(h));  // 4 dot, 1 sqrt
}

#endif  // SK_GEOMETRY_GLSL
