// Phong vertex stage transforming the normal as a point: w = 1 picks up the translation.
// (Otherwise the bundled phong.vert; the line numbers are kept.)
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
  v_Normal = normalize(vec3(u_ModelMatrix * vec4(a_Normal.xyz, 1.0)));
}
