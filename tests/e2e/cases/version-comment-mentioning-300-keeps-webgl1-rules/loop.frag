#version 100 // not 300 es
precision mediump float;
varying vec4 v_Color;
uniform int u_n;
void main() {
  vec4 c = vec4(0.0);
  for (int i = 0; i < u_n; i++) { c += v_Color; }
  gl_FragColor = c;
}
