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
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 R = reflect(-L, N);
  float diffuse = max(dot(N, L), 0.0);
  // The clamp is outside: pow sees R·V < 0 on the far side of the highlight.
  float specular = max(pow(dot(R, V), u_Kshiny), 0.0);
  vec3 colour = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * diffuse + u_Lamp0Spec * u_Ks * specular;
  gl_FragColor = vec4(colour, 1.0);
}
