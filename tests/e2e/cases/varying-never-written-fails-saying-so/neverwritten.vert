uniform mat4 u_MvpMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;
varying vec4 v_Other;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Other = a_Normal;
}
