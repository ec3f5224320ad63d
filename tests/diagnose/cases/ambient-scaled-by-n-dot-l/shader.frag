precision highp float;
struct Lamp {
  vec3 pos;
  vec3 ambi;
  vec3 diff;
  vec3 spec;
};
uniform Lamp u_Lamp;
uniform vec3 u_eyePosWorld;
uniform vec3 Ka;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float u_shiny;
varying vec3 v_WorldPos;
varying vec3 v_WorldNormal;

void main() {
  vec3 n = normalize(v_WorldNormal);
  vec3 toLight = normalize(u_Lamp.pos - v_WorldPos);
  vec3 toEye = normalize(u_eyePosWorld - v_WorldPos);
  vec3 halfway = normalize(toLight + toEye);
  float lambert = max(dot(n, toLight), 0.0);
  float blinn = pow(max(dot(n, halfway), 0.0), u_shiny);
  vec3 lighting = (u_Lamp.ambi * Ka + u_Lamp.diff * Kd) * lambert + u_Lamp.spec * Ks * blinn;
  gl_FragColor = vec4(lighting, 1.0);
}
