//
// far_polar tests -- shared helpers (paths, meshes, comparisons).
//
#ifndef FAR_POLAR_TESTS_TEST_UTILS_H
#define FAR_POLAR_TESTS_TEST_UTILS_H

#include "far_polar/controlMesh.h"
#include "far_polar/objIO.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace far_polar {
namespace test {

/// A file of the OpenSubdiv regression shapes copied into tests/data.
inline std::string ShapePath(std::string const& name) {
    return std::string(FAR_POLAR_SOURCE_DIR) + "/tests/data/opensubdiv-shapes/" + name;
}

/// A file under data/.
inline std::string DataPath(std::string const& name) {
    return std::string(FAR_POLAR_SOURCE_DIR) + "/data/" + name;
}

inline ControlMesh LoadShape(std::string const& name) {
    return ReadObj(ShapePath(name));
}

/// The diagonal of the control points' bounding box (the scale errors are
/// measured against).
inline double MeshSize(ControlMesh const& m) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int v = 0; v < m.numVertices; ++v)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], m.positions[3 * v + c]);
            hi[c] = std::max(hi[c], m.positions[3 * v + c]);
        }
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                     (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/// A polar cap: a pole of valence n at the origin, `rings` rings of quads
/// around it (radii 1, 2, ...), heights z(r, theta) from \p height. Vertex 0
/// is the pole; ring i (1-based) has vertices 1 + (i-1) n .. i n, link index j
/// at angle 2 pi j / n. The outer ring is the boundary.
template <class HeightFn>
ControlMesh PolarCap(int n, int rings, HeightFn height) {
    ControlMesh m;
    m.numVertices = 1 + rings * n;
    m.positions = {0.0, 0.0, height(0.0, 0.0)};
    for (int i = 1; i <= rings; ++i)
        for (int j = 0; j < n; ++j) {
            double t = 2.0 * M_PI * j / n;
            m.positions.insert(m.positions.end(),
                               {i * std::cos(t), i * std::sin(t), height(double(i), t)});
        }
    auto vid = [n](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * n + ((j % n) + n) % n; };
    for (int j = 0; j < n; ++j) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {0, vid(1, j), vid(1, j + 1)});
    }
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < n; ++j) {
            m.faceSizes.push_back(4);
            m.faceVertices.insert(m.faceVertices.end(),
                                  {vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)});
        }
    m.name = "cap" + std::to_string(n);
    return m;
}

inline ControlMesh FlatCap(int n, int rings = 4) {
    return PolarCap(n, rings, [](double, double) { return 0.0; });
}

/// A globe: poles at +-z of valence n, `rings` latitude rings of quads between
/// two fans (vertex 0 south, vertex 1 north, then the rings), centred at
/// x = \p cx.
inline ControlMesh Globe(int n, int rings, double cx = 0.0) {
    ControlMesh m;
    m.positions = {cx, 0.0, -1.0, cx, 0.0, 1.0};
    for (int i = 1; i <= rings; ++i) {
        double phi = M_PI * i / (rings + 1) - M_PI / 2;
        for (int j = 0; j < n; ++j) {
            double t = 2 * M_PI * j / n;
            m.positions.insert(m.positions.end(), {cx + std::cos(phi) * std::cos(t),
                                                   std::cos(phi) * std::sin(t), std::sin(phi)});
        }
    }
    m.numVertices = 2 + rings * n;
    auto ring = [n](int i, int j) { return 2 + (i - 1) * n + (j % n); };
    for (int j = 0; j < n; ++j) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {0, ring(1, j + 1), ring(1, j)});
        for (int i = 1; i < rings; ++i) {
            m.faceSizes.push_back(4);
            m.faceVertices.insert(m.faceVertices.end(),
                                  {ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
        }
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {1, ring(rings, j), ring(rings, j + 1)});
    }
    return m;
}

/// Table 1's radial right eigenvectors v^_k (links 0..5), k = 0..5.
inline std::array<std::array<double, 6>, 6> const& Table1RightEigenvectors() {
    static const std::array<std::array<double, 6>, 6> v = {{
        {1, 1, 1, 1, 1, 1},
        {0, 1, 2, 3, 4, 5},
        {0, 1, 2, 3, 4, 5},
        {-1.0 / 3, 2.0 / 3, 11.0 / 3, 26.0 / 3, 47.0 / 3, 74.0 / 3},
        {0, 2.0 / 3, 11.0 / 3, 26.0 / 3, 47.0 / 3, 74.0 / 3},
        {0, 2.0 / 3, 11.0 / 3, 26.0 / 3, 47.0 / 3, 74.0 / 3},
    }};
    return v;
}

/// op_k(t) of eq. (14): (1, c_t, s_t, 1, c_2t, s_2t) for k = 0..5.
inline double Table1Op(int k, double t) {
    double a = 2.0 * M_PI * t;
    switch (k) {
        case 1:
            return std::cos(a);
        case 2:
            return std::sin(a);
        case 4:
            return std::cos(2 * a);
        case 5:
            return std::sin(2 * a);
        default:
            return 1.0;
    }
}

/// Max |a - b| over two equally long arrays.
inline double MaxAbsDiff(std::vector<double> const& a, std::vector<double> const& b) {
    double d = 0.0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i)
        d = std::max(d, std::fabs(a[i] - b[i]));
    return a.size() == b.size() ? d : INFINITY;
}

}  // namespace test
}  // namespace far_polar

#endif
