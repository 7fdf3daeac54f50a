#version 450 core
layout(location = 0) in vec4 sk_Vertex;
uniform mat4 sk_ModelViewProjectionMatrix;
void main() { gl_Position = sk_ModelViewProjectionMatrix * sk_Vertex; }
