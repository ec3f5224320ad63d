precision mediump float;
varying vec4 v_Color;
float webgl_gain = 1.0;
void main() {
  gl_FragData[1] = v_Color * webgl_gain;
}
