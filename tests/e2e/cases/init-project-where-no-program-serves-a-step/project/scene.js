// A ground grid in vertex colours, and the ray tracer's image on a quad.
function GridBox() {
  this.VERT_SRC = 'uniform mat4 u_ModelMat0;\n' +
    'attribute vec4 a_Pos0;\n' +
    'attribute vec3 a_Colr0;\n' +
    'varying vec3 v_Colr0;\n' +
    'void main() { gl_Position = u_ModelMat0 * a_Pos0; v_Colr0 = a_Colr0; }\n';
  this.FRAG_SRC = 'precision mediump float;\n' +
    'varying vec3 v_Colr0;\n' +
    'void main() { gl_FragColor = vec4(v_Colr0, 1.0); }\n';
}
function ImageBox() {
  this.VERT_SRC = 'attribute vec4 a_Position;\n' +
    'attribute vec2 a_TexCoord;\n' +
    'varying vec2 v_TexCoord;\n' +
    'void main() { gl_Position = a_Position; v_TexCoord = a_TexCoord; }\n';
  this.FRAG_SRC = 'precision mediump float;\n' +
    'uniform sampler2D u_Sampler;\n' +
    'varying vec2 v_TexCoord;\n' +
    'void main() { gl_FragColor = texture2D(u_Sampler, v_TexCoord); }\n';
}
