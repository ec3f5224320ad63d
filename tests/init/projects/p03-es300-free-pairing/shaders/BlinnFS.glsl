#version 300 es
precision highp float;
uniform vec3 u_lightPosition;
uniform vec3 u_cameraPosition;
uniform vec3 u_Ia;
uniform vec3 u_Id;
uniform vec3 u_Is;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
in vec3 v_worldPos;
in vec3 v_worldNormal;
out vec4 fragColor;
void main() {
  vec3 N = normalize(v_worldNormal);
  vec3 L = normalize(u_lightPosition - v_worldPos);
  vec3 V = normalize(u_cameraPosition - v_worldPos);
  vec3 halfway = (L + V) / length(L + V);
  float lambert = max(dot(N, L), 0.0);
  float blinn = pow(max(dot(N, halfway), 0.0), u_Kshiny);
  fragColor = vec4(u_Ia * u_Ka + u_Id * u_Kd * lambert + u_Is * u_Ks * blinn, 1.0);
}
