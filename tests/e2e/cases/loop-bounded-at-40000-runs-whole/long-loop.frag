// Step 1, with the colour scaled by a count that reaches 1 only if every
// one of 40000 iterations runs: as in a browser.
precision mediump float;
varying vec4 v_Color;
void main() {
  float whole = 0.0;
  for (int i = 0; i < 40000; i++) {
    whole += 1.0 / 40000.0;
  }
  gl_FragColor = vec4(v_Color.rgb * whole, 1.0);
}
