// Gouraud shading: the vertex shader lit each vertex; the rasteriser
// interpolates the colour; the fragment shader only writes it.
precision mediump float;
varying vec4 v_Color;

void main() {
  gl_FragColor = v_Color;
}
