precision highp float;
varying vec3 vNormalColour;
void main() { gl_FragColor = vec4(vNormalColour, 1.0); }
