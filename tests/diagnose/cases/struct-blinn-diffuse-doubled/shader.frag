// Blinn-Phong, course starter style: lamp and material structs.
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[1];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

vec3 blinnPhong(vec3 normal, vec3 lightDirection, vec3 eyeDirection) {
  vec3 H = normalize(lightDirection + eyeDirection);
  float nDotL = max(dot(lightDirection, normal), 0.0);
  float nDotH = max(dot(normal, H), 0.0);
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].diff * nDotL;
  vec3 speculr = u_LampSet[0].spec * u_MatlSet[0].spec * pow(nDotH, u_MatlSet[0].shiny);
  return ambient + 2.0 * diffuse + speculr;
}

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDirection = normalize(u_LampSet[0].pos - v_Position);
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  gl_FragColor = vec4(u_MatlSet[0].emit + blinnPhong(normal, lightDirection, eyeDirection), 1.0);
}
