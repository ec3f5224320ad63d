var VS = 'attribute vec4 a_Position; attribute vec4 a_Normal; uniform mat4 u_MvpMatrix; varying vec4 v_Color;\n' +
  'void main() { gl_Position = u_MvpMatrix * a_Position; v_Color = vec4(0.5 * (a_Normal.xyz + 1.0), 1.0); }\n';
var FS = 'precision mediump float; varying vec4 v_Color; void main() { gl_FragColor = v_Color; }\n';
