// Diverging curvature colours: blue < 0, green ~ 0, red > 0 (twin of colormap.cpp).
vec3 curvatureColor(float t) {
    t = clamp(t, -1.0, 1.0);
    vec3 green = vec3(0.15, 0.75, 0.2), cyan = vec3(0.1, 0.7, 0.85), blue = vec3(0.1, 0.2, 0.95);
    vec3 yellow = vec3(0.95, 0.85, 0.1), red = vec3(0.95, 0.12, 0.1);
    float a = abs(t);
    if (t < 0.0) return a < 0.5 ? mix(green, cyan, 2.0 * a) : mix(cyan, blue, 2.0 * a - 1.0);
    return a < 0.5 ? mix(green, yellow, 2.0 * a) : mix(yellow, red, 2.0 * a - 1.0);
}
