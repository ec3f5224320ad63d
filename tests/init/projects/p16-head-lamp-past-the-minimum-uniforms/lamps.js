// Reads the shaders from the page's script tags; the head lamp sits at the eye.
function compile(gl, id, type) {
  const s = gl.createShader(type);
  gl.shaderSource(s, document.getElementById(id).text);
  gl.compileShader(s);
  return s;
}
