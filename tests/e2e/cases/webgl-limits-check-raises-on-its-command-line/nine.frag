precision mediump float;
varying vec4 v_Color;
varying vec4 v_Extra0;
varying vec4 v_Extra1;
varying vec4 v_Extra2;
varying vec4 v_Extra3;
varying vec4 v_Extra4;
varying vec4 v_Extra5;
varying vec4 v_Extra6;
varying vec4 v_Extra7;

void main() {
  vec4 unused = v_Extra0 + v_Extra1 + v_Extra2 + v_Extra3 + v_Extra4 + v_Extra5 + v_Extra6 + v_Extra7;
  gl_FragColor = v_Color + 0.0 * unused;
}
