var GOOD_VS =
  'uniform mat4 u_MvpMatrix;\n' +
  'attribute vec4 a_Position;\n' +
  'attribute vec4 a_Normal;\n' +
  'varying vec4 v_Color;\n' +
  'void main() { gl_Position = u_MvpMatrix * a_Position; v_Color = vec4(0.5 * (a_Normal.xyz + 1.0), 1.0); }\n';
var GOOD_FS = "precision mediump float;\nvarying vec4 v_Color;\nvoid main() { gl_FragColor = v_Color; }\n";
var TEMPLATED_FS = `precision mediump float;
varying vec4 v_Color;
void main() { gl_FragColor = v_Color * ${gain}; }`;
var OPEN_FS = 'precision mediump float;\n +
  'void main() {}';
