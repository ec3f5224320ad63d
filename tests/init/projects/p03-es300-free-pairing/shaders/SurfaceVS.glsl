#version 300 es
// Hands world-space position and normal to any per-pixel fragment shader.
in vec4 a_position;
in vec4 a_normal;
uniform mat4 u_mvpMatrix;
uniform mat4 u_modelMatrix;
uniform mat4 u_normalMatrix;
out vec3 v_worldPos;
out vec3 v_worldNormal;
void main() {
  gl_Position = u_mvpMatrix * a_position;
  v_worldPos = vec3(u_modelMatrix * a_position);
  v_worldNormal = normalize(vec3(u_normalMatrix * a_normal));
}
