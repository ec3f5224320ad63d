precision highp float;
uniform vec3 u_Lamp0Pos;
uniform float u_Ia;   // white lights: one intensity each
uniform float u_Id;
uniform float u_Is;
uniform vec3 u_Ka, u_Kd, u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 R = reflect(-L, N);
  vec3 colour = u_Ia * u_Ka + u_Id * u_Kd * max(dot(N, L), 0.0) + u_Is * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  gl_FragColor = vec4(colour, 1.0);
}
