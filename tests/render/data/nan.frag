#version 450 core
// A planted NaN: sqrt of a negative uniform (undefined in GLSL; Mesa returns NaN), with a
// positive u_value the same shader renders a finite image.
uniform float u_value;
out vec4 color;
void main() { color = vec4(0.5, sqrt(u_value), 0.5, 1.0); }
