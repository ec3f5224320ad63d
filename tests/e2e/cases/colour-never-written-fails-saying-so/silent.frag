precision mediump float;
varying vec4 v_Color;
void main() {
  vec4 colour = v_Color;  // computed, never written out
}
