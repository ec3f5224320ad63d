// Eye-space per-pixel lighting: position and normal handed on in eye coordinates.
attribute vec4 vPosition;
attribute vec3 vNormal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
varying vec3 eyePos;
varying vec3 eyeNormal;
void main() {
  vec4 p = modelViewMatrix * vPosition;
  eyePos = p.xyz;
  eyeNormal = normalMatrix * vNormal;
  gl_Position = projectionMatrix * p;
}
