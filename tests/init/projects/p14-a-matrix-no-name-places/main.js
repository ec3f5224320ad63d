// Lab 4: Phong shading. The model matrix goes in as u_objectToWorld.
const VS = `
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_objectToWorld;
uniform mat4 u_NormalMatrix;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_objectToWorld * a_Position);
  v_Normal = vec3(u_NormalMatrix * a_Normal);
}`;

const FS = `
precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  vec3 n = normalize(v_Normal);
  vec3 l = normalize(u_Lamp0Pos - v_Position);
  vec3 v = normalize(u_eyePosWorld - v_Position);
  vec3 r = reflect(-l, n);
  vec3 lit = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(n, l), 0.0);
  lit += u_Lamp0Spec * u_Ks * pow(max(dot(r, v), 0.0), u_Kshiny);
  gl_FragColor = vec4(lit, 1.0);
}`;
