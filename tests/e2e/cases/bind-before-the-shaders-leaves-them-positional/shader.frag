// Attenuated Phong: OpenGL's min(1, 1/(c1 + c2 d + c3 d^2)) on diffuse and specular.
precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Lamp0Att;     // c1, c2, c3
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
  vec3 toLight = u_Lamp0Pos - v_Position;
  float d = length(toLight);
  vec3 L = toLight / d;
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 R = reflect(-L, N);
  float nDotL = max(dot(N, L), 0.0);
  float rDotV = max(dot(R, V), 0.0);
  float att = min(1.0, 1.0 / (u_Lamp0Att.x + u_Lamp0Att.y * d + u_Lamp0Att.z * d * d));
  vec3 colour = u_Ke + u_Lamp0Amb * u_Ka;
  colour += att * u_Lamp0Diff * u_Kd * nDotL;
  colour += att * u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny);
  gl_FragColor = vec4(colour, 1.0);
}
