#version 100 // not 300 es
precision mediump float; /* é in a comment */ // ∑ here too
varying vec4 v_Color;
void main() { vec4 lumière = v_Color; gl_FragColor = lumière; }
