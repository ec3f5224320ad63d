precision mediump float;
uniform vec3 u_eyePosWorld;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Lamp1Pos;
uniform vec3 u_Lamp1Amb;
uniform vec3 u_Lamp1Diff;
uniform vec3 u_Lamp1Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  vec3 N = normalize(v_Norm);
  vec3 toEye = normalize(u_eyePosWorld - v_Pos);
  vec3 toLamp0 = normalize(u_Lamp0Pos - v_Pos);
  vec3 toLamp1 = normalize(u_Lamp1Pos - v_Pos);
  float diffuse0 = max(dot(N, toLamp0), 0.0);
  float diffuse1 = max(dot(N, toLamp1), 0.0);
  // the mistake: reflect() wants the incoming direction, −L
  vec3 reflected0 = reflect(toLamp0, N);
  vec3 reflected1 = reflect(toLamp1, N);
  float shine0 = pow(max(dot(reflected0, toEye), 0.0), u_Kshiny);
  float shine1 = pow(max(dot(reflected1, toEye), 0.0), u_Kshiny);
  vec3 colour = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * diffuse0 + u_Lamp0Spec * u_Ks * shine0
              + u_Lamp1Amb * u_Ka + u_Lamp1Diff * u_Kd * diffuse1 + u_Lamp1Spec * u_Ks * shine1;
  gl_FragColor = vec4(colour, 1.0);
}
