// Step 1 in the WebGL Programming Guide's names: the normal attribute
// written straight into the colour, without (N + 1) / 2.
attribute vec4 a_Position;
attribute vec3 a_Normal;
uniform mat4 u_MvpMatrix;
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 n = normalize(a_Normal);
  v_Color = vec4(n, 1.0);
}
