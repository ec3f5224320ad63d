// Inverse-square falloff with flat lamp names; only the specular line got
// the falloff.
precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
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
  vec3 lampVec = u_Lamp0Pos - v_Position;
  float dist2 = dot(lampVec, lampVec);
  vec3 L = normalize(lampVec);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 H = reflect(-L, N);
  float shine = pow(max(dot(H, V), 0.0), u_Kshiny);
  vec3 ambient = u_Lamp0Amb * u_Ka;
  vec3 diffuse = u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0);
  vec3 specular = u_Lamp0Spec * u_Ks * shine / dist2;
  gl_FragColor = vec4(u_Ke + ambient + diffuse + specular, 1.0);
}
