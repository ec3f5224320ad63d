precision mediump float;
varying vec4 v_Color;
void main() {
  vec3 x = v_Color.xyz
  gl_FragColor = vec4(y, 1.0);
  gl_FragColor = u_missing;
}
