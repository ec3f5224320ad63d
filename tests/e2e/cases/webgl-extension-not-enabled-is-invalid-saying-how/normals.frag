// Step 1 with a derivative (a debugging aid left in): dFdx comes from
// OES_standard_derivatives, which the page must enable.
#extension GL_OES_standard_derivatives : enable
precision mediump float;
varying vec4 v_Color;

void main() {
  vec4 edge = vec4(fwidth(v_Color.rgb), 0.0);
  gl_FragColor = v_Color + 0.0 * edge;
}
