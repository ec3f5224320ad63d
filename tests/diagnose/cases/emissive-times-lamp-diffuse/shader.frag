// Emissive Phong, field names Ke..Kshiny in a material struct.
precision highp float;
struct Material { vec3 Ke; vec3 Ka; vec3 Kd; vec3 Ks; float Kshiny; };
uniform Material u_Material;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 R = reflect(-L, N);
  vec3 glow = u_Material.Ke * u_Lamp0Diff;
  vec3 amb = u_Lamp0Amb * u_Material.Ka;
  vec3 dif = u_Lamp0Diff * u_Material.Kd * max(dot(N, L), 0.0);
  vec3 spe = u_Lamp0Spec * u_Material.Ks * pow(max(dot(R, V), 0.0), u_Material.Kshiny);
  gl_FragColor = vec4(glow + amb + dif + spe, 1.0);
}
