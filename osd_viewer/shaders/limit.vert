// Limit display, GLSL path: one GL patch (of one vertex) per patch of the
// table; the evaluation shader fetches the control points itself.
void main() {
    gl_Position = vec4(0.0);
}
