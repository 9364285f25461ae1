// Level-L vertices: refined positions and limit normal/curvature, all from Osd.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 curvature;  // (gaussian, mean, has curvature)

uniform mat4 modelView;
uniform mat4 projection;

out vec3 vPosition;  // eye space
out vec3 vNormal;    // eye space
out vec3 vCurvature;

void main() {
    vec4 p = modelView * vec4(position, 1.0);
    vPosition = p.xyz;
    vNormal = mat3(modelView) * normal;
    vCurvature = curvature;
    gl_Position = projection * p;
}
