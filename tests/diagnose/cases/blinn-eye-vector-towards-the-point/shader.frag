// Angel's products; the eye vector is taken as -fE, from the eye outwards.
precision mediump float;
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
varying vec3 fN, fE, fL;

void main() {
  vec3 N = normalize(fN);
  vec3 E = normalize(-fE);
  vec3 L = normalize(fL);
  vec3 H = normalize(L + E);
  vec4 ambient = ambientProduct;
  vec4 diffuse = max(dot(L, N), 0.0) * diffuseProduct;
  vec4 specular = pow(max(dot(N, H), 0.0), shininess) * specularProduct;
  gl_FragColor = vec4((ambient + diffuse + specular).rgb, 1.0);
}
