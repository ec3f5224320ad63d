precision mediump float;
uniform float u_gain;
varying vec4 v_Color;
void main() {
  gl_FragColor = v_Color * u_gain;
}
