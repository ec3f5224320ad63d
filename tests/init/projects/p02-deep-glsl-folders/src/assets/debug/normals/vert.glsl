// Debug view: the model-space normal as a colour.
attribute vec4 a_Position;
attribute vec3 a_Normal;
uniform mat4 u_MvpMatrix;
varying vec3 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Color = (a_Normal + vec3(1.0)) * 0.5;
}
