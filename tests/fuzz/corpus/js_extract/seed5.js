// Project C: two VBObox-style programs, written as course code is.
function VBObox1() {
  // Gouraud shading: all lighting in the vertex shader.
  this.VERT_SRC =
    'precision highp float;\n' +
    'struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };\n' +
    'struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; int shiny; };\n' +
    'uniform LampT u_LampSet[1];\n' +
    'uniform MatlT u_MatlSet[1];\n' +
    'uniform mat4 u_MvpMatrix;\n' +
    'uniform mat4 u_ModelMatrix;\n' +
    'uniform mat4 u_NormalMatrix;\n' +   // inverse transpose of the model matrix
    'uniform vec4 u_eyePosWorld;\n' +
    'attribute vec4 a_Position;\n' +
    'attribute vec4 a_Normal;\n' +
    'varying vec4 v_Colr;\n' +
    'void main() {\n' +
    '  gl_Position = u_MvpMatrix * a_Position;\n' +
    '  vec3 pos = (u_ModelMatrix * a_Position).xyz;\n' +
    "  vec3 N = normalize((u_NormalMatrix * a_Normal).xyz);\n" +
    '  vec3 L = normalize(u_LampSet[0].pos - pos);\n' +
    '  vec3 V = normalize(u_eyePosWorld.xyz - pos);\n' +
    '  float nDotL = max(dot(N, L), 0.0);\n' +
    '  vec3 R = reflect(-L, N);\n' +
    '  float rDotV = max(dot(R, V), 0.0);\n' +
    '  vec3 emissive = u_MatlSet[0].emit;\n' +
    '  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;\n' +
    '  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].dif * nDotL;\n' +
    '  vec3 speculr = u_LampSet[0].spec * u_MatlSet[0].spec * pow(rDotV, float(u_MatlSet[0].shiny));\n' +
    '  v_Colr = vec4(emissive + ambient + diffuse + speculr, 1.0);\n' +
    '}\n';
  this.FRAG_SRC =
    'precision mediump float;\n' +
    'varying vec4 v_Colr;\n' +
    'void main() {\n' +
    '  gl_FragColor = v_Colr;\n' +
    '}\n';
}

function VBObox2() {
  // Phong shading with a Blinn-Phong switch.
  this.VERT_SRC = `
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
attribute vec4 a_Position;
attribute vec4 a_Normal;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Pos = vec3(u_ModelMatrix * a_Position);
  v_Norm = normalize(vec3(u_NormalMatrix * a_Normal));
}`;
  this.FRAG_SRC = `precision highp float;
struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };
struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; int shiny; };
uniform LampT u_LampSet[1];
uniform MatlT u_MatlSet[1];
uniform vec4 u_eyePosWorld;
uniform int u_isBlinn;
varying vec3 v_Pos;
varying vec3 v_Norm;
void main() {
  vec3 N = normalize(v_Norm);
  vec3 L = normalize(u_LampSet[0].pos - v_Pos);
  vec3 V = normalize(u_eyePosWorld.xyz - v_Pos);
  float nDotL = max(dot(N, L), 0.0);
  float s;
  if (u_isBlinn == 1) {
    s = max(dot(N, normalize(L + V)), 0.0);
  } else {
    s = max(dot(reflect(-L, N), V), 0.0);
  }
  vec3 c = u_MatlSet[0].emit + u_LampSet[0].ambi * u_MatlSet[0].ambi
         + u_LampSet[0].diff * u_MatlSet[0].diff * nDotL
         + u_LampSet[0].spec * u_MatlSet[0].spec * pow(s, float(u_MatlSet[0].shiny));
  gl_FragColor = vec4(c, 1.0);
}`;
}
