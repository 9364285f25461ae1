// HUD text and the colour bar, in pixels (origin top left).
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
layout(location = 3) in float kind;  // 0 solid, 1 glyph, 2 colour-map ramp
uniform vec2 viewport;
out vec2 vUv;
out vec4 vColor;
flat out int vKind;
void main() {
    vUv = uv;
    vColor = color;
    vKind = int(kind + 0.5);
    gl_Position = vec4(2.0 * position.x / viewport.x - 1.0, 1.0 - 2.0 * position.y / viewport.y,
                       0.0, 1.0);
}
