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
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  // left from trying attenuation: computed, then never used
  float lampRange = sqrt(pow(u_Lamp0Pos.x, 2.0) + pow(u_Lamp0Pos.y, 2.0) + pow(u_Lamp0Pos.z, 2.0));
  float fade = 1.0 / (1.0 + 0.0 * lampRange);
  vec3 N = normalize(v_Norm);
  vec3 L = normalize(u_Lamp0Pos - v_Pos);
  vec3 V = normalize(u_eyePosWorld - v_Pos);
  vec3 R = reflect(-L, N);
  vec3 colour = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0)
              + u_Lamp0Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  gl_FragColor = vec4(colour, 1.0);
}
