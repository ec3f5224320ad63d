precision mediump float;
uniform vec3 u_colors[2];
uniform int u_which;
varying vec4 v_Color;
void main() {
  gl_FragColor = vec4(u_colors[u_which], 1.0) * v_Color;
}
