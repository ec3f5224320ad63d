precision mediump float;
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
varying vec3 fN, fL;
varying float fShine;

void main() {
  vec3 N = normalize(fN);
  vec3 L = normalize(fL);
  float Kd = max(dot(L, N), 0.0);
  vec4 color = ambientProduct + Kd * diffuseProduct + fShine * specularProduct;
  gl_FragColor = vec4(color.rgb, 1.0);
}
