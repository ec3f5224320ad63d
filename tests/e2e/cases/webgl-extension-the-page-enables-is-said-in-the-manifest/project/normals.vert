// Step 1: do the surface-normal attributes arrive at the vertex shader?
// Show each vertex's normal as a colour, (N + (1,1,1)) / 2, and let the
// rasteriser interpolate it (Gouraud).
uniform mat4 u_MvpMatrix;   // projection * view * model
attribute vec4 a_Position;  // model space
attribute vec4 a_Normal;    // model space, w = 0
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Color = vec4(0.5 * (a_Normal.xyz + vec3(1.0, 1.0, 1.0)), 1.0);
}
