precision mediump float;
varying vec4 v_Color;
void main() {
  float a = 0.0;
  for (int i = 0; i < 30000; i++) a += 1.0 / 90000.0;
  for (int i = 0; i < 30000; i++) a += 1.0 / 90000.0;
  for (int i = 0; i < 30000; i++) a += 1.0 / 90000.0;
  gl_FragColor = vec4(v_Color.rgb * a, 1.0);
}
