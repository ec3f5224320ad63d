attribute vec4 a_Position;
uniform mat4 u_MvpMatrix;
varying vec3 v_Normal;
void main() { gl_Position = u_MvpMatrix * a_Position; v_Normal = a_Position.xyz; }
