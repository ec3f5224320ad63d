// Gouraud: the whole lighting sum per vertex, interpolated as a colour.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Colr;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec4 vertPos = u_ModelMatrix * a_Position;
  vec3 N = normalize(vec3(u_NormalMatrix * a_Normal));
  vec3 L = normalize(u_Lamp0Pos - vertPos.xyz);
  vec3 V = normalize(u_eyePosWorld - vertPos.xyz);
  float nDotL = max(dot(N, L), 0.0);
  vec3 R = reflect(-L, N);
  float rDotV = max(dot(R, V), 0.0);
  vec3 ambient = u_Lamp0Amb * u_Ka;
  vec3 diffuse = u_Lamp0Diff * u_Kd * nDotL;
  vec3 specular = u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny);
  v_Colr = vec4(ambient + diffuse + 3.0 * specular, 1.0);
}
