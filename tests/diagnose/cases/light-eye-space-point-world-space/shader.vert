// Step 2: N·L as grey, per vertex. The light is sent in eye coordinates,
// but the point is only taken to world space.
uniform mat4 u_ProjMatrix;
uniform mat4 u_ViewMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;   // eye space: inverse transpose of view * model
uniform vec3 u_LightPosEye;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying float v_Grey;

void main() {
  vec4 worldPoint = u_ModelMatrix * a_Position;
  vec3 normalEye = normalize((u_NormalMatrix * a_Normal).xyz);
  vec3 toLight = normalize(u_LightPosEye - worldPoint.xyz);
  v_Grey = max(dot(normalEye, toLight), 0.0);
  gl_Position = u_ProjMatrix * u_ViewMatrix * worldPoint;
}
