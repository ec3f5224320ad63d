// Step 3, Gouraud diffuse: Kd·Id·max(0, N·L) per vertex; shadows entirely black.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;   // inverse transpose of the model matrix
uniform vec3 u_Lamp0Pos;       // world coordinates
uniform vec3 u_Lamp0Diff;      // Id
uniform vec3 u_Kd;             // Kd

attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 positionWorld = vec3(u_ModelMatrix * a_Position);
  vec3 normal = normalize(vec3(u_NormalMatrix * a_Normal));
  vec3 lightDirection = normalize(u_Lamp0Pos - positionWorld);
  float nDotL = max(dot(normal, lightDirection), 0.0);
  v_Color = vec4(u_Kd * u_Lamp0Diff * nDotL, 1.0);
}
