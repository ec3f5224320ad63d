precision highp float;
uniform vec3 u_Lamp0Pos;
uniform vec3 u_Lamp0Amb;
uniform vec3 u_Lamp0Diff;
uniform vec3 u_Lamp0Spec;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Kshiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDir = normalize(u_Lamp0Pos - v_Position);
  vec3 eyeDir = normalize(u_eyePosWorld - v_Position);
  vec3 reflected = reflect(-lightDir, normal);
  float nDotL = max(dot(normal, lightDir), 0.0);
  float rDotV = max(dot(reflected, eyeDir), 0.0);
  vec3 colr = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * nDotL + u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny);
  gl_FragColor = vec4(colr, 1.0);
}
