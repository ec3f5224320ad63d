// Phong shading, vertex stage: hand the world-space position and normal to
// the fragment shader as varyings; all lighting happens per pixel.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;   // inverse transpose of the model matrix
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_Position;       // world coordinates
varying vec3 v_Normal;         // world coordinates, unit at each vertex

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
}
