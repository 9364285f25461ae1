// Level-L vertices: refined positions and limit normal/curvature, all from Osd.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 curvature;  // (gaussian, mean, has curvature)
layout(location = 3) in vec2 uv;         // texture display: face-varying channel 0 (per corner)

uniform mat4 modelView;
uniform mat4 projection;

out vec3 vPosition;  // eye space
out vec3 vNormal;    // eye space
out vec3 vCurvature;
out vec2 vUV;

void main() {
    vec4 p = modelView * vec4(position, 1.0);
    vPosition = p.xyz;
    vNormal = mat3(modelView) * normal;
    vCurvature = curvature;
    vUV = uv;
    gl_Position = projection * p;
}
