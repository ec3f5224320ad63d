// One program, three shading modes chosen by u_Mode:
//   0 = Phong shading, Phong highlights; 1 = Phong shading, Blinn highlights;
//   2 = Gouraud (everything per vertex).
const VSHADER = `
precision highp float;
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
uniform highp int u_Mode;
attribute vec4 a_Position;
attribute vec4 a_Normal;
attribute vec4 a_Color;
varying vec3 v_Position;
varying vec3 v_Normal;
varying vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
  v_Color = vec4(0.0) * a_Color;   // keeps a_Color active for the JS side
  if (u_Mode == 2) {
    vec3 L = normalize(u_Lamp0Pos - v_Position);
    vec3 V = normalize(u_eyePosWorld - v_Position);
    vec3 R = reflect(-L, v_Normal);
    float nDotL = max(dot(v_Normal, L), 0.0);
    float rDotV = max(dot(R, V), 0.0);
    v_Color = vec4(u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * nDotL + u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny), 1.0);
  }
}`;

const FSHADER = `
precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
uniform highp int u_Mode;
varying vec3 v_Position;
varying vec3 v_Normal;
varying vec4 v_Color;
void main() {
  if (u_Mode == 2) {
    gl_FragColor = v_Color;
    return;
  }
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  float nDotL = max(dot(N, L), 0.0);
  float s;
  if (u_Mode == 1) s = max(dot(N, normalize(L + V)), 0.0);
  else s = max(dot(reflect(-L, N), V), 0.0);
  vec3 c = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * nDotL + u_Lamp0Spec * u_Ks * pow(s, u_Kshiny);
  gl_FragColor = vec4(c, 1.0);
}`;

function main() {
  const gl = document.getElementById('webgl').getContext('webgl');
  initShaders(gl, VSHADER, FSHADER);
}
