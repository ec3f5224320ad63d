// Gouraud ambient and diffuse with flat lamp names, the colour per vertex.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Colr;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 P = vec3(u_ModelMatrix * a_Position);
  vec3 N = normalize(vec3(u_NormalMatrix * a_Normal));
  vec3 L = normalize(u_Lamp0Pos - P);
  float lambert = max(dot(N, L), 0.0);
  vec3 ambient = u_Lamp0Diff * u_Ka;
  vec3 diffuse = u_Lamp0Diff * u_Kd * lambert;
  v_Colr = vec4(ambient + diffuse, 1.0);
}
