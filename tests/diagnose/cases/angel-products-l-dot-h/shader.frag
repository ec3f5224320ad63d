// Blinn-Phong with Angel's products as vec4 colours; the highlight's
// cosine is taken between L and H instead of N and H.
precision mediump float;
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
varying vec3 fN, fE, fL;

void main() {
  vec3 N = normalize(fN);
  vec3 E = normalize(fE);
  vec3 L = normalize(fL);
  vec3 H = normalize(L + E);
  vec4 ambient = ambientProduct;
  float Kd = max(dot(L, N), 0.0);
  vec4 diffuse = Kd * diffuseProduct;
  float Ks = pow(max(dot(L, H), 0.0), shininess);
  vec4 specular = Ks * specularProduct;
  gl_FragColor = ambient + diffuse + specular;
  gl_FragColor.a = 1.0;
}
