precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
uniform vec3 u_eyePosWorld;
uniform LampT u_LampSet[2];
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  vec3 norm = normalize(v_Norm);
  vec3 lampOffset = u_LampSet[0].pos - vec3(1.0);
  vec3 toEye = normalize(u_eyePosWorld - v_Pos);
  vec3 toLamp0 = normalize(u_LampSet[0].pos - v_Pos);
  float nDotL0 = max(dot(norm, toLamp0), 0.0);
  // the mistake: the highlight raised from N·L, not from R·V
  float shine0 = pow(nDotL0, u_Kshiny);
  vec3 lit = u_LampSet[0].ambi * u_Ka + u_LampSet[0].diff * u_Kd * nDotL0 + u_LampSet[0].spec * u_Ks * shine0;
  gl_FragColor = vec4(lit, 1.0);
}
