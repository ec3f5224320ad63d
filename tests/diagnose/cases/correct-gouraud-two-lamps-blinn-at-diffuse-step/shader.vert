attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_eyePosWorld;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Lamp1Pos;
uniform vec3 u_Lamp1Amb;
uniform vec3 u_Lamp1Diff;
uniform vec3 u_Lamp1Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
varying vec4 v_Colr;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 pos = (u_ModelMatrix * a_Position).xyz;
  vec3 norm = normalize((u_NormalMatrix * a_Normal).xyz);
  vec3 toEye = normalize(u_eyePosWorld - pos);
  vec3 toLamp0 = normalize(u_Lamp0Pos - pos);
  vec3 toLamp1 = normalize(u_Lamp1Pos - pos);
  vec3 half0 = normalize(toLamp0 + toEye);
  vec3 half1 = normalize(toLamp1 + toEye);
  vec3 lit = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(norm, toLamp0), 0.0)
           + u_Lamp0Spec * u_Ks * pow(max(dot(norm, half0), 0.0), u_Kshiny)
           + u_Lamp1Amb * u_Ka + u_Lamp1Diff * u_Kd * max(dot(norm, toLamp1), 0.0)
           + u_Lamp1Spec * u_Ks * pow(max(dot(norm, half1), 0.0), u_Kshiny);
  v_Colr = vec4(lit, 1.0);
}
