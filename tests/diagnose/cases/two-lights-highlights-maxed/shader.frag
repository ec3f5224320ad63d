// Two lamps from a struct array, Blinn-Phong; the highlights combined with
// max "so they never add up past white".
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
  vec3 eyeDir = normalize(u_eyePosWorld - v_Position);
  vec3 l0 = normalize(u_LampSet[0].pos - v_Position);
  vec3 l1 = normalize(u_LampSet[1].pos - v_Position);
  vec3 h0 = normalize(l0 + eyeDir);
  vec3 h1 = normalize(l1 + eyeDir);
  vec3 base = u_MatlSet[0].emit + (u_LampSet[0].ambi + u_LampSet[1].ambi) * u_MatlSet[0].ambi
            + u_LampSet[0].diff * u_MatlSet[0].diff * max(dot(normal, l0), 0.0)
            + u_LampSet[1].diff * u_MatlSet[0].diff * max(dot(normal, l1), 0.0);
  vec3 shine0 = u_LampSet[0].spec * u_MatlSet[0].spec * pow(max(dot(normal, h0), 0.0), u_MatlSet[0].shiny);
  vec3 shine1 = u_LampSet[1].spec * u_MatlSet[0].spec * pow(max(dot(normal, h1), 0.0), u_MatlSet[0].shiny);
  vec3 shine = max(shine0, shine1);
  gl_FragColor = vec4(base + shine, 1.0);
}
