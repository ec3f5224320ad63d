// Eye-space lighting with light-material products; the Phong program is
// kept twice (one copy per scene object).
function GouraudBox() {
  this.vshader =
    "attribute vec4 vPosition;\n" +
    "attribute vec4 vNormal;\n" +
    "uniform mat4 modelViewMatrix;\n" +
    "uniform mat4 projectionMatrix;\n" +
    "uniform mat3 normalMatrix;\n" +
    "uniform vec4 ambientProduct, diffuseProduct, specularProduct;\n" +
    "uniform vec4 lightPosition;\n" +   // eye coordinates
    "uniform float shininess;\n" +
    "varying vec4 fColor;\n" +
    "void main() {\n" +
    "  vec3 pos = (modelViewMatrix * vPosition).xyz;\n" +
    "  vec3 L = normalize(lightPosition.xyz - pos);\n" +
    "  vec3 E = normalize(-pos);\n" +     // the eye is at the origin
    "  vec3 N = normalize(normalMatrix * vNormal.xyz);\n" +
    "  vec3 R = reflect(-L, N);\n" +
    "  vec4 ambient = ambientProduct;\n" +
    "  vec4 diffuse = max(dot(L, N), 0.0) * diffuseProduct;\n" +
    "  vec4 specular = pow(max(dot(R, E), 0.0), shininess) * specularProduct;\n" +
    "  gl_Position = projectionMatrix * modelViewMatrix * vPosition;\n" +
    "  fColor = ambient + diffuse + specular;\n" +
    "  fColor.a = 1.0;\n" +
    "}\n";
  this.fshader =
    "precision mediump float;\n" +
    "varying vec4 fColor;\n" +
    "void main() { gl_FragColor = fColor; }\n";
}

function PhongBox() {
  this.vshader =
    "attribute vec4 vPosition;\n" +
    "attribute vec4 vNormal;\n" +
    "uniform mat4 modelViewMatrix;\n" +
    "uniform mat4 projectionMatrix;\n" +
    "uniform mat3 normalMatrix;\n" +
    "varying vec3 fPos;\n" +
    "varying vec3 fN;\n" +
    "void main() {\n" +
    "  fPos = (modelViewMatrix * vPosition).xyz;\n" +
    "  fN = normalMatrix * vNormal.xyz;\n" +
    "  gl_Position = projectionMatrix * modelViewMatrix * vPosition;\n" +
    "}\n";
  this.fshader =
    "precision highp float;\n" +
    "uniform vec4 ambientProduct, diffuseProduct, specularProduct;\n" +
    "uniform vec4 lightPosition;\n" +
    "uniform float shininess;\n" +
    "varying vec3 fPos;\n" +
    "varying vec3 fN;\n" +
    "void main() {\n" +
    "  vec3 N = normalize(fN);\n" +
    "  vec3 L = normalize(lightPosition.xyz - fPos);\n" +
    "  vec3 E = normalize(-fPos);\n" +
    "  vec3 R = reflect(-L, N);\n" +
    "  vec4 c = ambientProduct + max(dot(L, N), 0.0) * diffuseProduct\n" +
    "         + pow(max(dot(R, E), 0.0), shininess) * specularProduct;\n" +
    "  gl_FragColor = vec4(c.rgb, 1.0);\n" +
    "}\n";
}

function PhongBox2() {
  this.vshader =
    "attribute vec4 vPosition;\n" +
    "attribute vec4 vNormal;\n" +
    "uniform mat4 modelViewMatrix;\n" +
    "uniform mat4 projectionMatrix;\n" +
    "uniform mat3 normalMatrix;\n" +
    "varying vec3 fPos;\n" +
    "varying vec3 fN;\n" +
    "void main() {\n" +
    "  fPos = (modelViewMatrix * vPosition).xyz;\n" +
    "  fN = normalMatrix * vNormal.xyz;\n" +
    "  gl_Position = projectionMatrix * modelViewMatrix * vPosition;\n" +
    "}\n";
  this.fshader =
    "precision highp float;\n" +
    "uniform vec4 ambientProduct, diffuseProduct, specularProduct;\n" +
    "uniform vec4 lightPosition;\n" +
    "uniform float shininess;\n" +
    "varying vec3 fPos;\n" +
    "varying vec3 fN;\n" +
    "void main() {\n" +
    "  vec3 N = normalize(fN);\n" +
    "  vec3 L = normalize(lightPosition.xyz - fPos);\n" +
    "  vec3 E = normalize(-fPos);\n" +
    "  vec3 R = reflect(-L, N);\n" +
    "  vec4 c = ambientProduct + max(dot(L, N), 0.0) * diffuseProduct\n" +
    "         + pow(max(dot(R, E), 0.0), shininess) * specularProduct;\n" +
    "  gl_FragColor = vec4(c.rgb, 1.0);\n" +
    "}\n";
}
