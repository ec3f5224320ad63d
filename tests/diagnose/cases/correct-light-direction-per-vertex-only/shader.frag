precision highp float;
uniform vec3 u_Ia;
uniform vec3 u_Id;
uniform vec3 u_Is;
uniform vec3 Ka;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float u_shiny;
uniform vec3 u_eyePosWorld;
varying vec3 v_Pos;
varying vec3 v_Norm;
varying vec3 v_ToLight;

void main() {
	vec3 N = normalize(v_Norm);
	vec3 L = normalize(v_ToLight);
	vec3 V = normalize(u_eyePosWorld - v_Pos);
	vec3 H = normalize(L + V);
	float lambert = max(dot(N, L), 0.0);
	float blinn = pow(max(dot(N, H), 0.0), u_shiny);
	gl_FragColor = vec4(u_Ia * Ka + u_Id * Kd * lambert + u_Is * Ks * blinn, 1.0);
}
