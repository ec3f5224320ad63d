// Interactive Computer Graphics style: eye space, N, E and L as varyings.
attribute vec4 vPosition;
attribute vec3 vNormal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
varying vec3 fN;
varying vec3 fE;
varying vec3 fL;
void main() {
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  fN = normalMatrix * vNormal;
  fE = -pos;
  fL = lightPosition.xyz - pos;
  gl_Position = projectionMatrix * modelViewMatrix * vPosition;
}
