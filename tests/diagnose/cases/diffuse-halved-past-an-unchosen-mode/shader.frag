precision mediump float;
uniform vec3 u_eyePosWorld;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform int u_isBlinn;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  vec3 N = normalize(v_Norm);
  vec3 L = normalize(u_Lamp0Pos - v_Pos);
  vec3 V = normalize(u_eyePosWorld - v_Pos);
  float shine = 0.0;
  if (u_isBlinn == 1) {
    vec3 halfway = normalize(L + V);
    shine = pow(max(dot(N, halfway), 0.0), u_Kshiny);
  } else {
    vec3 mirrored = reflect(-L, N);
    shine = pow(max(dot(mirrored, V), 0.0), u_Kshiny);
  }
  // the mistake: half of the diffuse term
  vec3 diffuse = 0.5 * u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0);
  vec3 colour = u_Lamp0Amb * u_Ka + diffuse + u_Lamp0Spec * u_Ks * shine;
  gl_FragColor = vec4(colour, 1.0);
}
