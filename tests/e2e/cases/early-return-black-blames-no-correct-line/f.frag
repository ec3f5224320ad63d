// Step 4, Phong shading: on the dark side, black and done.
precision highp float;
uniform vec3 u_Lamp0Pos;       // world coordinates
uniform vec3 u_Lamp0Amb;       // Ia
uniform vec3 u_Lamp0Diff;      // Id
uniform vec3 u_Ka;             // Ka
uniform vec3 u_Kd;             // Kd
uniform vec3 u_Lamp0Spec;      // Is
uniform vec3 u_Ks;             // Ks
uniform float u_Kshiny;        // Se
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);
  vec3 lightDirection = normalize(u_Lamp0Pos - v_Position);
  float nDotL = dot(normal, lightDirection);
  if (nDotL <= 0.0) { gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }  // ambient forgotten
  vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);
  vec3 reflected = reflect(-lightDirection, normal);
  float rDotV = max(dot(reflected, eyeDirection), 0.0);
  vec3 ambient = u_Lamp0Amb * u_Ka;
  vec3 diffuse = u_Lamp0Diff * u_Kd * nDotL;
  vec3 specular = u_Lamp0Spec * u_Ks * pow(rDotV, u_Kshiny);
  gl_FragColor = vec4(ambient + diffuse + specular, 1.0);
}
