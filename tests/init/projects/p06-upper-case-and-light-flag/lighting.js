// Per-pixel Phong with upper-case material and light names and a switch
// that turns the lamp on and off.
var VSHADER_SOURCE =
  'attribute vec4 a_Position;\n' +
  'attribute vec4 a_Normal;\n' +
  'uniform mat4 u_MvpMatrix;\n' +
  'uniform mat4 u_ModelMatrix;\n' +
  'uniform mat4 u_NormalMatrix;\n' +
  'varying vec3 v_Pos;\n' +
  'varying vec3 v_Norm;\n' +
  'void main() {\n' +
  '  gl_Position = u_MvpMatrix * a_Position;\n' +
  '  v_Pos = vec3(u_ModelMatrix * a_Position);\n' +
  '  v_Norm = vec3(u_NormalMatrix * a_Normal);\n' +
  '}\n';

var FSHADER_SOURCE =
  'precision highp float;\n' +
  'uniform vec3 u_LightPos;\n' +
  'uniform vec3 u_IA;\n' + 'uniform vec3 u_ID;\n' + 'uniform vec3 u_IS;\n' +
  'uniform vec3 u_KA;\n' + 'uniform vec3 u_KD;\n' + 'uniform vec3 u_KS;\n' +
  'uniform float u_SE;\n' +
  'uniform vec4 u_EyePosition;\n' +
  'uniform int u_isLightOn;\n' +     // 1: lamp on
  'varying vec3 v_Pos;\n' +
  'varying vec3 v_Norm;\n' +
  'void main() {\n' +
  '  vec3 N = normalize(v_Norm);\n' +
  '  vec3 L = normalize(u_LightPos - v_Pos);\n' +
  '  vec3 V = normalize(u_EyePosition.xyz - v_Pos);\n' +
  '  vec3 color = u_IA * u_KA;\n' +
  '  if (u_isLightOn == 1) {\n' +
  "    float nDotL = max(dot(N, L), 0.0);\n" +
  '    vec3 R = -reflect(L, N);\n' +
  '    float rDotV = max(dot(R, V), 0.0);\n' +
  '    color += u_ID * u_KD * nDotL + u_IS * u_KS * pow(rDotV, u_SE);\n' +
  '  }\n' +
  '  gl_FragColor = vec4(color, 1.0);\n' +
  '}\n';
