// Gouraud with the highlight gated by N·L, flat names; the test is the wrong
// way round, so the highlight is added only where it is 0.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;
uniform vec3 u_Ka, u_Kd, u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Colr;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 worldPos = vec3(u_ModelMatrix * a_Position);
  vec3 N = normalize(vec3(u_NormalMatrix * a_Normal));
  vec3 L = normalize(u_Lamp0Pos - worldPos);
  vec3 V = normalize(u_eyePosWorld - worldPos);
  float lambert = dot(N, L);
  vec3 col = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(lambert, 0.0);
  if (lambert <= 0.0) {
    vec3 R = reflect(-L, N);
    col += u_Lamp0Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  }
  v_Colr = vec4(col, 1.0);
}
