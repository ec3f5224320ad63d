precision highp float;
uniform vec3 u_Lamp0Pos;     // world space
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec4 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position.xyz);
  vec3 V = normalize(u_eyePosWorld - v_Position.xyz);
  vec3 R = reflect(-L, N);
  float nDotL = max(dot(N, L), 0.0);
  float rDotV = max(dot(R, V), 0.0);
  vec3 colour = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * nDotL + u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny);
  gl_FragColor = vec4(colour, 1.0);
}
