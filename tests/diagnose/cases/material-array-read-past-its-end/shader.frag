precision highp float;
struct Lamp { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; float isLit; };
struct Surface { vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform Lamp u_LampSet[2];
uniform Surface u_MatlSet[1];
uniform vec3 u_eyePosWorld;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  vec3 N = normalize(v_Norm);
  vec3 V = normalize(u_eyePosWorld - v_Pos);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < 2; i++) {
    vec3 L = normalize(u_LampSet[i].pos - v_Pos);
    float nDotH = max(dot(N, normalize(L + V)), 0.0);
    // the mistake: u_MatlSet has one element, and i runs to 1
    float shine = pow(nDotH, u_MatlSet[i].shiny);
    vec3 lit = u_LampSet[i].ambi * u_MatlSet[0].ambi + u_LampSet[i].diff * u_MatlSet[0].diff * max(dot(N, L), 0.0) + u_LampSet[i].spec * u_MatlSet[0].spec * shine;
    sum += lit * u_LampSet[i].isLit;
  }
  gl_FragColor = vec4(sum, 1.0);
}
