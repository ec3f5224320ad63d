// Diffuse through a small helper, which normalises only the normal.
precision highp float;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff;
uniform vec3 u_Ka, u_Kd;
varying vec3 v_Position;
varying vec3 v_Normal;

float lambert(vec3 n, vec3 l) {
  return max(dot(normalize(n), l), 0.0);
}

void main() {
  vec3 toLamp = u_Lamp0Pos - v_Position;
  float diff = lambert(v_Normal, toLamp);
  gl_FragColor = vec4(u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * diff, 1.0);
}
