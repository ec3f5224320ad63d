#version 300 es
uniform mat4 mvp;
in vec3 pos;
in vec3 nrm;
out vec3 colour;
void main() {
  gl_Position = mvp * vec4(pos, 1.0);
  colour = (nrm + 1.0) / 2.0;
}
