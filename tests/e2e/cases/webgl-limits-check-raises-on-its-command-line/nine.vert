// Step 1, passing eight more vec4 varyings than it needs (a debugging
// channel per quantity): nine in all, one past what WebGL 1 guarantees.
uniform mat4 u_MvpMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;
varying vec4 v_Extra0;
varying vec4 v_Extra1;
varying vec4 v_Extra2;
varying vec4 v_Extra3;
varying vec4 v_Extra4;
varying vec4 v_Extra5;
varying vec4 v_Extra6;
varying vec4 v_Extra7;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Color = vec4(0.5 * (a_Normal.xyz + vec3(1.0, 1.0, 1.0)), 1.0);
  v_Extra0 = a_Normal;
  v_Extra1 = a_Normal;
  v_Extra2 = a_Normal;
  v_Extra3 = a_Normal;
  v_Extra4 = a_Normal;
  v_Extra5 = a_Normal;
  v_Extra6 = a_Normal;
  v_Extra7 = a_Normal;
}
