// Never read: the manifest is refused first.
var VSHADER = `void main() { gl_Position = vec4(0.0); }`;
var FSHADER = `precision mediump float;\nvoid main() { gl_FragColor = vec4(float(NUM_POINT_LIGHTS)); }`;
