// Phong highlight coloured by the diffuse reflectance.
precision highp float;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;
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
  float cosAlpha = max(dot(R, V), 0.0);
  vec3 colour = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0);
  vec3 shine = u_Lamp0Spec * u_Kd * pow(cosAlpha, u_Kshiny);
  gl_FragColor = vec4(colour + shine, 1.0);
}
