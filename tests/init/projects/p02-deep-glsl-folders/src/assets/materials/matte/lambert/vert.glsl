// Matte: Lambert diffuse and ambient per vertex.
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_LightPosition;
uniform vec3 u_Ia;
uniform vec3 u_Id;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
varying vec3 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 worldPos = (u_ModelMatrix * a_Position).xyz;
  vec3 N = normalize((u_NormalMatrix * a_Normal).xyz);
  vec3 L = normalize(u_LightPosition - worldPos);
  v_Color = u_Ia * u_Ka + u_Id * u_Kd * max(dot(N, L), 0.0);
}
