// Phong built up in one variable: emissive and ambient first, then the
// lamp's diffuse and specular added; the glow is added once more at the end.
precision highp float;
uniform vec3 u_Lamp0Pos;     // world space
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ke;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 R = reflect(-L, N);
  vec3 shade = u_Ke + u_Lamp0Amb * u_Ka;
  shade += u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0);
  shade += u_Lamp0Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  gl_FragColor = vec4(shade + u_Ke, 1.0);
}
