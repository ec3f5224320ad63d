precision mediump float;
varying vec4 v_Color;
void main() {
  if (v_Color.a > 0.5) discard;  // alpha is always 1: every fragment goes
  gl_FragColor = v_Color;
}
