// Two lamps with flat names, one running sum.
precision highp float;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;
uniform vec3 u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Diff, u_Lamp1Spec;
uniform vec3 u_Ke, u_Ka, u_Kd, u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 N = normalize(v_Normal);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 sum = u_Ke;
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 R = reflect(-L, N);
  sum += u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0) + u_Lamp0Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  L = normalize(u_Lamp1Pos - v_Position);
  R = reflect(-L, N);
  sum = u_Lamp1Amb * u_Ka + u_Lamp1Diff * u_Kd * max(dot(N, L), 0.0) + u_Lamp1Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  gl_FragColor = vec4(sum, 1.0);
}
