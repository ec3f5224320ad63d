precision highp float;
uniform vec3 u_LightPosition;
uniform vec3 u_Ia;
uniform vec3 u_Id;
uniform vec3 u_Is;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_EyePos;
varying vec3 v_WorldPos;
varying vec3 v_WorldNormal;

void main() {
  vec3 N = normalize(v_WorldNormal);
  vec3 L = normalize(u_LightPosition - v_WorldPos);
  vec3 V = normalize(u_EyePos - v_WorldPos);
  vec3 R = reflect(-L, N);
  float diff = max(dot(N, L), 0.0);
  float spec = pow(max(dot(R, V), 0.0), u_Kshiny);
  vec3 color = u_Ia * u_Ka + u_Id * u_Kd * diff + u_Is * u_Ks * spec;
  gl_FragColor = vec4(color, 1.0);
}
