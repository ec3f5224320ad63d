uniform mat4 u_MvpMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position
  v_Color = vec4(0.5 * a_Normal.xyz + 0.5, 1.0);
}
