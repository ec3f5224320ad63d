precision mediump float;
varying vec4 v_Color;
void main() {
  vec3 a = u_missing;
  float b = vec3(1.0);
  gl_FragColor = v_Color * undefinedThing;
}
