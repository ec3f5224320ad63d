// Step 3, Gouraud with specular: + Is·Ks·max(0, R·V)^Se per vertex (faceted highlights).
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;   // inverse transpose of the model matrix
uniform vec3 u_Lamp0Pos;       // world coordinates
uniform vec3 u_Lamp0Diff;      // Id
uniform vec3 u_Kd;             // Kd
uniform vec3 u_Lamp0Amb;       // Ia
uniform vec3 u_Lamp0Spec;      // Is
uniform vec3 u_Ka;             // Ka
uniform vec3 u_Ks;             // Ks
uniform float u_Kshiny;        // Se
uniform vec3 u_eyePosWorld;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec4 v_Color;

void main() {
  gl_Position = u_MvpMatrix * a_Position;
  vec3 positionWorld = vec3(u_ModelMatrix * a_Position);
  vec3 normal = normalize(vec3(u_NormalMatrix * a_Normal));
  vec3 lightDirection = normalize(u_Lamp0Pos - positionWorld);
  float nDotL = max(dot(normal, lightDirection), 0.0);
  vec3 eyeDirection = normalize(u_eyePosWorld - positionWorld);
  vec3 reflected = reflect(-lightDirection, normal);
  float rDotV = dot(reflected, eyeDirection);
  vec3 ambient = u_Lamp0Amb * u_Ka;
  vec3 diffuse = u_Lamp0Diff * u_Kd * nDotL;
  vec3 specular = u_Lamp0Spec * u_Ks * max(pow(rDotV, u_Kshiny), 0.0);
  v_Color = vec4(ambient + diffuse + specular, 1.0);
}
