// Edges and points: a position and one colour.
layout(location = 0) in vec3 position;
uniform mat4 modelView;
uniform mat4 projection;
uniform float pointSize;
void main() {
    gl_Position = projection * (modelView * vec4(position, 1.0));
    gl_PointSize = pointSize;
}
