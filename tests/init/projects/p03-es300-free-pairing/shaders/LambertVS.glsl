#version 300 es
// Per-vertex Lambert.
in vec4 a_position;
in vec4 a_normal;
uniform mat4 u_mvpMatrix;
uniform mat4 u_modelMatrix;
uniform mat4 u_normalMatrix;
uniform vec3 u_lightPosition;
uniform vec3 u_Id;
uniform vec3 u_Kd;
out vec3 v_color;
void main() {
  gl_Position = u_mvpMatrix * a_position;
  vec3 pos = vec3(u_modelMatrix * a_position);
  vec3 N = normalize(vec3(u_normalMatrix * a_normal));
  vec3 L = normalize(u_lightPosition - pos);
  v_color = u_Id * u_Kd * max(dot(N, L), 0.0);
}
