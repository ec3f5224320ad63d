// Step 1: the interpolated vertex colour becomes the pixel's colour.
precision mediump float;
varying vec4 v_Color;

void main() {
  gl_FragColor = v_Color;
}
