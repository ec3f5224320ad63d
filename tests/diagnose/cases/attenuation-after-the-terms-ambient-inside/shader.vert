// Per-pixel lighting: hand on the world-space position and normal.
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
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
}
