// Lights each vertex as well, for the per-vertex menu entry.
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
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform float u_shadeSel;
varying vec3 v_Pos;
varying vec3 v_Norm;
varying vec3 v_Lit;
varying float v_shadeSel;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Pos = (u_ModelMatrix * a_Position).xyz;
  v_Norm = normalize((u_NormalMatrix * a_Normal).xyz);
  v_shadeSel = u_shadeSel;
  vec3 L = normalize(u_Lamp0Pos - v_Pos);
  vec3 V = normalize(u_eyePosWorld - v_Pos);
  vec3 R = reflect(-L, v_Norm);
  v_Lit = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(v_Norm, L), 0.0)
        + u_Lamp0Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
}
