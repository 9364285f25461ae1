//
// far_polar -- polar_bench: the meshes the benchmarks run on.
//
#include "benchMeshes.h"

#include <algorithm>
#include <cmath>

namespace far_polar {
namespace bench {

ControlMesh MakeGlobe(int n, int targetFaces) {
    // 2n fan triangles + n faces per quad ring.
    int quadRings = std::max(2, (int)std::lround((double)targetFaces / n) - 2);
    int rings = quadRings + 1;  // latitude rings of vertices
    ControlMesh m;
    m.name = "globe" + std::to_string(n);
    m.numVertices = 2 + rings * n;
    m.positions.reserve(3 * (size_t)m.numVertices);
    const double pi = 3.14159265358979323846;
    auto push = [&](double x, double y, double z) {
        m.positions.push_back(x);
        m.positions.push_back(y);
        m.positions.push_back(z);
    };
    push(0, 0, 1);  // vertex 0: north pole
    for (int k = 1; k <= rings; ++k) {
        double theta = pi * k / (rings + 1);
        for (int h = 0; h < n; ++h) {
            double phi = 2.0 * pi * h / n;
            push(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        }
    }
    push(0, 0, -1);  // last vertex: south pole
    int south = m.numVertices - 1;
    auto ring = [&](int k, int h) { return 1 + (k - 1) * n + (h % n); };
    auto face = [&](std::initializer_list<int> v) {
        m.faceSizes.push_back((int)v.size());
        m.faceVertices.insert(m.faceVertices.end(), v);
    };
    // Counter-clockwise seen from outside.
    for (int h = 0; h < n; ++h)
        face({0, ring(1, h), ring(1, h + 1)});
    for (int k = 1; k < rings; ++k)
        for (int h = 0; h < n; ++h)
            face({ring(k, h), ring(k + 1, h), ring(k + 1, h + 1), ring(k, h + 1)});
    for (int h = 0; h < n; ++h)
        face({south, ring(rings, h + 1), ring(rings, h)});
    return m;
}

void AddGlobeUVs(ControlMesh& m, int n) {
    int rings = (m.numVertices - 2) / n;
    FVarChannel uv;
    // values: ring k (1..rings) column c (0..n) at (c / n, 1 - k / (rings + 1)),
    // then n north and n south pole corners.
    for (int k = 1; k <= rings; ++k)
        for (int c = 0; c <= n; ++c)
            uv.values.insert(uv.values.end(), {(double)c / n, 1.0 - (double)k / (rings + 1)});
    int north = rings * (n + 1), south = north + n;
    for (int h = 0; h < n; ++h)
        uv.values.insert(uv.values.end(), {(h + 0.5) / n, 1.0});
    for (int h = 0; h < n; ++h)
        uv.values.insert(uv.values.end(), {(h + 0.5) / n, 0.0});
    uv.numValues = (int)uv.values.size() / 2;
    auto val = [n](int k, int c) { return (k - 1) * (n + 1) + c; };
    // The faces in MakeGlobe()'s order.
    for (int h = 0; h < n; ++h)
        uv.valueIndices.insert(uv.valueIndices.end(), {north + h, val(1, h), val(1, h + 1)});
    for (int k = 1; k < rings; ++k)
        for (int h = 0; h < n; ++h)
            uv.valueIndices.insert(uv.valueIndices.end(),
                                   {val(k, h), val(k + 1, h), val(k + 1, h + 1), val(k, h + 1)});
    for (int h = 0; h < n; ++h)
        uv.valueIndices.insert(uv.valueIndices.end(),
                               {south + h, val(rings, h + 1), val(rings, h)});
    m.fvarChannels.assign(1, uv);
    m.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1);
}

}  // namespace bench
}  // namespace far_polar
