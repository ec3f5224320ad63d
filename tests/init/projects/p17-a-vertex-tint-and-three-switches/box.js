// One box draws the tinted sphere; the page fills a_Colr1 with white and
// the three menus set shadeMode (0 per pixel, 1 per vertex), lightMode
// (0 half vector, 1 reflected ray) and texMode (1 multiplies the checker).
function TintBox() {
  this.VERT_SRC = `
precision highp float;
precision highp int;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
attribute vec4 a_Pos1;
attribute vec4 a_Norm1;
attribute vec4 a_Colr1;
attribute vec2 a_uv1;
uniform LampT u_LampSet[2];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
uniform int shadeMode;
uniform int lightMode;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
varying vec4 v_Pos;
varying vec3 v_Norm;
varying vec4 v_Tint;
varying vec3 v_Lit;
varying vec2 v_uv;

float shine(vec3 N, vec3 L, vec3 V) {
  float s = 0.0;
  if (lightMode == 0) s = max(dot(normalize(L + V), N), 0.0);
  if (lightMode == 1) s = max(dot(reflect(-L, N), V), 0.0);
  return pow(s, u_MatlSet[0].shiny);
}

void main() {
  gl_Position = u_MvpMatrix * a_Pos1;
  v_Pos = u_ModelMatrix * a_Pos1;
  v_Norm = normalize(vec3(u_NormalMatrix * a_Norm1));
  v_Tint = a_Colr1;
  v_uv = a_uv1;
  v_Lit = vec3(0.0);
  if (shadeMode == 1) {
    vec3 V = normalize(u_eyePosWorld - v_Pos.xyz);
    vec3 sum = u_MatlSet[0].emit;
    for (int i = 0; i < 2; i++) {
      vec3 L = normalize(u_LampSet[i].pos - v_Pos.xyz);
      float nDotL = max(dot(v_Norm, L), 0.0);
      sum += u_LampSet[i].ambi * u_MatlSet[0].ambi
           + u_LampSet[i].diff * u_MatlSet[0].diff * nDotL
           + u_LampSet[i].spec * u_MatlSet[0].spec * shine(v_Norm, L, V);
    }
    v_Lit = sum;
  }
}`;

  this.FRAG_SRC = `
precision highp float;
precision highp int;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; float shiny; };
uniform LampT u_LampSet[2];
uniform MatlT u_MatlSet[1];
uniform vec3 u_eyePosWorld;
uniform int shadeMode;
uniform int lightMode;
uniform int texMode;
uniform sampler2D u_Checker;
varying vec4 v_Pos;
varying vec3 v_Norm;
varying vec4 v_Tint;
varying vec3 v_Lit;
varying vec2 v_uv;

float shine(vec3 N, vec3 L, vec3 V) {
  float s = 0.0;
  if (lightMode == 0) s = max(dot(normalize(L + V), N), 0.0);
  if (lightMode == 1) {
    vec3 C = N * dot(N, L);
    s = max(dot(C + C - L, V), 0.0);
  }
  return pow(s, u_MatlSet[0].shiny);
}

void main() {
  vec3 lit = v_Lit;
  if (shadeMode == 0) {
    vec3 N = normalize(v_Norm);
    vec3 V = normalize(u_eyePosWorld - v_Pos.xyz);
    lit = u_MatlSet[0].emit;
    for (int i = 0; i < 2; i++) {
      vec3 L = normalize(u_LampSet[i].pos - v_Pos.xyz);
      lit += u_LampSet[i].ambi * u_MatlSet[0].ambi
           + u_LampSet[i].diff * u_MatlSet[0].diff * max(dot(N, L), 0.0)
           + u_LampSet[i].spec * u_MatlSet[0].spec * shine(N, L, V);
    }
  }
  vec4 colour = vec4(lit * v_Tint.rgb, 1.0);
  if (texMode == 1) colour *= texture2D(u_Checker, v_uv);
  gl_FragColor = colour;
}`;
}
