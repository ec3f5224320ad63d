precision mediump float;
varying vec4 v_Color;
// café
void main() { gl_FragColor = v_Color; }
