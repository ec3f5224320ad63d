// Step 5: the sum over two lights (a fixed lamp and a head-light), each
// with ambient, diffuse and Phong specular; Ke counted once.
precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Lamp1Pos;
uniform vec3 u_Lamp1Amb;
uniform vec3 u_Lamp1Diff;
uniform vec3 u_Lamp1Spec;
uniform vec3 u_Ke;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

vec3 lamp(vec3 lampPos, vec3 ia, vec3 id, vec3 is, vec3 normal, vec3 eyeDirection) {
  vec3 lightDirection = normalize(lampPos - v_Position);
  float nDotL = max(dot(normal, lightDirection), 0.0);
  vec3 reflected = reflect(-lightDirection, normal);
  float rDotV = max(dot(reflected, eyeDirection), 0.0);
  return ia * u_Ka + id * u_Kd * nDotL + is * u_Ks * pow(rDotV, u_Kshiny);
}

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  vec3 colour = u_Ke;
  colour += lamp(u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec, normal, eyeDirection);
  colour += lamp(u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Diff, u_Lamp1Spec, normal, eyeDirection);
  gl_FragColor = vec4(colour, 1.0);
}
