uniform mat3 u_MvpMatrix;
attribute vec3 a_Position;
attribute vec3 a_Normal;
varying vec4 v_Color;
void main() {
  gl_Position = vec4(u_MvpMatrix * a_Position, 1.0);
  v_Color = vec4(0.5 * (a_Normal + 1.0), 1.0);
}
