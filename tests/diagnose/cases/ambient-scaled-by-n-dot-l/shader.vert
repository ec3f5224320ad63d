uniform mat4 u_ModelMatrix;
uniform mat4 u_ViewMatrix;
uniform mat4 u_ProjMatrix;
uniform mat4 u_NormalMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_WorldPos;
varying vec3 v_WorldNormal;

void main() {
  vec4 world = u_ModelMatrix * a_Position;
  v_WorldPos = world.xyz;
  v_WorldNormal = (u_NormalMatrix * a_Normal).xyz;
  gl_Position = u_ProjMatrix * u_ViewMatrix * world;
}
