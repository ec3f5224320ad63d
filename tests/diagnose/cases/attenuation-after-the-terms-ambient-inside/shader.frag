// Each term worked out first, then one attenuation over them all: ambient included.
precision highp float;
uniform vec3 u_LightPosition;
uniform vec3 u_Ia, u_Id, u_Is;
uniform vec3 u_Ke, u_Ka, u_Kd, u_Ks;
uniform float u_Se;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 n = normalize(v_Normal);
  vec3 lightVec = u_LightPosition - v_Position;
  float dist = length(lightVec);
  vec3 l = lightVec / dist;
  vec3 v = normalize(u_eyePosWorld - v_Position);
  vec3 r = reflect(-l, n);
  vec3 ambientPart = u_Ia * u_Ka;
  vec3 diffusePart = u_Id * u_Kd * max(dot(n, l), 0.0);
  vec3 specularPart = u_Is * u_Ks * pow(max(dot(r, v), 0.0), u_Se);
  vec3 lit = (ambientPart + diffusePart + specularPart) / dist;
  gl_FragColor = vec4(u_Ke + lit, 1.0);
}
