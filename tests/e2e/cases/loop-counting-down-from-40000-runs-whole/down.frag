// Step 1, scaled by a count that reaches 1 only if all 40000 iterations run.
precision mediump float;
varying vec4 v_Color;
void main() {
  float a = 0.0;
  for (int i = 40000; i > 0; i--) a += 1.0 / 40000.0;
  gl_FragColor = vec4(v_Color.rgb * a, 1.0);
}
