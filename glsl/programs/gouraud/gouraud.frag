// Gouraud shading, fragment stage: the interpolated vertex colour. Alpha is the material's,
// read here rather than interpolated: a constant carried through a varying comes back off by
// an ulp wherever the driver does not notice it is constant (Mesa flattens it for a loose
// uniform, not for a uniform-block member).
SK_VARYING vec3 v_color;

void main() { SK_FRAG_COLOR = vec4(v_color, SK_FRONT_MATERIAL.diffuse.a); }
