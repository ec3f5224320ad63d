// Two lamps, flat names, one helper per lamp; combined with max, not added.
precision highp float;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;
uniform vec3 u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Diff, u_Lamp1Spec;
uniform vec3 u_Ke, u_Ka, u_Kd, u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

vec3 lamp(vec3 pos, vec3 amb, vec3 diff, vec3 spec, vec3 N, vec3 V) {
  vec3 L = normalize(pos - v_Position);
  vec3 R = reflect(-L, N);
  return amb * u_Ka + diff * u_Kd * max(dot(N, L), 0.0) + spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
}

void main() {
  vec3 N = normalize(v_Normal);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 first = lamp(u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec, N, V);
  vec3 second = lamp(u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Diff, u_Lamp1Spec, N, V);
  vec3 both = max(first, second);
  gl_FragColor = vec4(u_Ke + both, 1.0);
}
