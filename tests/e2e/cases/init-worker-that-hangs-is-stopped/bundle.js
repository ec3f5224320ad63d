// A few lines as a bundler writes them: regular expressions holding quotes,
// a division, escapes, and the course's shaders after them.
var esc = function (s) { return s.replace(/'/g, "\\'").replace(/`/g, '\\x60'); }, ratio = w / 2 / h;
var VSHADER_SOURCE =
  'attribute vec4 a_Position;\n' +
  'attribute vec4 a_Normal;\n' +
  'uniform mat4 u_MvpMatrix;\n' +
  'varying vec4 v_Color;\n' +
  'void main() {\n' +
  '  gl_Position = u_MvpMatrix * a_Position;\n' +
  '  v_Color = vec4(0.5 * (a_Normal.xyz + vec3(1.0)), 1.0);\n' +
  '}\n';
var FSHADER_SOURCE = '\x70recision mediump float;\n\u0076arying vec4 v_Color;\nvoid main() { gl_FragColor = v_Color; }\n';
