precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
uniform LampT u_LampSet[2];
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
  vec3 sum = u_Ke;
  for (int i = 0; i < 2; i++) {
    vec3 L = normalize(u_LampSet[i].pos - v_Pos);
    vec3 lampDiffuse = u_LampSet[i].diff * u_Kd * max(dot(N, L), 0.0);
    vec3 R = reflect(-L, N);
    // the mistake: the lamp's specular colour Is left out
    vec3 lampSpecular = u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
    sum += u_LampSet[i].ambi * u_Ka + lampDiffuse + lampSpecular;
  }
  gl_FragColor = vec4(sum, 1.0);
}
