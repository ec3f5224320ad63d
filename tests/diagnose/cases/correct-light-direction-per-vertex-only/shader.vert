attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_LightPos;
varying vec3 v_Pos;
varying vec3 v_Norm;
varying vec3 v_ToLight;

void main() {
	gl_Position = u_MvpMatrix * a_Position;
	v_Pos = (u_ModelMatrix * a_Position).xyz;
	v_Norm = vec3(u_NormalMatrix * a_Normal);
	v_ToLight = normalize(u_LightPos - v_Pos);   // unit at each vertex
}
