// Blinn-Phong with lamp and material structs; the half-way vector is taken
// as L − V, so the highlight turns away from the viewer.
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[1];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

vec3 shade(vec3 normal, vec3 lightDirection, vec3 eyeDirection) {
  vec3 halfway = normalize(lightDirection - eyeDirection);
  float nDotL = max(dot(normal, lightDirection), 0.0);
  float nDotH = max(dot(normal, halfway), 0.0);
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].diff * nDotL;
  vec3 speculr = u_LampSet[0].spec * u_MatlSet[0].spec * pow(nDotH, u_MatlSet[0].shiny);
  return u_MatlSet[0].emit + ambient + diffuse + speculr;
}

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDirection = normalize(u_LampSet[0].pos - v_Position);
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  gl_FragColor = vec4(shade(normal, lightDirection, eyeDirection), 1.0);
}
