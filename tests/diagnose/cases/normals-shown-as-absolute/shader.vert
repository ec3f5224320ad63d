// Step 1, Angel's names: the normal as a colour, made non-negative with abs.
attribute vec4 vPosition;
attribute vec3 vNormal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
varying vec4 fColor;

void main() {
  gl_Position = projectionMatrix * modelViewMatrix * vPosition;
  fColor = vec4(abs(vNormal), 1.0);
}
