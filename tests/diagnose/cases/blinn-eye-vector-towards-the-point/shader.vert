// Angel's per-pixel shading in eye space: the vertex shader hands on the
// normal, the direction towards the eye and the one towards the light.
attribute vec4 vPosition;
attribute vec3 vNormal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
varying vec3 fN, fE, fL;

void main() {
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  fN = normalMatrix * vNormal;
  fE = -pos;
  fL = lightPosition.xyz - pos;
  gl_Position = projectionMatrix * modelViewMatrix * vPosition;
}
