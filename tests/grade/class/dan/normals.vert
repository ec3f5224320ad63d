// Step 1 (normals as colours): the colour is (N + 1) / 2, per vertex.
uniform mat4 u_MvpMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 shown = (a_Normal.xyz + 1.0) * 0.5;
  v_Color = vec4(shown, 1.0);
}
