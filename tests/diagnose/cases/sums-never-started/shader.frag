precision highp float;
struct Lamp { vec3 pos; vec3 amb; vec3 diff; vec3 spec; };
uniform Lamp u_LampSet[2];
uniform vec3 u_Ke;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  vec3 N = normalize(v_Norm);
  vec3 V = normalize(u_eyePosWorld - v_Pos);
  // the mistake: the three sums are declared but never set to 0
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  for (int i = 0; i < 2; i++) {
    vec3 L = normalize(u_LampSet[i].pos - v_Pos);
    vec3 R = reflect(-L, N);
    ambient += u_LampSet[i].amb * u_Ka;
    diffuse += u_LampSet[i].diff * u_Kd * max(dot(N, L), 0.0);
    specular += u_LampSet[i].spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  }
  gl_FragColor = vec4(u_Ke + ambient + diffuse + specular, 1.0);
}
