// Phong highlight, lamp and material structs; the material's specular colour
// slipped inside the power, so Ks^Se all but removes it.
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[1];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDirection = normalize(u_LampSet[0].pos - v_Position);
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  vec3 reflected = reflect(-lightDirection, normal);
  float nDotL = max(dot(normal, lightDirection), 0.0);
  float rDotV = max(dot(reflected, eyeDirection), 0.0);
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].diff * nDotL;
  vec3 speculr = u_LampSet[0].spec * pow(u_MatlSet[0].spec * rDotV, vec3(u_MatlSet[0].shiny));
  gl_FragColor = vec4(ambient + diffuse + speculr, 1.0);
}
