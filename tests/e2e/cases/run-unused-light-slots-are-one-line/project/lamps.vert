// Gouraud: every lamp summed per vertex, up to twelve.
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
uniform LampT u_LampSet[12];
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_Colour;
void main() {
  vec3 worldPos = (u_ModelMatrix * a_Position).xyz;
  vec3 normal = normalize((u_NormalMatrix * a_Normal).xyz);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < 12; i++) {
    vec3 toLamp = normalize(u_LampSet[i].pos - worldPos);
    sum += u_LampSet[i].ambi * u_Ka + u_LampSet[i].diff * u_Kd * max(dot(normal, toLamp), 0.0);
  }
  v_Colour = sum;
  gl_Position = u_MvpMatrix * a_Position;
}
