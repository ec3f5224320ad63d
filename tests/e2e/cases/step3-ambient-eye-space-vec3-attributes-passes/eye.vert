// 3-ambient in eye coordinates: a correct alternative to world space.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelViewMatrix;
uniform mat3 u_NormalViewMatrix;
uniform vec4 u_LightPosEye;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
attribute vec3 a_Position;
attribute vec3 a_Normal;
varying vec3 v_Color;
void main() {
  vec4 position = vec4(a_Position, 1.0);
  gl_Position = u_MvpMatrix * position;
  vec4 positionEye = u_ModelViewMatrix * position;
  vec3 n = normalize(u_NormalViewMatrix * a_Normal);
  vec3 l = normalize(u_LightPosEye.xyz - positionEye.xyz);
  v_Color = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(n, l), 0.0);
}
