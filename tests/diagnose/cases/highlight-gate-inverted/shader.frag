precision mediump float;
varying vec4 v_Colr;
void main() {
  gl_FragColor = v_Colr;
}
