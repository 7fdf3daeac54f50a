// Gouraud shading, fragment stage: the interpolated vertex colour.
SK_VARYING vec4 v_color;

void main() { SK_FRAG_COLOR = v_color; }
