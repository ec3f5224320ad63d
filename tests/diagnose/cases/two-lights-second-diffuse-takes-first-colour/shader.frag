// Two lamps written out one after the other; the second lamp's lines were
// copied from the first, and its diffuse term kept u_Lamp0Diff.
precision highp float;
uniform vec3 u_Lamp0Pos;     // world space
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

void main() {
  vec3 N = normalize(v_Normal);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 L0 = normalize(u_Lamp0Pos - v_Position);
  vec3 R0 = reflect(-L0, N);
  vec3 L1 = normalize(u_Lamp1Pos - v_Position);
  vec3 R1 = reflect(-L1, N);
  vec3 c = u_Ke;
  c += u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L0), 0.0) + u_Lamp0Spec * u_Ks * pow(max(dot(R0, V), 0.0), u_Kshiny);
  c += u_Lamp1Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L1), 0.0) + u_Lamp1Spec * u_Ks * pow(max(dot(R1, V), 0.0), u_Kshiny);
  gl_FragColor = vec4(c, 1.0);
}
