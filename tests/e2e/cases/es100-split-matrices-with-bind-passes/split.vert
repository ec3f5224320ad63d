uniform mat4 proj;
uniform mat4 view;
uniform mat4 model;
attribute vec3 aPos;
attribute vec3 aNormal;
varying vec3 vNormalColour;
void main() {
  gl_Position = proj * view * model * vec4(aPos, 1.0);
  vNormalColour = 0.5 * aNormal + 0.5;
}
