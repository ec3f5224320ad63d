// Position and normal in world space; the normal made unit per pixel only.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = (u_ModelMatrix * a_Position).xyz;
  v_Normal = (u_NormalMatrix * a_Normal).xyz;
}
