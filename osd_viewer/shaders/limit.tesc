// Limit display, GLSL path: one tessellation rate per patch (tessLevels, a
// texture buffer made by MeshBuffers): the CPU tessellation's rate per ptex
// face divided by the patch's share of it, so that a patch edge shared with
// two half-size patches has twice their samples (no T-junction cracks).
layout(vertices = 1) out;
uniform samplerBuffer tessLevels;
uniform int primitiveIdBase;
void main() {
    float level = texelFetch(tessLevels, primitiveIdBase + gl_PrimitiveID).x;
    gl_TessLevelOuter[0] = level;
    gl_TessLevelOuter[1] = level;
    gl_TessLevelOuter[2] = level;
    gl_TessLevelOuter[3] = level;
    gl_TessLevelInner[0] = level;
    gl_TessLevelInner[1] = level;
}
