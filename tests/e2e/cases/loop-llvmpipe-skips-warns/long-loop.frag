precision highp float;
varying vec4 v_Color;
void main() {
  vec4 c = v_Color;
  for (int i = 0; i < 40000; i++) {
    c = fract(c * 1.0001 + 0.1);
  }
  gl_FragColor = c;
}
