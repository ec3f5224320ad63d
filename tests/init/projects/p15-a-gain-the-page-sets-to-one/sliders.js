// Gouraud shading with a slider per term (ambient, diffuse, specular).
function GouraudBox() {
  this.VERT_SRC =
    'uniform mat4 u_MvpMatrix;\n' +
    'uniform mat4 u_ModelMatrix;\n' +
    'uniform mat4 u_NormalMatrix;\n' +
    'uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;\n' +
    'uniform vec3 u_Ka, u_Kd, u_Ks;\n' +
    'uniform float u_Kshiny;\n' +
    'uniform vec3 u_eyePosWorld;\n' +
    'uniform vec3 u_TermGains;\n' +   // x: ambient, y: diffuse, z: specular
    'attribute vec4 a_Position;\n' +
    'attribute vec4 a_Normal;\n' +
    'varying vec4 v_Color;\n' +
    'void main() {\n' +
    '  vec3 P = (u_ModelMatrix * a_Position).xyz;\n' +
    '  vec3 N = normalize((u_NormalMatrix * a_Normal).xyz);\n' +
    '  vec3 L = normalize(u_Lamp0Pos - P);\n' +
    '  vec3 V = normalize(u_eyePosWorld - P);\n' +
    '  vec3 R = reflect(-L, N);\n' +
    '  vec3 a = u_Lamp0Amb * u_Ka * u_TermGains.x;\n' +
    '  vec3 d = u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0) * u_TermGains.y;\n' +
    '  vec3 s = u_Lamp0Spec * u_Ks * pow(max(dot(R, V), 0.0), u_Kshiny) * u_TermGains.z;\n' +
    '  v_Color = vec4(a + d + s, 1.0);\n' +
    '  gl_Position = u_MvpMatrix * a_Position;\n' +
    '}\n';
  this.FRAG_SRC =
    'precision mediump float;\n' +
    'varying vec4 v_Color;\n' +
    'void main() { gl_FragColor = v_Color; }\n';
}
