// A comment before the version line is allowed.
#version 100
precision mediump float;
varying vec4 v_Color;
void main() {
  gl_FragColor = v_Colr;
}
