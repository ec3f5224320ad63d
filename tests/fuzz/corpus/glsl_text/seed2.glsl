// Step 2: does the light-position uniform arrive? Transform the normal to
// eye (camera) coordinates and show N·L as the colour. The light position
// is converted to eye coordinates in JavaScript, once, not per vertex.
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelViewMatrix;
uniform mat3 u_NormalViewMatrix;  // inverse transpose of the model-view matrix
uniform vec3 u_LightPosEye;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 positionEye = vec3(u_ModelViewMatrix * a_Position);
  vec3 normalEye = normalize(u_NormalViewMatrix * a_Normal.xyz);
  vec3 lightDirection = normalize(u_LightPosEye - positionEye);
  float nDotL = max(dot(normalEye, lightDirection), 0.0);
  v_Color = vec4(nDotL, nDotL, nDotL, 1.0);
}
