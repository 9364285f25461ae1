in vec2 vUv;
in vec4 vColor;
flat in int vKind;
uniform sampler2D font;
out vec4 fragColor;
void main() {
    if (vKind == 1) {
        float a = texture(font, vUv).r;
        if (a < 0.5) discard;
        fragColor = vColor;
    } else if (vKind == 2) {
        fragColor = vec4(curvatureColor(vUv.x), 1.0);
    } else {
        fragColor = vColor;
    }
}
