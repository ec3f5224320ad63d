struct Lamp { vec3 pos; vec3 amb; vec3 diff; vec3 spec; };
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform Lamp u_LampSet[2];
uniform vec3 u_Ka;
uniform vec3 u_Kd;
varying vec4 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 P = (u_ModelMatrix * a_Position).xyz;
  vec3 N = normalize((u_NormalMatrix * a_Normal).xyz);
  // the mistake: neither sum is given a start value
  vec3 ambient;
  vec3 diffuse;
  for (int i = 0; i < 2; i++) {
    vec3 L = normalize(u_LampSet[i].pos - P);
    ambient += u_LampSet[i].amb * u_Ka;
    diffuse += u_LampSet[i].diff * u_Kd * max(dot(N, L), 0.0);
  }
  v_Color = vec4(ambient + diffuse, 1.0);
}
