precision highp float;
uniform vec3 u_LightPos;
uniform vec3 u_eyePosWorld;
uniform vec3 u_Ia;
uniform vec3 u_Id;
uniform vec3 u_Is;
uniform vec3 Ka;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float u_shiny;
varying vec3 v_WorldPos;
varying vec3 v_WorldNormal;

void main() {
  vec3 n = normalize(v_WorldNormal);
  vec3 toLight = normalize(u_LightPos - v_WorldPos);
  vec3 toEye = normalize(v_WorldPos - u_eyePosWorld);
  vec3 mirror = reflect(-toLight, n);
  float lambert = max(dot(n, toLight), 0.0);
  float shine = pow(max(dot(mirror, toEye), 0.0), u_shiny);
  vec3 rgb = u_Ia * Ka + u_Id * Kd * lambert + u_Is * Ks * shine;
  gl_FragColor = vec4(rgb, 1.0);
}
