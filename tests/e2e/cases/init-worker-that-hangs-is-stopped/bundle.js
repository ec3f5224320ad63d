// Any project will do: the fault is injected before it is read.
var VS = 'void main() { gl_Position = vec4(0.0); }';
