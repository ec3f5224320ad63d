// A loop that runs for hours, legal under WebGL 1 (a constant bound).
// llvmpipe (Mesa 22.3) caps how many iterations a fragment's loops may run
// in all (~65535; a single loop bound of 32768 or more is skipped outright),
// so the length comes from a heavy body: 256 sin() per iteration.
precision highp float;
varying vec4 v_Color;
#define S c = fract(sin(c * 12.9898) * 43758.5453);
#define S8 S S S S S S S S
#define S64 S8 S8 S8 S8 S8 S8 S8 S8
void main() {
  vec4 c = v_Color;
  for (int i = 0; i < 30000; i++) {
    S64 S64 S64 S64
  }
  gl_FragColor = c;
}
