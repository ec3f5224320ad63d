// Per-pixel Phong in world space; the normal matrix is declared, and the
// normal is handed on without it.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = vec3(a_Normal);
}
