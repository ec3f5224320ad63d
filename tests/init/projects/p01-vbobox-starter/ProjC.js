// Lighting project: a ground grid, a Gouraud sphere and a Phong sphere, one
// VBObox constructor each, shaders as concatenated strings.
function VBObox0() {
  // Box 0: the ground grid, drawn in its own vertex colours.
  this.VERT_SRC =
    'precision highp float;\n' +
    'uniform mat4 u_ModelMat0;\n' +     // holds the whole MVP
    'attribute vec4 a_Pos0;\n' +
    'attribute vec3 a_Colr0;\n' +
    'varying vec3 v_Colr0;\n' +
    'void main() {\n' +
    '  gl_Position = u_ModelMat0 * a_Pos0;\n' +
    '  v_Colr0 = a_Colr0;\n' +
    '}\n';
  this.FRAG_SRC =
    'precision mediump float;\n' +
    'varying vec3 v_Colr0;\n' +
    'void main() {\n' +
    '  gl_FragColor = vec4(v_Colr0, 1.0);\n' +
    '}\n';
}

function VBObox1() {
  // Box 1: Gouraud shading, every term in the vertex shader.
  this.VERT_SRC =
    'precision highp float;\n' +
    'struct LampT {\n' +
    '  vec3 pos; vec3 ambi; vec3 diff; vec3 spec;\n' +
    '};\n' +
    'struct MatlT {\n' +
    '  vec3 emit; vec3 ambi; vec3 diff; vec3 spec; int shiny;\n' +
    '};\n' +
    'uniform LampT u_LampSet[1];\n' +
    'uniform MatlT u_MatlSet[1];\n' +
    "uniform mat4 u_MvpMatrix1;\n" +
    'uniform mat4 u_ModelMatrix1;\n' +
    'uniform mat4 u_NormalMatrix1;\n' +
    'uniform vec4 u_eyePosWorld;\n' +
    'attribute vec4 a_Pos1;\n' +
    'attribute vec4 a_Norm1;\n' +
    'varying vec4 v_Colr1;\n' +
    'void main() {\n' +
    '  gl_Position = u_MvpMatrix1 * a_Pos1;\n' +
    '  vec4 vertexPos = u_ModelMatrix1 * a_Pos1;\n' +
    '  vec3 normal = normalize(vec3(u_NormalMatrix1 * a_Norm1));\n' +
    '  vec3 lightDir = normalize(u_LampSet[0].pos - vertexPos.xyz);\n' +
    '  vec3 eyeDir = normalize(u_eyePosWorld.xyz - vertexPos.xyz);\n' +
    '  float nDotL = max(dot(lightDir, normal), 0.0);\n' +
    // the reflection, the starter's way
    '  vec3 H = reflect(-lightDir, normal);\n' +
    '  float rDotV = max(dot(H, eyeDir), 0.0);\n' +
    '  float e64 = pow(rDotV, float(u_MatlSet[0].shiny));\n' +
    '  vec3 emissive = u_MatlSet[0].emit;\n' +
    '  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;\n' +
    '  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].diff * nDotL;\n' +
    '  vec3 speculr = u_LampSet[0].spec * u_MatlSet[0].spec * e64;\n' +
    '  v_Colr1 = vec4(emissive + ambient + diffuse + speculr, 1.0);\n' +
    '}\n';
  this.FRAG_SRC =
    'precision mediump float;\n' +
    'varying vec4 v_Colr1;\n' +
    'void main() {\n' + '  gl_FragColor = v_Colr1;\n' + '}\n';
}

function VBObox2() {
  // Box 2: Phong shading; u_isBlinn picks the highlight.
  this.VERT_SRC =
    'precision highp float;\n' +
    'uniform mat4 u_MvpMatrix;\n' +
    'uniform mat4 u_ModelMatrix;\n' +
    'uniform mat4 u_NormalMatrix;\n' +
    'attribute vec4 a_Position;\n' +
    'attribute vec4 a_Normal;\n' +
    'varying vec4 v_Position;\n' +
    'varying vec3 v_Normal;\n' +
    'void main() {\n' +
    '  gl_Position = u_MvpMatrix * a_Position;\n' +
    '  v_Position = u_ModelMatrix * a_Position;\n' +
    '  v_Normal = normalize(vec3(u_NormalMatrix * a_Normal));\n' +
    '}\n';
  this.FRAG_SRC =
    'precision highp float;\n' +
    'struct LampT { vec3 pos; vec3 ambi; vec3 diff; vec3 spec; };\n' +
    'struct MatlT { vec3 emit; vec3 ambi; vec3 diff; vec3 spec; int shiny; };\n' +
    'uniform LampT u_LampSet[1];\n' +
    'uniform MatlT u_MatlSet[1];\n' +
    'uniform vec4 u_eyePosWorld;\n' +
    'uniform int u_isBlinn;\n' +
    'varying vec4 v_Position;\n' +
    'varying vec3 v_Normal;\n' +
    'void main() {\n' +
    '  vec3 normal = normalize(v_Normal);\n' +
    '  vec3 lightDirection = normalize(u_LampSet[0].pos - v_Position.xyz);\n' +
    '  vec3 eyeDirection = normalize(u_eyePosWorld.xyz - v_Position.xyz);\n' +
    '  float nDotL = max(dot(lightDirection, normal), 0.0);\n' +
    '  float s;\n' +
    '  if (u_isBlinn == 1) {\n' +
    '    vec3 H = normalize(lightDirection + eyeDirection);\n' +
    '    s = max(dot(H, normal), 0.0);\n' +
    '  } else {\n' +
    '    vec3 R = reflect(-lightDirection, normal);\n' +
    '    s = max(dot(R, eyeDirection), 0.0);\n' +
    '  }\n' +
    '  float e = pow(s, float(u_MatlSet[0].shiny));\n' +
    '  vec3 emissive = u_MatlSet[0].emit;\n' +
    '  vec3 ambient = u_LampSet[0].ambi * u_MatlSet[0].ambi;\n' +
    '  vec3 diffuse = u_LampSet[0].diff * u_MatlSet[0].diff * nDotL;\n' +
    '  vec3 speculr = u_LampSet[0].spec * u_MatlSet[0].spec * e;\n' +
    '  gl_FragColor = vec4(emissive + ambient + diffuse + speculr, 1.0);\n' +
    '}\n';
}
