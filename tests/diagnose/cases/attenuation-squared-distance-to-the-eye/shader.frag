// Inverse-square falloff in the lamp-struct style; the distance squared is
// taken to the eye.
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
  vec3 eyeVec = u_eyePosWorld - v_Position;
  float distSq = dot(eyeVec, eyeVec);
  vec3 eyeDirection = normalize(eyeVec);
  vec3 reflected = reflect(-lightDirection, normal);
  float nDotL = max(dot(lightDirection, normal), 0.0);
  float rDotV = max(dot(reflected, eyeDirection), 0.0);
  vec3 lit = u_LampSet[0].diff * u_MatlSet[0].diff * nDotL
           + u_LampSet[0].spec * u_MatlSet[0].spec * pow(rDotV, u_MatlSet[0].shiny);
  gl_FragColor = vec4(u_MatlSet[0].emit + u_LampSet[0].ambi * u_MatlSet[0].ambi + lit / distSq, 1.0);
}
