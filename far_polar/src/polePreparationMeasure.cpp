//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The shape change of a pole preparation (polePreparation.h): point-to-
// triangle distances between two refined meshes, through a uniform grid.
//
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace far_polar {

namespace {

using V3 = std::array<double, 3>;

V3 sub(V3 a, V3 b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(V3 a, V3 b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 axpy(V3 p, double s, V3 d) {
    return {p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]};
}

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection 5.1.5).
V3 closestOnTriangle(V3 p, V3 a, V3 b, V3 c) {
    V3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0)
        return a;
    V3 bp = sub(p, b);
    double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3)
        return b;
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return axpy(a, d1 / (d1 - d3), ab);
    V3 cp = sub(p, c);
    double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6)
        return c;
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return axpy(a, d2 / (d2 - d6), ac);
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return axpy(b, (d4 - d3) / ((d4 - d3) + (d5 - d6)), sub(c, b));
    double den = 1.0 / (va + vb + vc);
    return axpy(axpy(a, vb * den, ab), vc * den, ac);
}

/// A triangulated level with a grid over its triangles' bounding boxes.
struct Surface {
    std::vector<double> x;                // 3 per vertex
    std::vector<std::array<int, 3>> tri;  // fan of each face from its first vertex
    double cell = 1.0;
    V3 lo{};
    std::unordered_map<int64_t, std::vector<int>> grid;

    V3 at(int v) const { return {x[3 * v], x[3 * v + 1], x[3 * v + 2]}; }
    int64_t key(int i, int j, int k) const {
        return (int64_t(i) * 73856093) ^ (int64_t(j) * 19349663) ^ (int64_t(k) * 83492791);
    }
    int cellOf(double c, int a) const { return (int)std::floor((c - lo[a]) / cell); }

    Surface(internal::PolarLevel const& L, std::vector<double> pts) : x(std::move(pts)) {
        size_t o = 0;
        double len = 0.0;
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            int s = L.faceSizes[f];
            for (int k = 1; k + 1 < s; ++k)
                tri.push_back(
                    {L.faceVertices[o], L.faceVertices[o + k], L.faceVertices[o + k + 1]});
            V3 d = sub(at(L.faceVertices[o]), at(L.faceVertices[o + 1]));
            len += std::sqrt(dot(d, d));
            o += s;
        }
        cell = std::max(1e-12, 2.0 * len / std::max(1, L.GetNumFaces()));
        lo = at(0);
        for (int v = 0; v < (int)x.size() / 3; ++v)
            for (int a = 0; a < 3; ++a)
                lo[a] = std::min(lo[a], x[3 * v + a]);
        for (int t = 0; t < (int)tri.size(); ++t) {
            std::array<int, 3> mn{}, mx{};
            for (int a = 0; a < 3; ++a) {
                double cmin = INFINITY, cmax = -INFINITY;
                for (int v : tri[t])
                    cmin = std::min(cmin, x[3 * v + a]), cmax = std::max(cmax, x[3 * v + a]);
                mn[a] = cellOf(cmin, a), mx[a] = cellOf(cmax, a);
            }
            for (int i = mn[0]; i <= mx[0]; ++i)
                for (int j = mn[1]; j <= mx[1]; ++j)
                    for (int k = mn[2]; k <= mx[2]; ++k)
                        grid[key(i, j, k)].push_back(t);
        }
    }

    /// Distance from p to the surface: grid shells until the best found is inside.
    double distance(V3 p) const {
        int c[3] = {cellOf(p[0], 0), cellOf(p[1], 1), cellOf(p[2], 2)};
        double best = INFINITY;
        for (int r = 0; r < 4096; ++r) {
            for (int i = -r; i <= r; ++i)
                for (int j = -r; j <= r; ++j)
                    for (int k = -r; k <= r; ++k) {
                        if (std::max({std::abs(i), std::abs(j), std::abs(k)}) != r)
                            continue;
                        auto it = grid.find(key(c[0] + i, c[1] + j, c[2] + k));
                        if (it == grid.end())
                            continue;
                        for (int t : it->second) {
                            V3 q =
                                closestOnTriangle(p, at(tri[t][0]), at(tri[t][1]), at(tri[t][2]));
                            V3 d = sub(p, q);
                            best = std::min(best, std::sqrt(dot(d, d)));
                        }
                    }
            if (best <= r * cell)
                break;
        }
        return best;
    }
};

}  // namespace

std::vector<double> MeasurePreparationShapeChange(ControlMesh const& mesh,
                                                  PolePreparationOptions const& options,
                                                  int level) {
    PolarRefiner::Options po;
    po.preparePoles = true;
    po.preparation = options;
    po.minValence = options.minValence;
    PolarRefiner prep(mesh, po);
    PolarRefiner::Options co;
    co.scheme = SubdivisionScheme::Catmark;
    PolarRefiner cc(mesh, co);
    prep.RefineUniform(level);
    cc.RefineUniform(level);
    Surface a(prep.GetLevelData(level), RefinePositions(prep, mesh.positions, level));
    Surface b(cc.GetLevelData(level), RefinePositions(cc, mesh.positions, level));
    PreparedCage const& cage = *prep.GetPreparation();
    // The prepared poles, and the spot of each.
    std::vector<V3> poles;
    std::vector<int> spotOf;
    for (size_t s = 0; s < cage.spots.size(); ++s)
        if (cage.spots[s].polar) {
            int v = cage.spots[s].preparedPole;
            poles.push_back({cage.mesh.positions[3 * v], cage.mesh.positions[3 * v + 1],
                             cage.mesh.positions[3 * v + 2]});
            spotOf.push_back((int)s);
        }
    std::vector<double> out(cage.spots.size(), -1.0);
    for (int s : spotOf)
        out[s] = 0.0;
    if (poles.empty())
        return out;
    auto nearest = [&](V3 p) {
        int best = 0;
        double bd = INFINITY;
        for (size_t i = 0; i < poles.size(); ++i) {
            V3 d = sub(p, poles[i]);
            if (dot(d, d) < bd)
                bd = dot(d, d), best = (int)i;
        }
        return spotOf[best];
    };
    for (Surface const* from : {&a, &b}) {
        Surface const& to = from == &a ? b : a;
        for (int v = 0; v < (int)from->x.size() / 3; ++v) {
            V3 p = from->at(v);
            int s = nearest(p);
            out[s] = std::max(out[s], to.distance(p));
        }
    }
    V3 lo = {mesh.positions[0], mesh.positions[1], mesh.positions[2]}, hi = lo;
    for (int v = 0; v < mesh.numVertices; ++v)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], mesh.positions[3 * v + k]);
            hi[k] = std::max(hi[k], mesh.positions[3 * v + k]);
        }
    double diag = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
    for (double& d : out)
        if (d > 0)
            d /= diag;
    return out;
}

}  // namespace far_polar
