// Emissive step, lamp and material structs; the glow line took the diffuse field.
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
  vec3 glow = u_MatlSet[0].diff;
  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;
  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].diff * max(dot(lightDirection, normal), 0.0);
  vec3 specular = u_LampSet[0].spec * u_MatlSet[0].spec * pow(max(dot(reflected, eyeDirection), 0.0), u_MatlSet[0].shiny);
  gl_FragColor = vec4(glow + ambient + diffuse + specular, 1.0);
}
