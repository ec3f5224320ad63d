uniform mat4 u_MvpMatrix;
uniform mat3 u_NormalMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 n = normalize(u_NormalMatrix * a_Normal.xyz);
  v_Color = vec4(0.5 * (n + 1.0), 1.0);
}
