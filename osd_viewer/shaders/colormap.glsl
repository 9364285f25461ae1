// Diverging curvature colours: blue < 0, green ~ 0, red > 0 (twin of colormap.cpp).
// t = value / scale; the ramp is signed-square-root (the bar's ticks say so), so that
// small curvature stays visible next to large.
vec3 curvatureColor(float t) {
    t = clamp(t, -1.0, 1.0);
    t = sign(t) * sqrt(abs(t));
    vec3 green = vec3(0.15, 0.75, 0.2), cyan = vec3(0.1, 0.7, 0.85), blue = vec3(0.1, 0.2, 0.95);
    vec3 yellow = vec3(0.95, 0.85, 0.1), red = vec3(0.95, 0.12, 0.1);
    float a = abs(t);
    if (t < 0.0) return a < 0.5 ? mix(green, cyan, 2.0 * a) : mix(cyan, blue, 2.0 * a - 1.0);
    return a < 0.5 ? mix(green, yellow, 2.0 * a) : mix(yellow, red, 2.0 * a - 1.0);
}
