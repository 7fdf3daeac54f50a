#version 450 core
out vec4 color;
void main() { color = vec4(undefined_name, 1.0); }
