precision highp float;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff;
uniform vec3 u_Ka, u_Kd;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  vec3 N = normalize(v_Normal);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < 1; ++i) {
    vec3 L = normalize(u_Lamp0Pos - v_Position);
    sum += u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0);
  }
  for (int k = 1; k > 0; --k) sum *= 1.0;
  gl_FragColor = vec4(sum, 1.0);
}
