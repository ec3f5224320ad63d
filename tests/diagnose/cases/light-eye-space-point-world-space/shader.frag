precision mediump float;
varying float v_Grey;
void main() {
  gl_FragColor = vec4(v_Grey, v_Grey, v_Grey, 1.0);
}
