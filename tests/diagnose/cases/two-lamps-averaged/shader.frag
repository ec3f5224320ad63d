// Two lamps with flat names, each lit on its own; the two are averaged.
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
  vec3 L0 = normalize(u_Lamp0Pos - v_Position);
  vec3 L1 = normalize(u_Lamp1Pos - v_Position);
  vec3 lamp0 = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L0), 0.0)
             + u_Lamp0Spec * u_Ks * pow(max(dot(reflect(-L0, N), V), 0.0), u_Kshiny);
  vec3 lamp1 = u_Lamp1Amb * u_Ka + u_Lamp1Diff * u_Kd * max(dot(N, L1), 0.0)
             + u_Lamp1Spec * u_Ks * pow(max(dot(reflect(-L1, N), V), 0.0), u_Kshiny);
  gl_FragColor = vec4(u_Ke + (lamp0 + lamp1) * 0.5, 1.0);
}
