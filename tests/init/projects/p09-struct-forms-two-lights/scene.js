// Two lamps in an array of structs, the material a single struct.
class SphereProgram {
  constructor() {
    this.vsSource = `
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
varying vec4 v_Position;
varying vec4 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = u_ModelMatrix * a_Position;
  v_Normal = u_NormalMatrix * vec4(a_Normal.xyz, 0.0);
}`;
    this.fsSource = `
precision highp float;
struct Light { vec3 pos; vec3 Ia; vec3 Id; vec3 Is; };
struct Material { vec3 Ke; vec3 Ka; vec3 Kd; vec3 Ks; float Kshiny; };
uniform Light u_lights[2];
uniform Material u_material;
uniform vec3 u_eyePos;
varying vec4 v_Position;
varying vec4 v_Normal;
void main() {
  vec3 N = normalize(v_Normal.xyz);
  vec3 V = normalize(u_eyePos - v_Position.xyz);
  vec3 sum = u_material.Ke;
  for (int i = 0; i < 2; i++) {
    vec3 L = normalize(u_lights[i].pos - v_Position.xyz);
    vec3 R = reflect(-L, N);
    sum += u_lights[i].Ia * u_material.Ka
         + u_lights[i].Id * u_material.Kd * max(dot(N, L), 0.0)
         + u_lights[i].Is * u_material.Ks * pow(max(dot(R, V), 0.0), u_material.Kshiny);
  }
  gl_FragColor = vec4(sum, 1.0);
}`;
  }
}
