// Gouraud diffuse in eye space, Angel's names.
attribute vec4 vPosition;
attribute vec3 vNormal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform vec4 ambientProduct, diffuseProduct;
varying vec4 fColor;

void main() {
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  vec3 N = normalize(normalMatrix * vNormal);
  vec3 L = lightPosition.xyz - pos;
  float Kd = max(dot(L, N), 0.0);
  fColor = ambientProduct + Kd * diffuseProduct;
  fColor.a = 1.0;
  gl_Position = projectionMatrix * modelViewMatrix * vPosition;
}
