// Eye-space vectors handed on, and the highlight's strength worked out here.
attribute vec4 vPosition;
attribute vec3 vNormal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform float shininess;
varying vec3 fN, fL;
varying float fShine;

void main() {
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  fN = normalMatrix * vNormal;
  fL = lightPosition.xyz - pos;
  vec3 R = reflect(-normalize(fL), normalize(fN));
  fShine = pow(max(dot(R, normalize(-pos)), 0.0), shininess);
  gl_Position = projectionMatrix * modelViewMatrix * vPosition;
}
