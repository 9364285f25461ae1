// Display modes: 0 shaded, 1 Gaussian map, 2 mean map, 3 reflection lines, 4 flat colour,
// 5 checker texture through vUV.
in vec3 vPosition;
in vec3 vNormal;
in vec3 vCurvature;
in vec2 vUV;

uniform int mode;
uniform float scale;     // colour-map scale: value / scale in [-1, 1]
uniform vec3 baseColor;
uniform float stripes;   // reflection stripes across the view
uniform float checks;    // texture: checker squares per unit of UV (16: squares of 1/16)

out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(-vPosition);
    if (!gl_FrontFacing) n = -n;
    if (mode == 4) {
        fragColor = vec4(baseColor, 1.0);
        return;
    }
    vec3 l1 = normalize(vec3(0.4, 0.7, 1.0)), l2 = normalize(vec3(-0.6, -0.2, 0.5));
    float diffuse = 0.2 + 0.65 * max(dot(n, l1), 0.0) + 0.2 * max(dot(n, l2), 0.0);
    float spec = pow(max(dot(reflect(-l1, n), v), 0.0), 40.0);
    if (mode == 3) {
        // Reflection lines: stripes of an environment of parallel light bars,
        // looked up with the reflected view ray (uniform in its angle).
        vec3 r = reflect(-v, n);
        float angle = asin(clamp(r.x, -1.0, 1.0));
        float s = 0.5 + 0.5 * cos(angle * stripes);
        float w = fwidth(s);
        float bar = smoothstep(0.5 - w, 0.5 + w, s);
        fragColor = vec4(mix(vec3(0.08), vec3(0.95), bar) * (0.55 + 0.45 * diffuse), 1.0);
        return;
    }
    if (mode == 5) {
        // A checker of squares 1/checks of UV space with a thin dark grid line on
        // every square's edge; the squares are tinted by u (hue once around over
        // u in [0, 1]) so that a jump in u (a seam) shows as a jump in colour.
        vec2 c = vUV * checks;
        float parity = mod(floor(c.x) + floor(c.y), 2.0);
        vec3 hue = 0.5 + 0.5 * cos(6.2831853 * (vUV.x + vec3(0.0, 0.33, 0.67)));
        vec3 light = mix(vec3(0.96), hue, 0.4), dark = mix(vec3(0.3), 0.6 * hue, 0.5);
        vec3 albedo = mix(light, dark, parity);
        vec2 edge = abs(fract(c + 0.5) - 0.5);  // 0 on a square's edge
        vec2 aa = fwidth(c);
        vec2 line = 1.0 - smoothstep(vec2(0.015), vec2(0.015) + aa, edge);
        albedo = mix(albedo, vec3(0.08), max(line.x, line.y));
        fragColor = vec4(albedo * (0.35 + 0.7 * diffuse) + 0.12 * spec, 1.0);
        return;
    }
    vec3 albedo = baseColor;
    if (mode == 1 || mode == 2) {
        float value = mode == 1 ? vCurvature.x : vCurvature.y;
        albedo = curvatureColor(value / scale);
        // Vertices without curvature (Catmark limit: no 2nd derivatives) turn grey.
        albedo = mix(vec3(0.55), albedo, clamp(vCurvature.z, 0.0, 1.0));
        fragColor = vec4(albedo * (0.45 + 0.6 * diffuse) + 0.15 * spec, 1.0);
        return;
    }
    fragColor = vec4(albedo * diffuse + 0.35 * spec, 1.0);
}
