// The lamp as a struct whose position the page sends in eye coordinates.
precision mediump float;
struct Lamp { vec3 pos; vec3 ambi; vec3 diff; };
uniform Lamp u_lamp;
uniform vec3 u_Ka, u_Kd;
varying vec3 eyePos;
varying vec3 eyeNormal;
void main() {
  vec3 n = normalize(eyeNormal);
  vec3 l = normalize(u_lamp.pos - eyePos);
  vec3 c = u_lamp.ambi * u_Ka + u_lamp.diff * u_Kd * max(dot(n, l), 0.0);
  gl_FragColor = vec4(c, 1.0);
}
