// Attenuated Phong, lamp and material structs: the distance is kept
// squared, and that square goes where OpenGL's rule asks for d.
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; vec3 falloff; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[1];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lampVec = u_LampSet[0].pos - v_Position;
  float distSq = dot(lampVec, lampVec);
  vec3 lightDirection = normalize(lampVec);
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  vec3 k = u_LampSet[0].falloff;
  float falloff = min(1.0, 1.0 / (k.x + k.y * distSq + k.z * distSq * distSq));
  vec3 reflected = reflect(-lightDirection, normal);
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = falloff * u_LampSet[0].diff * u_MatlSet[0].diff * max(dot(lightDirection, normal), 0.0);
  vec3 speculr = falloff * u_LampSet[0].spec * u_MatlSet[0].spec * pow(max(dot(reflected, eyeDirection), 0.0), u_MatlSet[0].shiny);
  gl_FragColor = vec4(u_MatlSet[0].emit + ambient + diffuse + speculr, 1.0);
}
