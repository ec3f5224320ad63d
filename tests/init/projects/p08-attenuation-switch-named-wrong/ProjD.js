// Project D: attenuation modes. (The uniform is called u_ShadingMode for
// history; it picks the distance fall-off.)
function VBObox1() {
  this.VERT_SRC = 'uniform mat4 u_MvpMatrix;\n' +
    'uniform mat4 u_ModelMatrix;\n' + 'uniform mat4 u_NormalMatrix;\n' +
    'attribute vec4 a_Position;\n' + 'attribute vec4 a_Normal;\n' +
    'varying vec3 v_Position; varying vec3 v_Normal;\n' +
    'void main() {\n' +
    '  gl_Position = u_MvpMatrix * a_Position;\n' +
    '  v_Position = (u_ModelMatrix * a_Position).xyz;\n' +
    '  v_Normal = normalize((u_NormalMatrix * a_Normal).xyz);\n' +
    '}\n';
  this.FRAG_SRC = 'precision highp float;\n' +
    'uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;\n' +
    'uniform vec3 u_Ke, u_Ka, u_Kd, u_Ks;\n' +
    'uniform float u_Kshiny;\n' +
    'uniform vec3 u_eyePosWorld;\n' +
    'uniform int u_ShadingMode;\n' +   // 0: none, 1: 1/d, 2: 1/d^2
    'varying vec3 v_Position; varying vec3 v_Normal;\n' +
    'void main() {\n' +
    '  vec3 N = normalize(v_Normal);\n' +
    '  vec3 toLamp = u_Lamp0Pos - v_Position;\n' +
    '  float d = length(toLamp);\n' +
    '  vec3 L = toLamp / d;\n' +
    '  vec3 V = normalize(u_eyePosWorld - v_Position);\n' +
    '  float att = 1.0;\n' +
    '  if (u_ShadingMode == 1) { att = 1.0 / d; }\n' +
    '  else if (u_ShadingMode == 2) { att = 1.0 / (d * d); }\n' +
    '  float nDotL = max(dot(N, L), 0.0);\n' +
    '  float rDotV = max(dot(reflect(-L, N), V), 0.0);\n' +
    '  vec3 c = u_Ke + u_Lamp0Amb * u_Ka\n' +
    '         + att * (u_Lamp0Diff * u_Kd * nDotL + u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny));\n' +
    '  gl_FragColor = vec4(c, 1.0);\n' +
    '}\n';
}
