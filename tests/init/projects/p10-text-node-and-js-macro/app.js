// Shaders as script elements built in JS; the number of lights is put in
// by JS before compiling.
function addShaderScript(id, type, text) {
  const script = document.createElement('script');
  script.id = id;
  script.type = type;
  script.appendChild(document.createTextNode(text));
  document.head.appendChild(script);
}

addShaderScript('vs', 'x-shader/x-vertex', `
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));
}`);

addShaderScript('fs', 'x-shader/x-fragment', `
precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
uniform LampT u_LampSet[NUM_POINT_LIGHTS];
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_Ke;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  vec3 N = normalize(v_Normal);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  vec3 c = u_Ke;
  for (int i = 0; i < NUM_POINT_LIGHTS; i++) {
    vec3 L = normalize(u_LampSet[i].pos - v_Position);
    vec3 R = reflect(-L, N);
    c += u_LampSet[i].ambi * u_Ka + u_LampSet[i].diff * u_Kd * max(dot(N, L), 0.0)
       + u_LampSet[i].spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny);
  }
  gl_FragColor = vec4(c, 1.0);
}`);

function compile(gl, lights) {
  const fs = document.getElementById('fs').text.replace(/NUM_POINT_LIGHTS/g, String(lights.length));
  return fs;
}
