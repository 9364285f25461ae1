//
// far_polar tests -- meshes with texture coordinates (face-varying channel 0)
// shared by faceVarying_test, stencilIO_test, consumeStencils_test and
// polarRefineTool_test:
// a dome whose UVs are the (x, y) of its control points (one value per
// vertex, continuous at the pole) and a UV sphere in Blender's layout (a seam
// through each pole: every fan triangle has its own pole value; a u-seam from
// pole to pole).
//
#ifndef FAR_POLAR_TESTS_UV_MESHES_H
#define FAR_POLAR_TESTS_UV_MESHES_H

#include "far_polar/controlMesh.h"
#include "far_polar/objIO.h"

#include <cmath>
#include <string>
#include <vector>

namespace far_polar {
namespace test {

/// A UV value with Far's primvar buffer interface (Far::PrimvarRefiner).
struct UV {
    double v[2] = {0, 0};
    void Clear() { v[0] = v[1] = 0.0; }
    void AddWithWeight(UV const& s, double w) {
        v[0] += w * s.v[0];
        v[1] += w * s.v[1];
    }
};

/// A dome: a pole of valence \p n at (0, 0, 2), \p rings rings of quads (ring
/// k at radius k (1 + \p wobble sin 3a) at angle a, height 2 - 0.05 k^2,
/// twisted by 0.1 k / n of a turn); UVs are the (x, y) of the control points
/// (valueIndices = faceVertices), so the channel is continuous over the polar
/// configuration.
inline ControlMesh UvDome(int n, int rings, double wobble = 0.0) {
    ControlMesh m;
    m.name = "uvdome" + std::to_string(n);
    auto vid = [n](int k, int h) { return k == 0 ? 0 : 1 + (k - 1) * n + ((h % n) + n) % n; };
    m.numVertices = 1 + rings * n;
    m.positions = {0.0, 0.0, 2.0};
    for (int k = 1; k <= rings; ++k)
        for (int h = 0; h < n; ++h) {
            double a = 2.0 * M_PI * (h + 0.1 * k) / n, r = k * (1.0 + wobble * std::sin(3.0 * a));
            m.positions.insert(m.positions.end(),
                               {r * std::cos(a), r * std::sin(a), 2.0 - 0.05 * k * k});
        }
    for (int h = 0; h < n; ++h) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {vid(0, 0), vid(1, h), vid(1, h + 1)});
    }
    for (int k = 1; k < rings; ++k)
        for (int h = 0; h < n; ++h) {
            m.faceSizes.push_back(4);
            m.faceVertices.insert(m.faceVertices.end(),
                                  {vid(k, h), vid(k + 1, h), vid(k + 1, h + 1), vid(k, h + 1)});
        }
    FVarChannel uv;
    uv.numValues = m.numVertices;
    uv.valueIndices = m.faceVertices;
    for (int v = 0; v < m.numVertices; ++v)
        uv.values.insert(uv.values.end(), {m.positions[3 * v], m.positions[3 * v + 1]});
    m.fvarChannels.push_back(uv);
    return m;
}

/// A UV sphere in Blender's layout: \p n segments, \p rings - 1 latitude
/// rings between two poles (valence n). UVs: u = j / n along the segments
/// (column n repeats column 0's vertices with u = 1: the u-seam), v = 1 - i /
/// rings down the latitudes; each pole has n values, one per fan triangle, at
/// the u of the triangle's centroid ((j + 1/2) / n): a seam along every spoke.
inline ControlMesh UvSphere(int n, int rings) {
    ControlMesh m;
    m.name = "uvsphere" + std::to_string(n) + "x" + std::to_string(rings);
    int R = rings - 1;  // latitude rings of n vertices
    m.numVertices = 2 + R * n;
    int north = 0, south = 1 + R * n;
    auto vid = [n](int i, int j) { return 1 + (i - 1) * n + ((j % n) + n) % n; };  // i = 1..R
    m.positions = {0.0, 0.0, 1.0};
    for (int i = 1; i <= R; ++i) {
        double phi = M_PI * i / rings;
        for (int j = 0; j < n; ++j) {
            double t = 2.0 * M_PI * j / n;
            m.positions.insert(m.positions.end(), {std::sin(phi) * std::cos(t),
                                                   std::sin(phi) * std::sin(t), std::cos(phi)});
        }
    }
    m.positions.insert(m.positions.end(), {0.0, 0.0, -1.0});
    // UV values: the grid (i = 1..R, j = 0..n), then n north and n south pole values.
    FVarChannel uv;
    auto gridValue = [n](int i, int j) { return (i - 1) * (n + 1) + j; };
    for (int i = 1; i <= R; ++i)
        for (int j = 0; j <= n; ++j)
            uv.values.insert(uv.values.end(), {double(j) / n, 1.0 - double(i) / rings});
    int northValue = R * (n + 1), southValue = northValue + n;
    for (int j = 0; j < n; ++j)
        uv.values.insert(uv.values.end(), {(j + 0.5) / n, 1.0});
    for (int j = 0; j < n; ++j)
        uv.values.insert(uv.values.end(), {(j + 0.5) / n, 0.0});
    uv.numValues = (int)uv.values.size() / 2;
    auto face = [&](std::vector<int> const& v, std::vector<int> const& t) {
        m.faceSizes.push_back((int)v.size());
        m.faceVertices.insert(m.faceVertices.end(), v.begin(), v.end());
        uv.valueIndices.insert(uv.valueIndices.end(), t.begin(), t.end());
    };
    for (int j = 0; j < n; ++j)
        face({north, vid(1, j), vid(1, j + 1)},
             {northValue + j, gridValue(1, j), gridValue(1, j + 1)});
    for (int i = 1; i < R; ++i)
        for (int j = 0; j < n; ++j)
            face({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)},
                 {gridValue(i, j), gridValue(i + 1, j), gridValue(i + 1, j + 1),
                  gridValue(i, j + 1)});
    for (int j = 0; j < n; ++j)
        face({south, vid(R, j + 1), vid(R, j)},
             {southValue + j, gridValue(R, j + 1), gridValue(R, j)});
    m.fvarChannels.push_back(uv);
    return m;
}

/// Writes \p mesh (positions, faces, channel 0 as vt) to \p path, with the
/// OBJ tag `t facevaryinginterpolateboundary 1/0/0 K` when \p fvarMode >= 0.
inline void WriteUvObj(std::string const& path, ControlMesh const& mesh, int fvarMode) {
    std::string header = "# " + mesh.name + "\n";
    if (fvarMode >= 0)
        header += "t facevaryinginterpolateboundary 1/0/0 " + std::to_string(fvarMode) + "\n";
    WriteObj(path, mesh.positions, mesh.faceSizes, mesh.faceVertices, nullptr, header,
             &mesh.fvarChannels.at(0));
}

}  // namespace test
}  // namespace far_polar

#endif  // FAR_POLAR_TESTS_UV_MESHES_H
