// The number of lights is put into the fragment shader by the page.
var VSHADER = `
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
}`;

var FSHADER = `
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
uniform LampT u_LampSet[LAMP_COUNT];
uniform vec3 u_Ke, u_Ka, u_Kd, u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;
vec3 lampTerm(LampT lamp, vec3 N, vec3 V) {
  vec3 L = normalize(lamp.pos - v_Position);
  float nDotL = max(dot(N, L), 0.0);
  float rDotV = max(dot(reflect(-L, N), V), 0.0);
  return lamp.ambi * u_Ka + lamp.diff * u_Kd * nDotL + lamp.spec * u_Ks * pow(rDotV, u_Kshiny);
}
void main() {
  vec3 N = normalize(v_Normal);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 sum = u_Ke;
  for (int i = 0; i < LAMP_COUNT; i++) sum += lampTerm(u_LampSet[i], N, V);
  gl_FragColor = vec4(sum, 1.0);
}`;

function compile(gl, lights) {
  return FSHADER.replace(/LAMP_COUNT/g, String(lights.length));
}
