// Limit display, GLSL path: evaluates patch gl_PrimitiveID of one patch array
// with Osd's patch basis (Osd::GLSLPatchShaderSource::GetPatchBasisShaderSource(),
// prepended with OSD_PATCH_BASIS_GLSL defined). The table's buffers are
// texture buffers in the layout Osd::GLPatchTable gives them: the point space
// (one RGB32F texel per point: numPoints high parts, then the low parts of
// the double points), the patch index buffer, the patch params (3 ints).
// The sums run over the points minus the patch's first point, differences
// taken from the high and low parts: the derivatives of the small deep ring
// patches keep their digits in float (their weights sum to 0).
layout(quads, equal_spacing, ccw) in;

uniform samplerBuffer points;
uniform int numPoints;
uniform isamplerBuffer patchIndices;
uniform isamplerBuffer patchParams;
uniform int patchType;        // OSD_PATCH_DESCRIPTOR_REGULAR or _GREGORY_BASIS
uniform int indexBase;        // the array's first index
uniform int stride;           // control points per patch
uniform int primitiveIdBase;  // the array's first patch
uniform mat4 modelView;
uniform mat4 projection;

out vec3 vPosition;  // eye space
out vec3 vNormal;    // eye space
out vec3 vCurvature;
out vec2 vUV;  // (no UVs on the limit display)

void main() {
    int patchId = primitiveIdBase + gl_PrimitiveID;
    ivec3 p = texelFetch(patchParams, patchId).xyz;
    OsdPatchParam param = OsdPatchParamInit(p.x, p.y, intBitsToFloat(p.z));
    float wP[20], wDs[20], wDt[20], wDss[20], wDst[20], wDtt[20];
    float s = gl_TessCoord.x, t = gl_TessCoord.y;
    int n = OsdEvaluatePatchBasisNormalized(patchType, param, s, t, wP, wDs, wDt, wDss, wDst,
                                            wDtt);
    vec3 P = vec3(0.0), Ds = vec3(0.0), Dt = vec3(0.0);
    vec3 Dss = vec3(0.0), Dst = vec3(0.0), Dtt = vec3(0.0);
    int first = indexBase + (patchId - primitiveIdBase) * stride;
    int i0 = texelFetch(patchIndices, first).x;
    vec3 hi0 = texelFetch(points, i0).xyz, lo0 = texelFetch(points, numPoints + i0).xyz;
    for (int k = 0; k < n; ++k) {
        int i = texelFetch(patchIndices, first + k).x;
        vec3 x = (texelFetch(points, i).xyz - hi0) + (texelFetch(points, numPoints + i).xyz - lo0);
        P += wP[k] * x;
        Ds += wDs[k] * x;
        Dt += wDt[k] * x;
        Dss += wDss[k] * x;
        Dst += wDst[k] * x;
        Dtt += wDtt[k] * x;
    }
    P += hi0 + lo0;  // the position weights sum to 1
    vec3 N = cross(Ds, Dt);
    float has = 1.0, K = 0.0, H = 0.0;
    if (dot(N, N) <= 1e-12 * dot(Ds, Ds) * dot(Ds, Ds)) {
        N = cross(Ds, Dst);  // the pole of a pole corner: Dt vanishes at s = 0
        has = 0.0;
    }
    N = normalize(N);
    if (has > 0.0) {
        float E = dot(Ds, Ds), F = dot(Ds, Dt), G = dot(Dt, Dt);
        float L = dot(Dss, N), M = dot(Dst, N), NN = dot(Dtt, N);
        float det = E * G - F * F;
        K = (L * NN - M * M) / det;
        H = (E * NN - 2.0 * F * M + G * L) / (2.0 * det);
    }
    vec4 e = modelView * vec4(P, 1.0);
    vPosition = e.xyz;
    vNormal = mat3(modelView) * N;
    vCurvature = vec3(K, H, has);
    vUV = vec2(0.0);
    gl_Position = projection * e;
}
