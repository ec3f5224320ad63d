// A colour worked on far too long: 30000 iterations of 256 sin() each, a
// constant bound (legal in WebGL 1) that never ends in time.
precision highp float;
varying vec4 v_Color;
#define MIX c = fract(sin(c * 91.345) * 47453.5453);
#define MIX8 MIX MIX MIX MIX MIX MIX MIX MIX
#define MIX64 MIX8 MIX8 MIX8 MIX8 MIX8 MIX8 MIX8 MIX8
void main() {
  vec4 c = v_Color;
  for (int i = 0; i < 30000; i++) {
    MIX64 MIX64 MIX64 MIX64
  }
  gl_FragColor = c;
}
