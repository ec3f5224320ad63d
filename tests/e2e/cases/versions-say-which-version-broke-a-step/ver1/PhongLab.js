// PhongLab.js: the lab's shaders as strings, per-pixel Phong lighting.
// (Saved as a new version folder after each working change.)

var NORMALS_VSHADER =
  'uniform mat4 u_MvpMatrix;\n' +
  'attribute vec4 a_Position;\n' +
  'attribute vec4 a_Normal;\n' +
  'varying vec4 v_Color;\n' +
  'void main() {\n' +
  '  gl_Position = u_MvpMatrix * a_Position;\n' +
  '  v_Color = vec4(0.5 * (a_Normal.xyz + vec3(1.0)), 1.0);\n' +
  '}\n';

var NORMALS_FSHADER =
  'precision mediump float;\n' +
  'varying vec4 v_Color;\n' +
  'void main() {\n' +
  '  gl_FragColor = v_Color;\n' +
  '}\n';

var VSHADER_SOURCE =
  'uniform mat4 u_MvpMatrix;\n' +
  'uniform mat4 u_ModelMatrix;\n' +
  'uniform mat4 u_NormalMatrix;\n' +
  'attribute vec4 a_Position;\n' +
  'attribute vec4 a_Normal;\n' +
  'varying vec3 v_Position;\n' +
  'varying vec3 v_Normal;\n' +
  'void main() {\n' +
  '  gl_Position = u_MvpMatrix * a_Position;\n' +
  '  v_Position = vec3(u_ModelMatrix * a_Position);\n' +
  '  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));\n' +
  '}\n';

var FSHADER_SOURCE =
  'precision highp float;\n' +
  'uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;\n' +
  'uniform vec3 u_Ka, u_Kd, u_Ks;\n' +
  'uniform float u_Kshiny;\n' +
  'uniform vec3 u_eyePosWorld;\n' +
  'varying vec3 v_Position;\n' +
  'varying vec3 v_Normal;\n' +
  'void main() {\n' +
  '  vec3 normal = normalize(v_Normal);\n' +
  '  vec3 lightDirection = normalize(u_Lamp0Pos - v_Position);\n' +
  '  float nDotL = max(dot(normal, lightDirection), 0.0);\n' +
  '  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);\n' +
  '  vec3 reflected = reflect(-lightDirection, normal);\n' +
  '  float rDotV = max(dot(reflected, eyeDirection), 0.0);\n' +
  '  vec3 specular = u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny);\n' +
  '  gl_FragColor = vec4(u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * nDotL + specular, 1.0);\n' +
  '}\n';

function main() {
  var canvas = document.getElementById('webgl');
  var gl = getWebGLContext(canvas);
  // … the rest of the page draws the sphere with these programs.
}
