uniform mat4 u_MvpMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_Shade;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Shade = 0.5 * a_Normal.xyz + vec3(0.5);
}
