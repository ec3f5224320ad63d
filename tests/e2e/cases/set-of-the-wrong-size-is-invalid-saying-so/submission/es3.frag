#version 300 es
precision highp float;
in vec3 colour;
out vec4 fragColour;
void main() { fragColour = vec4(colour, 1.0); }
