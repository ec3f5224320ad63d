// Step 4, Phong shading: ambient + diffuse per pixel.
precision highp float;
uniform vec3 u_Lamp0Pos;       // world coordinates
uniform vec3 u_Lamp0Amb;       // Ia
uniform vec3 u_Lamp0Diff;      // Id
uniform vec3 u_Ka;             // Ka
uniform vec3 u_Kd;             // Kd

varying vec3 v_Position;
varying vec3 v_Normal;

void main() {
  vec3 normal = normalize(v_Normal);  // interpolation shortens it
  vec3 toLight = u_Lamp0Pos - v_Position;
  vec3 lightDirection = normalize(toLight);
  float nDotL = max(dot(normal, lightDirection), 0.0);
  vec3 ambient = u_Lamp0Amb * u_Ka;
  vec3 diffuse = u_Lamp0Diff * u_Kd * nDotL;
  gl_FragColor = vec4(ambient + diffuse, 1.0);
}
