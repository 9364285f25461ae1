//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// One refinement step (see polarStep.h), in five parts: record Far's rows,
// carry the configurations, assemble the operator (Far's rows, the polar rows,
// the moments), split the fan-corner quads, carry the tags.
//
#include "polarStep.h"

#include "far_polar/error.h"
#include "far_polar/polarScheme.h"
#include "polarRows.h"

#include <opensubdiv/sdc/crease.h>

namespace far_polar {
namespace internal {

namespace {

/// An upper bound on the merged weights of Far's level-1 rows: a face point
/// reads its face's vertices, an edge point at most its two vertices and the
/// vertices of its faces, a vertex point at most itself and the vertices of
/// its faces; summed over the level, C + 2E + V + 2 * sum |f|^2 (C corners).
size_t farRowsBound(Far::TopologyLevel const& L0) {
    size_t corners = 0, squares = 0;
    for (int f = 0; f < L0.GetNumFaces(); ++f) {
        size_t n = L0.GetFaceVertices(f).size();
        corners += n;
        squares += n * n;
    }
    return corners + 2 * (size_t)L0.GetNumEdges() + (size_t)L0.GetNumVertices() + 2 * squares;
}

/// Far's Catmull-Clark weights for every child vertex of \p refiner's level 1.
RowRecorder recordFarRows(Far::TopologyRefiner const& refiner, int numParentVertices) {
    RowRecorder rec(refiner.GetLevel(1).GetNumVertices(), numParentVertices,
                    farRowsBound(refiner.GetLevel(0)));
    Far::PrimvarRefinerReal<double> primvar(refiner);
    RowRecorder::SrcArray src;
    auto dst = rec.Rows();
    primvar.Interpolate(1, src, dst);
    rec.Finish();
    return rec;
}

/// Which C^2PS rule, if any, replaces Far's row of a child vertex.
struct PolarRow {
    int kind;  // -1 Far's row; else a PolarRowKind: 0 pole, 1 1-link, 2 2-link
    int config, j;
};

/// What carrying the configurations tells the later parts.
struct CarriedConfigs {
    std::vector<PolarRow> polarRow;  ///< per child vertex
    std::vector<int> splitQuadOf;    ///< per child face: its configuration if a fan-corner quad
};

/// The configurations of the next level (valence 2n, fan faces filled in by
/// splitFanQuads()), and the polar rows and fan-corner quads they imply.
CarriedConfigs carryConfigurations(PolarLevel const& cur, Far::TopologyLevel const& L0,
                                   Far::TopologyLevel const& L1, PolarLevel& next) {
    CarriedConfigs out;
    out.polarRow.assign(L1.GetNumVertices(), PolarRow{-1, -1, -1});
    out.splitQuadOf.assign(L1.GetNumFaces(), -1);
    next.poles.resize(cur.poles.size());
    for (size_t c = 0; c < cur.poles.size(); ++c) {
        PolarConfig const& cfg = cur.poles[c];
        PolarConfig& nc = next.poles[c];
        int n = cfg.GetValence();
        nc.pole = L0.GetVertexChildVertex(cfg.pole);
        nc.link1.resize(2 * n);
        nc.link2.resize(2 * n);
        for (int h = 0; h < n; ++h) {
            int q = cfg.link1[h], qn = cfg.link1[(h + 1) % n];
            int radial = L0.FindEdge(cfg.pole, q), rim = L0.FindEdge(q, qn);
            FAR_POLAR_CHECK(radial >= 0 && rim >= 0, "polar configuration lost an edge");
            nc.link1[2 * h] = L0.GetEdgeChildVertex(radial);
            nc.link1[2 * h + 1] = L0.GetFaceChildVertex(cfg.fanFaces[h]);
            nc.link2[2 * h] = L0.GetVertexChildVertex(q);
            nc.link2[2 * h + 1] = L0.GetEdgeChildVertex(rim);
            for (int f : L0.GetFaceChildFaces(cfg.fanFaces[h])) {
                auto fv = L1.GetFaceVertices(f);
                for (int k = 0; k < fv.size(); ++k)
                    if (fv[k] == nc.pole)
                        out.splitQuadOf[f] = (int)c;
            }
        }
        out.polarRow[nc.pole] = PolarRow{0, (int)c, 0};
        for (int j = 0; j < 2 * n; ++j) {
            out.polarRow[nc.link1[j]] = PolarRow{1, (int)c, j};
            out.polarRow[nc.link2[j]] = PolarRow{2, (int)c, j};
        }
    }
    return out;
}

/// The operator [V_m | M_m] -> [V_m+1 | M_m+1]: Far's rows, the polar rows
/// where \p polarRow says so, then the five refined moments of every pole.
SparseRows assembleOperator(PolarLevel const& cur, RowRecorder const& rec,
                            std::vector<PolarRow> const& polarRow, bool uniform2Link) {
    int V1 = (int)polarRow.size();
    SparseRows op;
    op.numColumns = cur.GetExtendedSize();
    // Far's rows where they are kept; a polar row has at most 16 weights
    // (rule 3: three spline weights on each link, the pole, five moments).
    size_t reserve = 0;
    for (int r = 0; r < V1; ++r)
        reserve += polarRow[r].kind < 0 ? rec.Size(r) : 16;
    reserve += 6 * kNumMoments * cur.poles.size();
    op.indices.reserve(reserve);
    op.weights.reserve(reserve);
    op.offsets.reserve(V1 + 5 * cur.poles.size() + 1);
    auto add = [&op](int col, double w) { op.Add(col, w); };
    for (int r = 0; r < V1; ++r) {
        PolarRow const& pr = polarRow[r];
        if (pr.kind < 0) {
            int s = rec.Size(r);
            int const* idx = rec.Indices(r);
            double const* w = rec.Weights(r);
            for (int k = 0; k < s; ++k)
                op.Add(idx[k], w[k]);
        } else {
            AddPolarRow(add, cur.poles[pr.config], cur.GetMomentIndex(pr.config, 0),
                        PolarRowKind(pr.kind), pr.j, uniform2Link);
        }
        op.EndRow();
    }
    for (size_t c = 0; c < cur.poles.size(); ++c)
        for (int k = 0; k < kNumMoments; ++k) {
            AddFourierRow(add, PolarScheme::RefinedMoment(Moment(k)), cur.poles[c].pole,
                          cur.GetMomentIndex((int)c, 0));
            op.EndRow();
        }
    return op;
}

/// Far's faces of level 1 as the next level's faces, with every fan-corner
/// quad (pole, E_h, F_h, E_h+1) split into (pole, E_h, F_h) and (pole, F_h, E_h+1).
void splitFanQuads(Far::TopologyLevel const& L1, std::vector<int> const& splitQuadOf,
                   PolarLevel& next) {
    int nf1 = L1.GetNumFaces();
    size_t split = 0;  // each fan-corner quad becomes two triangles
    for (int c : splitQuadOf)
        split += c >= 0;
    next.faceSizes.reserve(nf1 + split);
    next.poleTriangle.reserve(nf1 + split);
    next.faceVertices.reserve(4 * (size_t)nf1 + 2 * split);
    for (PolarConfig& nc : next.poles)
        nc.fanFaces.assign(nc.link1.size(), -1);
    // position of each new 1-link vertex in its configuration
    std::vector<int> linkPos(next.numVertices, -1);
    for (PolarConfig const& nc : next.poles)
        for (size_t j = 0; j < nc.link1.size(); ++j)
            linkPos[nc.link1[j]] = (int)j;
    for (int f = 0; f < nf1; ++f) {
        auto fv = L1.GetFaceVertices(f);
        if (splitQuadOf[f] < 0) {
            next.faceSizes.push_back(fv.size());
            for (int k = 0; k < fv.size(); ++k)
                next.faceVertices.push_back(fv[k]);
            next.poleTriangle.push_back(0);
            continue;
        }
        PolarConfig& nc = next.poles[splitQuadOf[f]];
        int k = 0;
        while (fv[k] != nc.pole)
            ++k;
        int a = fv[(k + 1) % 4], F = fv[(k + 2) % 4], b = fv[(k + 3) % 4];
        int ja = linkPos[a], jF = linkPos[F], jb = linkPos[b];
        int N = (int)nc.link1.size();
        FAR_POLAR_CHECK(ja >= 0 && jF == (ja + 1) % N && jb == (ja + 2) % N,
                        "fan corner quad is not (pole, E_h, F_h, E_h+1)");
        nc.fanFaces[ja] = next.GetNumFaces();
        next.faceSizes.push_back(3);
        next.faceVertices.insert(next.faceVertices.end(), {nc.pole, a, F});
        next.poleTriangle.push_back(1);
        nc.fanFaces[jF] = next.GetNumFaces();
        next.faceSizes.push_back(3);
        next.faceVertices.insert(next.faceVertices.end(), {nc.pole, F, b});
        next.poleTriangle.push_back(1);
    }
}

/// Edge and vertex sharpness of the refined level, derived from the parent
/// level as Far derives it (Vtr's Refinement: infinite sharpness is kept,
/// semi-sharp values decrease by the Sdc creasing rule -- uniform, or Chaikin's
/// at each end vertex over its incident edges). Reading it from Far's refined
/// level instead would need Far's full topology there, which costs 20 times
/// the refinement itself.
void carryTags(Far::TopologyLevel const& L0, Sdc::Options const& sdc, PolarLevel& next) {
    Sdc::Crease creasing(sdc);
    std::vector<float> incident;
    for (int e = 0; e < L0.GetNumEdges(); ++e) {
        float s = L0.GetEdgeSharpness(e);
        if (s <= 0.0f)
            continue;
        auto ev = L0.GetEdgeVertices(e);
        int mid = L0.GetEdgeChildVertex(e);
        for (int k = 0; k < 2; ++k) {
            float cs = s;
            if (!Sdc::Crease::IsInfinite(s)) {
                if (creasing.IsUniform()) {
                    cs = creasing.SubdivideUniformSharpness(s);
                } else {
                    auto ve = L0.GetVertexEdges(ev[k]);
                    incident.resize(ve.size());
                    for (int i = 0; i < ve.size(); ++i)
                        incident[i] = L0.GetEdgeSharpness(ve[i]);
                    cs = creasing.SubdivideEdgeSharpnessAtVertex(s, ve.size(), incident.data());
                }
            }
            if (cs > 0.0f) {
                next.creaseVertexPairs.push_back(L0.GetVertexChildVertex(ev[k]));
                next.creaseVertexPairs.push_back(mid);
                next.creaseSharpness.push_back(cs);
            }
        }
    }
    for (int v = 0; v < L0.GetNumVertices(); ++v) {
        float s = L0.GetVertexSharpness(v);
        if (s <= 0.0f)
            continue;
        float cs = creasing.SubdivideVertexSharpness(s);
        if (cs > 0.0f) {
            next.cornerVertices.push_back(L0.GetVertexChildVertex(v));
            next.cornerSharpness.push_back(cs);
        }
    }
}

}  // namespace

StepResult StepLevel(PolarLevel const& cur, std::unique_ptr<Far::TopologyRefiner> refiner,
                     StepOptions const& options) {
    FAR_POLAR_CHECK(refiner && refiner->GetMaxLevel() == 0, "StepLevel: an unrefined refiner");
    Far::TopologyRefiner::UniformOptions uo(1);
    uo.fullTopologyInLastLevel = options.fullTopology;
    refiner->RefineUniform(uo);
    Far::TopologyLevel const& L0 = refiner->GetLevel(0);
    Far::TopologyLevel const& L1 = refiner->GetLevel(1);
    FAR_POLAR_CHECK(L0.GetNumVertices() == cur.numVertices, "Far changed the vertex count");

    StepResult result;
    result.next.numVertices = L1.GetNumVertices();
    RowRecorder rec = recordFarRows(*refiner, cur.numVertices);
    CarriedConfigs carried = carryConfigurations(cur, L0, L1, result.next);
    result.op = assembleOperator(cur, rec, carried.polarRow, options.uniform2Link);
    splitFanQuads(L1, carried.splitQuadOf, result.next);
    if (options.carryTags)
        carryTags(L0, refiner->GetSchemeOptions(), result.next);
    result.refiner = std::move(refiner);
    return result;
}

StepResult StepLevel(PolarLevel const& cur, Sdc::Options const& sdc, std::string const& name,
                     StepOptions const& options) {
    return StepLevel(cur, CreateFarRefiner(cur, sdc, name), options);
}

}  // namespace internal
}  // namespace far_polar
