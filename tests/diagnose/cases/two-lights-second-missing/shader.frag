precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Lamp1Pos;
uniform vec3 u_Lamp1Amb;
uniform vec3 u_Lamp1Diff;
uniform vec3 u_Lamp1Spec;
uniform vec3 u_Ke;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

vec3 oneLamp(vec3 pos, vec3 Ia, vec3 Id, vec3 Is, vec3 N, vec3 V) {
  vec3 L = normalize(pos - v_Position);
  vec3 R = reflect(-L, N);
  float nDotL = max(dot(N, L), 0.0);
  float rDotV = max(dot(R, V), 0.0);
  return Ia * u_Ka + Id * u_Kd * nDotL + Is * u_Ks * pow(rDotV, u_Kshiny);
}

void main() {
  vec3 N = normalize(v_Normal);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 colour = u_Ke;
  colour += oneLamp(u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec, N, V);
  gl_FragColor = vec4(colour, 1.0);
}
