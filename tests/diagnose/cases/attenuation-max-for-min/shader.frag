// Attenuated Phong, course starter style: lamp and material structs. The
// falloff takes max(1, …) where OpenGL's rule is min(1, …), so it is 1
// wherever the lecture's Att is below 1.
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
  float lampDist = length(lampVec);
  vec3 lightDirection = lampVec / lampDist;
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  vec3 k = u_LampSet[0].falloff;
  float falloff = max(1.0, 1.0 / (k.x + k.y * lampDist + k.z * lampDist * lampDist));
  vec3 reflected = reflect(-lightDirection, normal);
  float nDotL = max(dot(lightDirection, normal), 0.0);
  float rDotV = max(dot(reflected, eyeDirection), 0.0);
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = falloff * u_LampSet[0].diff * u_MatlSet[0].diff * nDotL;
  vec3 speculr = falloff * u_LampSet[0].spec * u_MatlSet[0].spec * pow(rDotV, u_MatlSet[0].shiny);
  gl_FragColor = vec4(u_MatlSet[0].emit + ambient + diffuse + speculr, 1.0);
}
