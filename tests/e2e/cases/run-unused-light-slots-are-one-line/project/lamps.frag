precision mediump float;
varying vec3 v_Colour;
void main() {
  gl_FragColor = vec4(v_Colour, 1.0);
}
