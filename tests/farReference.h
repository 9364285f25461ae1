//
// far_polar tests -- OpenSubdiv Far as the reference: multi-level uniform
// Catmull-Clark refinement of a ControlMesh in double precision, and
// point-set comparison (Far numbers vertices differently from a level-by-level
// rebuild).
//
#ifndef FAR_POLAR_TESTS_FAR_REFERENCE_H
#define FAR_POLAR_TESTS_FAR_REFERENCE_H

#include "far_polar/controlMesh.h"
#include "far_polar/farDescriptor.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <memory>
#include <unordered_map>
#include <vector>

namespace far_polar {
namespace test {

struct Point3 {
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0.0; }
    void AddWithWeight(Point3 const& s, double w) {
        for (int c = 0; c < 3; ++c)
            p[c] += w * s.p[c];
    }
};

/// Applies a Far stencil table in double through its own UpdateValues
/// (3 doubles per element in, 3 per stencil out).
template <class Table>
std::vector<double> ApplyTable(Table const& t, std::vector<double> const& src) {
    std::vector<Point3> s(src.size() / 3), d(t.GetNumStencils());
    for (size_t i = 0; i < s.size(); ++i)
        for (int c = 0; c < 3; ++c)
            s[i].p[c] = src[3 * i + c];
    t.UpdateValues(s, d);
    std::vector<double> out(3 * d.size());
    for (size_t i = 0; i < d.size(); ++i)
        for (int c = 0; c < 3; ++c)
            out[3 * i + c] = d[i].p[c];
    return out;
}

struct FarResult {
    std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner;  ///< null if Far rejected it
    std::vector<std::vector<double>> positions;                 ///< per level, 3 per vertex
    std::vector<int> numFaces;                                  ///< per level
};

/// Far's refiner over raw descriptor arrays (holes included, and the
/// face-varying channels when \p fvar is given), unrefined; null when Far
/// rejects the topology.
inline std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> FarRefinerFromArrays(
    int numVertices, std::vector<int> const& sizes, std::vector<int> const& verts,
    std::vector<int> const& creasePairs, std::vector<float> const& creases,
    std::vector<int> const& cornerVerts, std::vector<float> const& corners,
    std::vector<int> const& holes, OpenSubdiv::Sdc::Options const& sdc,
    std::vector<FVarChannel> const* fvar = nullptr) {
    namespace Far = OpenSubdiv::Far;
    Far::TopologyDescriptor d;
    d.numVertices = numVertices;
    d.numFaces = (int)sizes.size();
    d.numVertsPerFace = sizes.data();
    d.vertIndicesPerFace = verts.data();
    d.numCreases = (int)creases.size();
    d.creaseVertexIndexPairs = creasePairs.data();
    d.creaseWeights = creases.data();
    d.numCorners = (int)corners.size();
    d.cornerVertexIndices = cornerVerts.data();
    d.cornerWeights = corners.data();
    d.numHoles = (int)holes.size();
    d.holeIndices = holes.data();
    std::vector<Far::TopologyDescriptor::FVarChannel> channels(fvar ? fvar->size() : 0);
    for (size_t c = 0; c < channels.size(); ++c) {
        channels[c].numValues = (*fvar)[c].numValues;
        channels[c].valueIndices = (*fvar)[c].valueIndices.data();
    }
    d.numFVarChannels = (int)channels.size();
    d.fvarChannels = channels.data();
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    return std::unique_ptr<Far::TopologyRefiner>(
        Factory::Create(d, Factory::Options(OpenSubdiv::Sdc::SCHEME_CATMARK, sdc)));
}

/// Far's own refiner for \p m, refined uniformly to \p level (full topology
/// in the last level, so that PrimvarRefiner::Limit may run on it), with the
/// mesh's face-varying channels when \p withFVar; null when Far rejects the
/// topology.
inline std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> FarRefiner(ControlMesh const& m, int level,
                                                                    bool withFVar = false) {
    auto r = CreateFarTopologyRefiner(m, withFVar);
    if (!r)
        return r;
    OpenSubdiv::Far::TopologyRefiner::UniformOptions uo(level);
    uo.fullTopologyInLastLevel = true;
    r->RefineUniform(uo);
    return r;
}

/// Far's own multi-level uniform Catmull-Clark refinement to \p level.
inline FarResult FarRefine(ControlMesh const& m, int level) {
    namespace Far = OpenSubdiv::Far;
    FarResult out;
    out.refiner = FarRefiner(m, level);
    if (!out.refiner)
        return out;
    Far::TopologyRefiner const& r = *out.refiner;
    std::vector<Point3> cur(m.numVertices);
    for (int v = 0; v < m.numVertices; ++v)
        for (int c = 0; c < 3; ++c)
            cur[v].p[c] = m.positions[3 * v + c];
    Far::PrimvarRefinerReal<double> pr(r);
    for (int l = 0; l <= level; ++l) {
        if (l > 0) {
            std::vector<Point3> next(r.GetLevel(l).GetNumVertices());
            pr.Interpolate(l, cur, next);
            cur.swap(next);
        }
        std::vector<double> flat(3 * cur.size());
        for (size_t v = 0; v < cur.size(); ++v)
            for (int c = 0; c < 3; ++c)
                flat[3 * v + c] = cur[v].p[c];
        out.positions.push_back(std::move(flat));
        out.numFaces.push_back(r.GetLevel(l).GetNumFaces());
    }
    return out;
}

/// A spatial hash of a point set for nearest-point queries within \p cell.
class PointIndex {
public:
    PointIndex(std::vector<double> const& pts, double cell) : _pts(pts), _cell(cell) {
        for (size_t i = 0; i < pts.size() / 3; ++i)
            _grid[key(&pts[3 * i], 0, 0, 0)].push_back((int)i);
    }
    /// Distance from \p q to the nearest point (INFINITY if none within a cell).
    double Nearest(double const* q, int* which = nullptr) const {
        double best = INFINITY;
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    auto it = _grid.find(key(q, dx, dy, dz));
                    if (it == _grid.end())
                        continue;
                    for (int i : it->second) {
                        double d = 0.0;
                        for (int c = 0; c < 3; ++c)
                            d = std::max(d, std::fabs(_pts[3 * i + c] - q[c]));
                        if (d < best) {
                            best = d;
                            if (which)
                                *which = i;
                        }
                    }
                }
        return best;
    }

private:
    long long key(double const* p, int dx, int dy, int dz) const {
        long long x = (long long)std::floor(p[0] / _cell) + dx;
        long long y = (long long)std::floor(p[1] / _cell) + dy;
        long long z = (long long)std::floor(p[2] / _cell) + dz;
        return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL);
    }
    std::vector<double> const& _pts;
    double _cell;
    std::unordered_map<long long, std::vector<int>> _grid;
};

/// Largest distance from a point of \p a to its nearest point in \p b
/// (a one-to-one match is checked by the caller via sizes).
inline double PointSetDistance(std::vector<double> const& a, std::vector<double> const& b,
                               double cell = 1e-7) {
    PointIndex index(b, cell);
    double worst = 0.0;
    for (size_t i = 0; i < a.size() / 3; ++i)
        worst = std::max(worst, index.Nearest(&a[3 * i]));
    return worst;
}

}  // namespace test
}  // namespace far_polar

#endif
