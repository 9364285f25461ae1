//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// One refinement step (see polarStep.h), in five parts: record Far's rows,
// carry the configurations, assemble the operator (Far's rows, the polar rows,
// the moments), split the fan-corner quads, carry the tags.
//
#include "polarStep.h"

#include "farTopology.h"
#include "far_polar/error.h"
#include "far_polar/polarScheme.h"
#include "polarRows.h"

#include <opensubdiv/sdc/crease.h>

#include <algorithm>
#include <unordered_map>

namespace far_polar {
namespace internal {

namespace {

/// An upper bound on the merged weights of Far's rows of a level from its
/// parent \p P: a face point reads its face's vertices, an edge point at most
/// its two vertices and the vertices of its faces, a vertex point at most
/// itself and the vertices of its faces; summed, C + 2E + V + 2 * sum |f|^2
/// (C corners).
size_t farRowsBound(Far::TopologyLevel const& P) {
    size_t corners = 0, squares = 0;
    for (int f = 0; f < P.GetNumFaces(); ++f) {
        size_t n = P.GetFaceVertices(f).size();
        corners += n;
        squares += n * n;
    }
    return corners + 2 * (size_t)P.GetNumEdges() + (size_t)P.GetNumVertices() + 2 * squares;
}

/// Far's Catmull-Clark weights for every child vertex of \p refiner's level
/// \p level (from its level level-1).
RowRecorder recordFarRows(Far::TopologyRefiner const& refiner, int numParentVertices,
                          int level = 1) {
    RowRecorder rec(refiner.GetLevel(level).GetNumVertices(), numParentVertices,
                    farRowsBound(refiner.GetLevel(level - 1)));
    Far::PrimvarRefinerReal<double> primvar(refiner);
    RowRecorder::SrcArray src;
    auto dst = rec.Rows();
    primvar.Interpolate(level, src, dst);
    rec.Finish();
    return rec;
}

/// Which C^2PS rule, if any, replaces Far's row of a child vertex.
struct PolarRow {
    int kind;       // -1 Far's row; a PolarRowKind: 0 pole, 1 1-link, 2 2-link; 3 a seam fan's row
    int config, j;  // kind 3: config indexes the LinearRow list
};

/// A seam fan's row (face-varying only): wp P + wa A + wb B over the values
/// of one fan triangle (see seamFanRows()).
struct LinearRow {
    int p, a, b;
    double wp, wa, wb;
};

constexpr int kSeamFanRow = 3;

/// What carrying the configurations tells the later parts.
struct CarriedConfigs {
    std::vector<PolarRow> polarRow;  ///< per child vertex
    std::vector<int> splitQuadOf;    ///< per child face: its configuration if a fan-corner quad
};

/// The edges of \p pole by their other end vertex (one search per spoke
/// would cost the square of the valence).
std::unordered_map<int, int> spokesOf(Far::TopologyLevel const& L, int pole) {
    std::unordered_map<int, int> spoke;
    auto edges = L.GetVertexEdges(pole);
    spoke.reserve(edges.size());
    for (int e : edges) {
        auto ev = L.GetEdgeVertices(e);
        spoke.emplace(ev[0] == pole ? ev[1] : ev[0], e);
    }
    return spoke;
}

/// The configurations of the next level (valence 2n, fan faces filled in by
/// splitFanQuads()), and the polar rows and fan-corner quads they imply.
CarriedConfigs carryConfigurations(internal::PolarLevel const& cur, Far::TopologyLevel const& L0,
                                   Far::TopologyLevel const& L1, internal::PolarLevel& next) {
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
        std::unordered_map<int, int> spoke = spokesOf(L0, cfg.pole);
        for (int h = 0; h < n; ++h) {
            int q = cfg.link1[h], qn = cfg.link1[(h + 1) % n];
            auto it = spoke.find(q);
            int radial = it == spoke.end() ? -1 : it->second, rim = L0.FindEdge(q, qn);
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

/// Appends a seam fan's row, merging a value named twice (a degenerate
/// layout), without zero weights.
void addLinearRow(LinearRow const& l, SparseRows& op) {
    std::pair<int, double> e[3] = {{l.p, l.wp}, {l.a, l.wa}, {l.b, l.wb}};
    for (int i = 0; i < 3; ++i) {
        if (e[i].second == 0.0)
            continue;
        for (int j = i + 1; j < 3; ++j)
            if (e[j].first == e[i].first)
                e[i].second += e[j].second, e[j].second = 0.0;
        op.Add(e[i].first, e[i].second);
    }
}

/// The operator [V_m | M_m] -> [V_m+1 | M_m+1] over a space of \p numColumns
/// (values, then five moments per configuration from column \p momentBase):
/// Far's rows, the polar rows where \p polarRow says so, then the five
/// refined moments of every configuration. Vertices and face-varying values
/// alike (a face-varying configuration holds value indices).
SparseRows assembleRows(int numColumns, int momentBase, std::vector<PolarConfig> const& configs,
                        RowRecorder const& rec, std::vector<PolarRow> const& polarRow,
                        bool uniform2Link, std::vector<LinearRow> const* linear = nullptr) {
    int V1 = (int)polarRow.size();
    SparseRows op;
    op.numColumns = numColumns;
    // Far's rows where they are kept; a polar row has at most 16 weights
    // (rule 3: three spline weights on each link, the pole, five moments).
    size_t reserve = 0;
    for (int r = 0; r < V1; ++r)
        reserve += polarRow[r].kind < 0 ? rec.Size(r) : 16;
    reserve += 6 * kNumMoments * configs.size();
    op.indices.reserve(reserve);
    op.weights.reserve(reserve);
    op.offsets.reserve(V1 + 5 * configs.size() + 1);
    auto add = [&op](int col, double w) { op.Add(col, w); };
    for (int r = 0; r < V1; ++r) {
        PolarRow const& pr = polarRow[r];
        if (pr.kind < 0) {
            int s = rec.Size(r);
            int const* idx = rec.Indices(r);
            double const* w = rec.Weights(r);
            for (int k = 0; k < s; ++k)
                op.Add(idx[k], w[k]);
        } else if (pr.kind == kSeamFanRow) {
            addLinearRow((*linear)[pr.config], op);
        } else {
            AddPolarRow(add, configs[pr.config], momentBase + 5 * pr.config, PolarRowKind(pr.kind),
                        pr.j, uniform2Link);
        }
        op.EndRow();
    }
    for (size_t c = 0; c < configs.size(); ++c)
        for (int k = 0; k < kNumMoments; ++k) {
            AddFourierRow(add, PolarScheme::RefinedMoment(Moment(k)), configs[c].pole,
                          momentBase + 5 * (int)c);
            op.EndRow();
        }
    return op;
}

SparseRows assembleOperator(internal::PolarLevel const& cur, RowRecorder const& rec,
                            std::vector<PolarRow> const& polarRow, bool uniform2Link) {
    return assembleRows(cur.GetExtendedSize(), cur.numVertices, cur.poles, rec, polarRow,
                        uniform2Link);
}

/// The key (FarEdgeKeys) of the edge of every corner of Far's level 1
/// (four per child face), from the parent level \p L0 alone -- Far's level 1
/// need not hold its edges. Child face k of parent face f is (child of
/// vertex k, child of edge k, child of f, child of edge k-1); its edges are
/// the halves of edges k and k-1 at vertex k (keys C + 2e + half, C the
/// parent's face-corners) and the two interior edges of f at its edges k and
/// k-1 (keys offset(f) + k, offset(f) + k-1). An edge from a vertex to itself
/// has its halves told apart by the face's orientation (it has one face).
/// Far's non-manifold tags of level 1 follow from the parent's: a child of a
/// vertex or half of an edge inherits its tag, interior edges have none.
void childTags(Far::TopologyLevel const& L0, Far::TopologyLevel const& L1, FarEdgeKeys& keys);

void childEdgeKeys(Far::TopologyLevel const& L0, Far::TopologyLevel const& L1,
                   std::vector<int>& quadKeys, FarEdgeKeys& keys) {
    int C = L0.GetNumFaceVertices();
    quadKeys.assign(4 * (size_t)L1.GetNumFaces(), -1);
    int offset = 0;
    for (int f = 0; f < L0.GetNumFaces(); ++f) {
        auto fv = L0.GetFaceVertices(f);
        auto fe = L0.GetFaceEdges(f);
        auto kids = L0.GetFaceChildFaces(f);
        int n = fv.size(), fc = L0.GetFaceChildVertex(f);
        for (int k = 0; k < n && k < kids.size(); ++k) {
            int kp = k ? k - 1 : n - 1;
            auto half = [&](int e, bool leaving) {
                auto ev = L0.GetEdgeVertices(e);
                int end = ev[0] == ev[1] ? !leaving : ev[0] != fv[k];
                return C + 2 * e + end;
            };
            int a = L0.GetVertexChildVertex(fv[k]), b = L0.GetEdgeChildVertex(fe[k]);
            int d = L0.GetEdgeChildVertex(fe[kp]);
            int ends[4][2] = {{a, b}, {b, fc}, {fc, d}, {d, a}};
            int key[4] = {half(fe[k], true), offset + k, offset + kp, half(fe[kp], false)};
            int g = kids[k];
            auto gv = L1.GetFaceVertices(g);
            FAR_POLAR_CHECK(gv.size() == 4, "Far's child face is no quad");
            int* out = quadKeys.data() + 4 * (size_t)g;
            // Vtr's QuadRefinement puts the vertex's child at corner k of a
            // quad's child, at corner 0 of another face's child.
            int r = n == 4 ? k : 0;
            if (gv[r] == a && gv[(r + 1) % 4] == b && gv[(r + 2) % 4] == fc &&
                gv[(r + 3) % 4] == d) {
                for (int i = 0; i < 4; ++i)
                    out[(r + i) % 4] = key[i];
                continue;
            }
            for (int i = 0; i < 4; ++i) {  // any other corner order, by end vertices
                int u = gv[i], w = gv[(i + 1) % 4];
                for (int j = 0; j < 4; ++j)
                    if ((ends[j][0] == u && ends[j][1] == w) ||
                        (ends[j][0] == w && ends[j][1] == u))
                        out[i] = key[j];
                FAR_POLAR_CHECK(out[i] >= 0, "Far's child face has an unknown edge");
            }
        }
        offset += n;
    }
    childTags(L0, L1, keys);
}

/// Far's non-manifold tags of level 1 by key and vertex (childEdgeKeys()).
void childTags(Far::TopologyLevel const& L0, Far::TopologyLevel const& L1, FarEdgeKeys& keys) {
    int C = L0.GetNumFaceVertices();
    keys.numFarEdges = C + 2 * L0.GetNumEdges();
    keys.edgeNonManifold.assign(keys.numFarEdges, 0);
    keys.vertexNonManifold.assign(L1.GetNumVertices(), 0);
    for (int e = 0; e < L0.GetNumEdges(); ++e) {
        uint8_t t = (uint8_t)L0.IsEdgeNonManifold(e);
        keys.edgeNonManifold[C + 2 * e] = keys.edgeNonManifold[C + 2 * e + 1] = t;
        keys.vertexNonManifold[L0.GetEdgeChildVertex(e)] = t;
    }
    for (int v = 0; v < L0.GetNumVertices(); ++v)
        keys.vertexNonManifold[L0.GetVertexChildVertex(v)] = (uint8_t)L0.IsVertexNonManifold(v);
    // Most levels have no non-manifold feature: keep no tags then.
    auto none = [](std::vector<uint8_t> const& t) {
        return std::find(t.begin(), t.end(), 1) == t.end();
    };
    if (none(keys.edgeNonManifold) && none(keys.vertexNonManifold)) {
        keys.edgeNonManifold.clear();
        keys.vertexNonManifold.clear();
    }
}

/// Far's faces of level 1 as the next level's faces, with every fan-corner
/// quad (pole, E_h, F_h, E_h+1) split into (pole, E_h, F_h) and (pole, F_h, E_h+1);
/// with \p keys, the key of every face-corner's edge (childEdgeKeys(), the
/// diagonal of the i-th split quad after them).
void splitFanQuads(Far::TopologyLevel const& L0, Far::TopologyLevel const& L1,
                   std::vector<int> const& splitQuadOf, internal::PolarLevel& next,
                   FarEdgeKeys* keys) {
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
    int numChannels = (int)next.fvar.size();
    for (internal::PolarFVarLevel& ch : next.fvar)
        ch.valueIndices.reserve(4 * (size_t)nf1 + 2 * split);
    std::vector<int> quadKeys;
    if (keys) {
        childEdgeKeys(L0, L1, quadKeys, *keys);
        keys->cornerKeys.reserve(4 * (size_t)nf1 + 2 * split);
    }
    int diagonal = keys ? keys->numFarEdges : 0;
    for (int f = 0; f < nf1; ++f) {
        auto fv = L1.GetFaceVertices(f);
        if (splitQuadOf[f] < 0) {
            next.faceSizes.push_back(fv.size());
            for (int k = 0; k < fv.size(); ++k)
                next.faceVertices.push_back(fv[k]);
            if (keys)
                keys->cornerKeys.insert(keys->cornerKeys.end(), quadKeys.begin() + 4 * (size_t)f,
                                        quadKeys.begin() + 4 * (size_t)f + 4);
            for (int c = 0; c < numChannels; ++c) {
                auto fval = L1.GetFaceFVarValues(f, c);
                next.fvar[c].valueIndices.insert(next.fvar[c].valueIndices.end(), fval.begin(),
                                                 fval.end());
            }
            next.poleTriangle.push_back(0);
            next.faceHole.push_back((uint8_t)L1.IsFaceHole(f));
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
        if (keys) {  // (pole, a, F) and (pole, F, b), the diagonal pole-F between them
            int const* fe = quadKeys.data() + 4 * (size_t)f;
            keys->cornerKeys.insert(
                keys->cornerKeys.end(),
                {fe[k], fe[(k + 1) % 4], diagonal, diagonal, fe[(k + 2) % 4], fe[(k + 3) % 4]});
            ++diagonal;
        }
        nc.fanFaces[ja] = next.GetNumFaces();
        next.faceSizes.push_back(3);
        next.faceVertices.insert(next.faceVertices.end(), {nc.pole, a, F});
        next.poleTriangle.push_back(1);
        next.faceHole.push_back((uint8_t)L1.IsFaceHole(f));
        for (int c = 0; c < numChannels; ++c) {
            auto fval = L1.GetFaceFVarValues(f, c);
            next.fvar[c].valueIndices.insert(next.fvar[c].valueIndices.end(),
                                             {fval[k], fval[(k + 1) % 4], fval[(k + 2) % 4]});
        }
        nc.fanFaces[jF] = next.GetNumFaces();
        next.faceSizes.push_back(3);
        next.faceVertices.insert(next.faceVertices.end(), {nc.pole, F, b});
        next.poleTriangle.push_back(1);
        next.faceHole.push_back((uint8_t)L1.IsFaceHole(f));
        for (int c = 0; c < numChannels; ++c) {
            auto fval = L1.GetFaceFVarValues(f, c);
            next.fvar[c].valueIndices.insert(next.fvar[c].valueIndices.end(),
                                             {fval[k], fval[(k + 2) % 4], fval[(k + 3) % 4]});
        }
    }
    if (keys)
        keys->numKeys = diagonal;
}

/// Edge and vertex sharpness of the refined level, derived from the parent
/// level as Far derives it (Vtr's Refinement: infinite sharpness is kept,
/// semi-sharp values decrease by the Sdc creasing rule -- uniform, or Chaikin's
/// at each end vertex over its incident edges). Reading it from Far's refined
/// level instead would need Far's full topology there, which costs 20 times
/// the refinement itself.
void carryTags(Far::TopologyLevel const& L0, Sdc::Options const& sdc, internal::PolarLevel& next) {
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

/// Far's varying (linear) weights of level \p level's vertices.
SparseRows recordVaryingRows(Far::TopologyRefiner const& refiner, int numParentVertices,
                             int level) {
    Far::TopologyLevel const& P = refiner.GetLevel(level - 1);
    RowRecorder rec(
        refiner.GetLevel(level).GetNumVertices(), numParentVertices,
        (size_t)P.GetNumFaceVertices() + 2 * (size_t)P.GetNumEdges() + (size_t)P.GetNumVertices());
    Far::PrimvarRefinerReal<double> primvar(refiner);
    RowRecorder::SrcArray src;
    auto dst = rec.Rows();
    primvar.InterpolateVarying(level, src, dst);
    rec.Finish();
    SparseRows op;
    op.numColumns = numParentVertices;
    int rows = refiner.GetLevel(level).GetNumVertices();
    op.offsets.reserve(rows + 1);
    for (int r = 0; r < rows; ++r) {
        for (int k = 0; k < rec.Size(r); ++k)
            op.Add(rec.Indices(r)[k], rec.Weights(r)[k]);
        op.EndRow();
    }
    return op;
}

/// The value of channel \p c at each vertex of the faces \p faces of \p L
/// (the last one seen where a vertex has several).
void collectValues(Far::TopologyLevel const& L, int c, Far::ConstIndexArray faces,
                   std::unordered_map<int, int>& valueOf) {
    for (int f : faces) {
        auto fv = L.GetFaceVertices(f);
        auto fval = L.GetFaceFVarValues(f, c);
        for (int k = 0; k < fv.size(); ++k)
            valueOf[fv[k]] = fval[k];
    }
}

/// A seam pole's fan, linear in the C^2PS split: at a pole where channel \p c
/// is not continuous (a value per fan triangle at the pole, or a seam on links
/// 1-2) and the mode is not FVAR_LINEAR_ALL, each fan triangle (pole, l_h,
/// l_h+1) with its own values (P, A, B) gives its children at the new pole P,
/// on the spokes (P + A) / 2 and (P + B) / 2, at its face point
/// (2 P + A + B) / 4 -- the triangle's own values, linear along the spokes, so
/// the new 1-link contracts by 1/2 in value space as the positions' does.
/// Values outside the fan keep Far's rows (boundary rules at every seam).
/// Marks those child values in \p polarRow (kind kSeamFanRow) with their rows
/// in \p linear, which assembleRows() emits in place of Far's.
void seamFanRows(internal::PolarLevel const& cur, internal::PolarFVarLevel const& fc, Far::TopologyLevel const& L0,
                 Far::TopologyLevel const& L1, Sdc::Options const& sdc, int c,
                 internal::PolarLevel const& next, std::vector<PolarRow>& polarRow,
                 std::vector<LinearRow>& linear) {
    if (sdc.GetFVarLinearInterpolation() == Sdc::Options::FVAR_LINEAR_ALL)
        return;
    for (size_t q = 0; q < cur.poles.size(); ++q) {
        if (q < fc.poleConfig.size() && fc.poleConfig[q] >= 0)
            continue;  // continuous: the C^2PS rules
        PolarConfig const& cfg = cur.poles[q];
        int n = cfg.GetValence(), pole1 = next.poles[q].pole;
        std::unordered_map<int, int> spoke = spokesOf(L0, cfg.pole);
        for (int h = 0; h < n; ++h) {
            int f = cfg.fanFaces[h], lh = cfg.link1[h], lh1 = cfg.link1[(h + 1) % n];
            auto fv = L0.GetFaceVertices(f);
            auto fval = L0.GetFaceFVarValues(f, c);
            int P = -1, A = -1, B = -1;
            for (int k = 0; k < fv.size(); ++k) {
                if (fv[k] == cfg.pole)
                    P = fval[k];
                else if (fv[k] == lh)
                    A = fval[k];
                else if (fv[k] == lh1)
                    B = fval[k];
            }
            FAR_POLAR_CHECK(P >= 0 && A >= 0 && B >= 0, "fan triangle without its polar values");
            auto a = spoke.find(lh), b = spoke.find(lh1);
            FAR_POLAR_CHECK(a != spoke.end() && b != spoke.end(),
                            "polar configuration lost an edge");
            int eA = L0.GetEdgeChildVertex(a->second);
            int eB = L0.GetEdgeChildVertex(b->second);
            int fc1 = L0.GetFaceChildVertex(f);
            for (int g : L0.GetFaceChildFaces(f)) {
                auto gv = L1.GetFaceVertices(g);
                auto gval = L1.GetFaceFVarValues(g, c);
                for (int k = 0; k < gv.size(); ++k) {
                    int v = gv[k];
                    LinearRow row{P, A, B, 0.5, 0.25, 0.25};  // the face child
                    if (v == pole1)
                        row.wp = 1.0, row.wa = row.wb = 0.0;
                    else if (v == eA)
                        row.wp = row.wa = 0.5, row.wb = 0.0;
                    else if (v == eB)
                        row.wp = row.wb = 0.5, row.wa = 0.0;
                    else if (v != fc1)
                        continue;
                    // A value shared by two fan triangles (a spoke that is no
                    // seam, a pole value of several) gets the same row from both.
                    if (polarRow[gval[k]].kind != kSeamFanRow) {
                        polarRow[gval[k]] = PolarRow{kSeamFanRow, (int)linear.size(), 0};
                        linear.push_back(row);
                    }
                }
            }
        }
    }
}

/// Face-varying channels of one step: Far's face-varying rows of \p refiner's
/// level \p level, the C^2PS rows at the poles where a channel is continuous
/// (their child values found in the children of the fan triangles), and the
/// next level's value counts and configurations (the value indices of the
/// faces are filled in by splitFanQuads()).
void stepFaceVarying(internal::PolarLevel const& cur, Far::TopologyRefiner const& refiner, int level,
                     bool uniform2Link, internal::PolarLevel& next, std::vector<SparseRows>& ops) {
    Far::TopologyLevel const& L0 = refiner.GetLevel(level - 1);
    Far::TopologyLevel const& L1 = refiner.GetLevel(level);
    Far::PrimvarRefinerReal<double> primvar(refiner);
    next.fvar.resize(cur.fvar.size());
    ops.clear();
    for (int c = 0; c < (int)cur.fvar.size(); ++c) {
        internal::PolarFVarLevel const& fc = cur.fvar[c];
        internal::PolarFVarLevel& fn = next.fvar[c];
        FAR_POLAR_CHECK(L0.GetNumFVarValues(c) == fc.numValues,
                        "Far changed the face-varying value count");
        fn.numValues = L1.GetNumFVarValues(c);
        RowRecorder rec(fn.numValues, fc.numValues, farRowsBound(L0));
        RowRecorder::SrcArray src;
        auto dst = rec.Rows();
        primvar.InterpolateFaceVarying(level, src, dst, c);
        rec.Finish();
        std::vector<PolarRow> polarRow(fn.numValues, PolarRow{-1, -1, -1});
        fn.poleConfig = fc.poleConfig;
        fn.configs.resize(fc.configs.size());
        std::unordered_map<int, int> valueOf;
        for (size_t p = 0; p < cur.poles.size(); ++p) {
            int i = p < fc.poleConfig.size() ? fc.poleConfig[p] : -1;
            if (i < 0)
                continue;
            valueOf.clear();
            for (int f : cur.poles[p].fanFaces)
                collectValues(L1, c, L0.GetFaceChildFaces(f), valueOf);
            PolarConfig const& nc = next.poles[p];
            PolarConfig& vc = fn.configs[i];
            auto value = [&](int v) {
                auto it = valueOf.find(v);
                FAR_POLAR_CHECK(it != valueOf.end(), "face-varying value of a polar vertex lost");
                return it->second;
            };
            vc.pole = value(nc.pole);
            vc.link1.resize(nc.link1.size());
            vc.link2.resize(nc.link2.size());
            polarRow[vc.pole] = PolarRow{0, i, 0};
            for (size_t j = 0; j < nc.link1.size(); ++j) {
                vc.link1[j] = value(nc.link1[j]);
                vc.link2[j] = value(nc.link2[j]);
                polarRow[vc.link1[j]] = PolarRow{1, i, (int)j};
                polarRow[vc.link2[j]] = PolarRow{2, i, (int)j};
            }
        }
        std::vector<LinearRow> linear;
        seamFanRows(cur, fc, L0, L1, refiner.GetSchemeOptions(), c, next, polarRow, linear);
        ops.push_back(assembleRows(fc.GetExtendedSize(), fc.numValues, fc.configs, rec, polarRow,
                                   uniform2Link, &linear));
    }
}

}  // namespace

void FindFVarConfigs(Far::TopologyLevel const& L, Sdc::Options const& sdc, internal::PolarLevel& level) {
    bool linearAll = sdc.GetFVarLinearInterpolation() == Sdc::Options::FVAR_LINEAR_ALL;
    for (int c = 0; c < (int)level.fvar.size(); ++c) {
        internal::PolarFVarLevel& ch = level.fvar[c];
        ch.poleConfig.assign(level.poles.size(), -1);
        ch.configs.clear();
        if (linearAll)
            continue;
        std::unordered_map<int, int> valueOf;
        for (size_t p = 0; p < level.poles.size(); ++p) {
            PolarConfig const& cfg = level.poles[p];
            bool continuous = L.DoesVertexFVarTopologyMatch(cfg.pole, c);
            for (int h = 0; h < cfg.GetValence() && continuous; ++h)
                continuous = L.DoesVertexFVarTopologyMatch(cfg.link1[h], c) &&
                             L.DoesVertexFVarTopologyMatch(cfg.link2[h], c);
            if (!continuous)
                continue;
            valueOf.clear();
            for (int h = 0; h < cfg.GetValence(); ++h) {
                collectValues(L, c, L.GetVertexFaces(cfg.link1[h]), valueOf);
                collectValues(L, c, L.GetVertexFaces(cfg.link2[h]), valueOf);
            }
            PolarConfig vc;
            vc.pole = valueOf.at(cfg.pole);
            for (int h = 0; h < cfg.GetValence(); ++h) {
                vc.link1.push_back(valueOf.at(cfg.link1[h]));
                vc.link2.push_back(valueOf.at(cfg.link2[h]));
            }
            ch.poleConfig[p] = (int)ch.configs.size();
            ch.configs.push_back(std::move(vc));
        }
    }
}

StepResult StepLevel(internal::PolarLevel const& cur, std::unique_ptr<Far::TopologyRefiner> refiner,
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
    stepFaceVarying(cur, *refiner, 1, options.uniform2Link, result.next, result.fvarOps);
    if (options.varying)
        result.varyingOp = recordVaryingRows(*refiner, cur.numVertices, 1);
    std::shared_ptr<FarEdgeKeys> keys;
    if (options.deriveTopology)
        keys = std::make_shared<FarEdgeKeys>();
    splitFanQuads(L0, L1, carried.splitQuadOf, result.next, keys.get());
    result.next.farEdges = std::move(keys);
    if (options.carryTags)
        carryTags(L0, refiner->GetSchemeOptions(), result.next);
    result.refiner = std::move(refiner);
    return result;
}

StepResult StepFarLevel(internal::PolarLevel const& cur, Far::TopologyRefiner const& refiner, int m,
                        StepOptions const& options) {
    FAR_POLAR_CHECK(cur.poles.empty() && refiner.GetMaxLevel() > m,
                    "StepFarLevel: a level without configurations, refined past it");
    Far::TopologyLevel const& L0 = refiner.GetLevel(m);
    Far::TopologyLevel const& L1 = refiner.GetLevel(m + 1);
    FAR_POLAR_CHECK(L0.GetNumVertices() == cur.numVertices && L0.GetNumFaces() == cur.GetNumFaces(),
                    "StepFarLevel: Far's level differs from far_polar's");
    StepResult result;
    result.next.numVertices = L1.GetNumVertices();
    RowRecorder rec = recordFarRows(refiner, cur.numVertices, m + 1);
    CarriedConfigs carried = carryConfigurations(cur, L0, L1, result.next);
    result.op = assembleOperator(cur, rec, carried.polarRow, options.uniform2Link);
    stepFaceVarying(cur, refiner, m + 1, options.uniform2Link, result.next, result.fvarOps);
    if (options.varying)
        result.varyingOp = recordVaryingRows(refiner, cur.numVertices, m + 1);
    splitFanQuads(L0, L1, carried.splitQuadOf, result.next, nullptr);
    if (options.carryTags)
        carryTags(L0, refiner.GetSchemeOptions(), result.next);
    return result;
}

StepResult StepLevel(internal::PolarLevel const& cur, Sdc::Options const& sdc, std::string const& name,
                     StepOptions const& options) {
    return StepLevel(cur, CreateFarRefiner(cur, sdc, name), options);
}

}  // namespace internal
}  // namespace far_polar
