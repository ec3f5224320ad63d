// Two lamps from a struct array, each lamp's sum written over three lines.
// The second lamp's diffuse term reuses the first lamp's direction.
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[2];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  vec3 towardsA = normalize(u_LampSet[0].pos - v_Position);
  vec3 towardsB = normalize(u_LampSet[1].pos - v_Position);
  vec3 mirrorA = reflect(-towardsA, normal);
  vec3 mirrorB = reflect(-towardsB, normal);
  vec3 lampA = u_LampSet[0].ambi * u_MatlSet[0].ambi
             + u_LampSet[0].diff * u_MatlSet[0].diff * max(dot(normal, towardsA), 0.0)
             + u_LampSet[0].spec * u_MatlSet[0].spec * pow(max(dot(mirrorA, eyeDirection), 0.0), u_MatlSet[0].shiny);
  vec3 lampB = u_LampSet[1].ambi * u_MatlSet[0].ambi
             + u_LampSet[1].diff * u_MatlSet[0].diff * max(dot(normal, towardsA), 0.0)
             + u_LampSet[1].spec * u_MatlSet[0].spec * pow(max(dot(mirrorB, eyeDirection), 0.0), u_MatlSet[0].shiny);
  gl_FragColor = vec4(u_MatlSet[0].emit + lampA + lampB, 1.0);
}
