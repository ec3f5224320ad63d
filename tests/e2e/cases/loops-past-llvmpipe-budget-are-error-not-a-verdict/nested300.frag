precision mediump float;
varying vec4 v_Color;
void main() {
  float acc = 0.0;
  for (int i = 0; i < 300; i++) {
    for (int j = 0; j < 300; j++) {
      acc += 1.0 / 63000.0;
    }
  }
  gl_FragColor = vec4(v_Color.rgb * acc, 1.0);
}
