precision mediump float;
varying vec4 v_Color;
void main() {
  float k = 0.0;
  while (k < 1.0) { k += 0.5; }
  gl_FragColor = v_Color * k;
}
