// Diffuse and ambient, lamp and material structs; the diffuse line was
// copied from the ambient one and kept the material's ambient colour.
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[1];
uniform MatlT u_MatlSet[1];
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDirection = normalize(u_LampSet[0].pos - v_Position);
  float nDotL = max(dot(lightDirection, normal), 0.0);
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].ambi * nDotL;
  gl_FragColor = vec4(ambient + diffuse, 1.0);
}
