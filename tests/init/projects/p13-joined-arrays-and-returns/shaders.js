// Shader sources kept as arrays of lines, the way older tutorials do.
var normalVS = [
  'attribute vec4 a_Position;',
  'attribute vec4 a_Normal;',
  'uniform mat4 u_MvpMatrix;',
  'varying vec3 v_Colour;',
  'void main(void) {',
  '  gl_Position = u_MvpMatrix * a_Position;',
  '  v_Colour = (a_Normal.xyz + vec3(1.0)) / 2.0;',
  '}'
].join('\n');

// The debug view: the colour made from the normal in the vertex shader.
function normalFragment() {
  return [
    'precision mediump float;',
    'varying vec3 v_Colour;',
    'void main(void) {',
    '  gl_FragColor = vec4(v_Colour, 1.0);',
    '}'
  ].join('\n');
}

var blinnFS = [
  'precision mediump float;',
  'uniform vec3 u_Lamp0Pos;',
  'uniform vec3 u_Lamp0Amb;',
  'uniform vec3 u_Lamp0Diff;',
  'uniform vec3 u_Lamp0Spec;',
  'uniform vec3 u_Ka;',
  'uniform vec3 u_Kd;',
  'uniform vec3 u_Ks;',
  'uniform float u_Kshiny;',
  'uniform vec3 u_eyePosWorld;',
  'varying vec3 v_Position;',
  'varying vec3 v_Normal;',
  'void main(void) {',
  '  vec3 N = normalize(v_Normal);',
  '  vec3 L = normalize(u_Lamp0Pos - v_Position);',
  '  vec3 V = normalize(u_eyePosWorld - v_Position);',
  '  vec3 H = normalize(L + V);',
  '  float diffuse = max(dot(N, L), 0.0);',
  '  float specular = pow(max(dot(N, H), 0.0), u_Kshiny);',
  '  vec3 colour = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * diffuse + u_Lamp0Spec * u_Ks * specular;',
  '  gl_FragColor = vec4(colour, 1.0);',
  '}'
].join('\n');

function makeProgram(gl) {
  var vs = gl.createShader(gl.VERTEX_SHADER);
  gl.shaderSource(vs, [
    'attribute vec4 a_Position;',
    'attribute vec4 a_Normal;',
    'uniform mat4 u_MvpMatrix;',
    'uniform mat4 u_ModelMatrix;',
    'uniform mat4 u_NormalMatrix;',
    'varying vec3 v_Position;',
    'varying vec3 v_Normal;',
    'void main(void) {',
    '  v_Position = vec3(u_ModelMatrix * a_Position);',
    '  v_Normal = vec3(u_NormalMatrix * a_Normal);',
    '  gl_Position = u_MvpMatrix * a_Position;',
    '}'
  ].join('\n'));
  var fs = gl.createShader(gl.FRAGMENT_SHADER);
  gl.shaderSource(fs, blinnFS);
  return [vs, fs];
}
