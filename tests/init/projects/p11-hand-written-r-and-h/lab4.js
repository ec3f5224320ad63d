// Lab 4: Phong and Blinn-Phong per pixel, reflection and half vector
// written out by hand; u_isBlinn is a float (JS passes 0.0 or 1.0).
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
  'uniform vec3 u_Lamp0Pos;\n' + 'uniform vec3 u_Lamp0Amb;\n' +
  'uniform vec3 u_Lamp0Diff;\n' + 'uniform vec3 u_Lamp0Spec;\n' +
  'uniform vec3 u_Ka;\n' + 'uniform vec3 u_Kd;\n' + 'uniform vec3 u_Ks;\n' +
  'uniform float u_Kshiny;\n' +
  'uniform vec3 u_eyePosWorld;\n' +
  'uniform float u_isBlinn;\n' +
  'varying vec3 v_Position;\n' +
  'varying vec3 v_Normal;\n' +
  'void main() {\n' +
  '  vec3 N = normalize(v_Normal);\n' +
  '  vec3 L = normalize(u_Lamp0Pos - v_Position);\n' +
  '  vec3 V = normalize(u_eyePosWorld - v_Position);\n' +
  '  float nDotL = max(dot(N, L), 0.0);\n' +
  '  float spec;\n' +
  '  if (u_isBlinn < 0.5) {\n' +
  '    vec3 C = N * dot(L, N);\n' +    // L projected on N
  '    vec3 R = C + C - L;\n' +
  '    spec = pow(max(dot(R, V), 0.0), u_Kshiny);\n' +
  '  } else {\n' +
  '    vec3 H = (L + V) / length(L + V);\n' +
  '    spec = pow(max(dot(N, H), 0.0), u_Kshiny);\n' +
  '  }\n' +
  '  gl_FragColor = vec4(u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * nDotL + u_Lamp0Spec * u_Ks * spec, 1.0);\n' +
  '}\n';
