precision mediump float;
// Comments may hold any character: é, ü, ∑.
varying vec4 v_Color;
void main() {
  vec4 lumière = v_Color;
  gl_FragColor = lumière;
}
