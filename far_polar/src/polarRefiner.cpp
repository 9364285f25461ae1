//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The refiner stage of DESIGN.md: one C^2PS step is one Catmull-Clark step by
// Far with the rows of the new pole, 1-link and 2-link replaced:
//
//   C^2PS vertex (level m+1)      Far child vertex it replaces       rule
//   new pole                      vertex point of the pole           (1)
//   1-link j = 2h                 edge point of (pole, q_1h)         (2)
//   1-link j = 2h+1               face point of fan triangle h       (2)
//   2-link j = 2h                 vertex point of q_1h               (3)
//   2-link j = 2h+1               edge point of (q_1h, q_1,h+1)      (3)
//
// and the fan-corner quads (pole', E_h, F_h, E_h+1) split along pole'-F_h.
//
#include "far_polar/polarRefiner.h"

#include "farLevel.h"
#include "far_polar/error.h"
#include "far_polar/polarScheme.h"
#include "polarRows.h"

#include <opensubdiv/far/types.h>

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace far_polar {

namespace Far = OpenSubdiv::Far;

PolarRefiner::PolarRefiner(ControlMesh const& mesh, Options options)
    : _mesh(mesh), _options(options) {
    if (_mesh.name.empty())
        _mesh.name = "mesh";
    ValidateControlMesh(_mesh);
    if (_options.minValence < 3)
        throw Error("PolarRefiner: Options::minValence must be at least 3");
    buildBaseLevel();
    detectPoles();
}

PolarRefiner::~PolarRefiner() = default;

void PolarRefiner::buildBaseLevel() {
    PolarLevel level;
    level.numVertices = _mesh.numVertices;
    level.faceSizes = _mesh.faceSizes;
    level.faceVertices = _mesh.faceVertices;
    level.poleTriangle.assign(level.faceSizes.size(), 0);
    level.creaseVertexPairs = _mesh.creaseVertexPairs;
    level.creaseSharpness = _mesh.creaseSharpness;
    level.cornerVertices = _mesh.cornerVertices;
    level.cornerSharpness = _mesh.cornerSharpness;
    _levels.clear();
    _levels.push_back(std::move(level));
}

namespace {

std::string str(int i) {
    return std::to_string(i);
}

// Examines vertex v of the base level; fills cfg and returns "" when it is the
// pole of a polar configuration, else the reason it is not.
std::string examineCandidate(Far::TopologyLevel const& L, int v, int minValence, PolarConfig& cfg) {
    auto vFaces = L.GetVertexFaces(v);
    int n = vFaces.size();
    if (L.IsVertexNonManifold(v))
        return "pole vertex is non-manifold";
    if (L.IsVertexBoundary(v))
        return "pole is on a boundary";
    if (n < minValence)
        return "valence " + str(n) + " is below the minimum polar valence " + str(minValence);
    if (L.GetVertexSharpness(v) > 0.0f)
        return "corner tag on the pole";
    // Order the fan by the winding of its triangles (pole, a, b): a -> b.
    std::vector<int> nextOf, faceOf, starts;
    std::vector<std::pair<int, int>> arcs;  // (a, b) per face
    for (int i = 0; i < n; ++i) {
        auto fv = L.GetFaceVertices(vFaces[i]);
        int k = 0;
        while (fv[k] != v)
            ++k;
        arcs.push_back({fv[(k + 1) % 3], fv[(k + 2) % 3]});
    }
    std::unordered_map<int, int> arcFrom;  // a -> the triangle (pole, a, b)
    arcFrom.reserve(2 * n);
    for (int i = 0; i < n; ++i) arcFrom.emplace(arcs[i].first, i);
    cfg = PolarConfig();
    cfg.pole = v;
    int cur = arcs[0].first, face = 0;
    for (int step = 0; step < n; ++step) {
        cfg.link1.push_back(cur);
        cfg.fanFaces.push_back(vFaces[face]);
        int nxt = arcs[face].second;
        auto it = arcFrom.find(nxt);
        int found = it == arcFrom.end() ? -1 : it->second;
        if (step + 1 < n) {
            if (found < 0)
                return "fan around the pole does not close";
            cur = nxt;
            face = found;
        } else if (nxt != cfg.link1[0]) {
            return "fan around the pole does not close";
        }
    }
    {
        std::vector<int> s(cfg.link1);
        std::sort(s.begin(), s.end());
        if (std::adjacent_find(s.begin(), s.end()) != s.end())
            return "1-link visits a vertex twice";
    }
    for (int e : std::vector<int>(L.GetVertexEdges(v).begin(), L.GetVertexEdges(v).end()))
        if (L.GetEdgeSharpness(e) > 0.0f)
            return "crease tag on a fan edge";
    // 1-link: 4-valent, two fan triangles and two quads, smooth.
    cfg.link2.assign(n, -1);
    for (int h = 0; h < n; ++h) {
        int q = cfg.link1[h], prev = cfg.link1[(h + n - 1) % n], next = cfg.link1[(h + 1) % n];
        auto qFaces = L.GetVertexFaces(q);
        auto qEdges = L.GetVertexEdges(q);
        if (L.IsVertexBoundary(q) || L.IsVertexNonManifold(q))
            return "1-link vertex " + str(q) + " is on a boundary";
        if (qEdges.size() != 4)
            return "1-link vertex " + str(q) + " has valence " + str(qEdges.size()) + " (4 needed)";
        int tris = 0, quads = 0;
        for (int f : qFaces) {
            int s = L.GetFaceVertices(f).size();
            tris += s == 3;
            quads += s == 4;
        }
        if (tris != 2 || quads != 2)
            return "1-link vertex " + str(q) +
                   " is not surrounded by two fan triangles and two quads";
        if (L.GetVertexSharpness(q) > 0.0f)
            return "corner tag on 1-link vertex " + str(q);
        for (int e : qEdges) {
            if (L.GetEdgeSharpness(e) > 0.0f)
                return "crease tag on an edge of 1-link vertex " + str(q);
            auto ev = L.GetEdgeVertices(e);
            int o = ev[0] == q ? ev[1] : ev[0];
            if (o != v && o != prev && o != next)
                cfg.link2[h] = o;
        }
        if (cfg.link2[h] < 0)
            return "1-link vertex " + str(q) + " has no radial edge";
    }
    // 2-link: each rim edge's quad is (q_1h, q_1h+1, q_2h+1, q_2h).
    for (int h = 0; h < n; ++h) {
        int a = cfg.link1[h], b = cfg.link1[(h + 1) % n];
        int c = cfg.link2[(h + 1) % n], d = cfg.link2[h];
        int e = L.FindEdge(a, b);
        bool ok = false;
        for (int f : L.GetEdgeFaces(e)) {
            auto fv = L.GetFaceVertices(f);
            if (fv.size() != 4)
                continue;
            std::unordered_set<int> s(fv.begin(), fv.end());
            ok |= s.count(a) && s.count(b) && s.count(c) && s.count(d);
        }
        if (!ok)
            return "2-link does not close into a loop of quads";
    }
    {
        std::vector<int> all(cfg.link2);
        std::sort(all.begin(), all.end());
        if (std::adjacent_find(all.begin(), all.end()) != all.end())
            return "2-link visits a vertex twice";
        for (int q : cfg.link1)
            if (std::binary_search(all.begin(), all.end(), q))
                return "2-link meets the 1-link";
        if (std::binary_search(all.begin(), all.end(), v))
            return "2-link meets the pole";
    }
    return std::string();
}

}  // namespace

void PolarRefiner::detectPoles() {
    _candidates.clear();
    auto refiner = internal::CreateFarRefiner(_levels[0], _mesh.sdcOptions, _mesh.name);
    Far::TopologyLevel const& L = refiner->GetLevel(0);
    // Vertices already used by accepted configurations: links 0-1 and 0-2.
    std::vector<uint8_t> inLinks01(L.GetNumVertices(), 0), inLinks012(L.GetNumVertices(), 0);
    std::vector<int> ownerOf(L.GetNumVertices(), -1);
    std::vector<PolarConfig> accepted;
    for (int v = 0; v < L.GetNumVertices(); ++v) {
        auto vFaces = L.GetVertexFaces(v);
        if (vFaces.size() == 0)
            continue;
        bool allTriangles = true;
        for (int f : vFaces)
            allTriangles &= L.GetFaceVertices(f).size() == 3;
        if (!allTriangles)
            continue;
        PoleCandidate cand;
        cand.vertex = v;
        cand.valence = vFaces.size();
        PolarConfig cfg;
        cand.reason = examineCandidate(L, v, _options.minValence, cfg);
        if (cand.reason.empty()) {
            std::vector<int> l01(cfg.link1);
            l01.push_back(v);
            for (int q : l01)
                if (inLinks012[q]) {
                    cand.reason =
                        "its links 0-1 overlap the configuration of pole " + str(ownerOf[q]);
                    break;
                }
            if (cand.reason.empty())
                for (int q : cfg.link2)
                    if (inLinks01[q]) {
                        cand.reason = "its 2-link overlaps links 0-1 of pole " + str(ownerOf[q]);
                        break;
                    }
        }
        if (cand.reason.empty()) {
            inLinks01[v] = inLinks012[v] = 1;
            ownerOf[v] = v;
            for (int q : cfg.link1)
                inLinks01[q] = inLinks012[q] = 1, ownerOf[q] = v;
            for (int q : cfg.link2)
                inLinks012[q] = 1, ownerOf[q] = v;
            if (_options.scheme == Scheme::C2PS) {
                cand.poleIndex = (int)accepted.size();
                accepted.push_back(std::move(cfg));
            }
            cand.accepted = true;
        }
        _candidates.push_back(std::move(cand));
    }
    _levels[0].poles = std::move(accepted);
    for (PolarConfig const& c : _levels[0].poles)
        for (int f : c.fanFaces)
            _levels[0].poleTriangle[f] = 1;

    // The Fourier operator: control vertices -> five moments per pole.
    _fourier = SparseRows();
    _fourier.numColumns = _levels[0].numVertices;
    for (PolarConfig const& c : _levels[0].poles) {
        int n = c.GetValence();
        for (int k = 0; k < kNumMoments; ++k) {
            for (int h = 0; h < n; ++h)
                _fourier.Add(c.link1[h], PolarScheme::MomentWeight(Moment(k), n, h));
            _fourier.EndRow();
        }
    }
}

RefinementEstimate PolarRefiner::EstimateRefinement(int level) const {
    PolarLevel const& base = _levels[0];
    // Counts of the base level: V vertices, F faces, C face corners, T fan
    // triangles. Edges are bounded by the corners (every edge has a face;
    // closed meshes have C/2), so the estimate errs high.
    int64_t V = base.numVertices, F = base.GetNumFaces(), C = 0, sumSq = 0;
    for (int s : base.faceSizes)
        C += s, sumSq += int64_t(s) * s;
    int64_t E = C;
    int64_t T = 0;
    for (PolarConfig const& c : base.poles)
        T += c.GetValence();
    RefinementEstimate est;
    int64_t weights = 0, bytes = 0;
    for (int m = 0; m < level; ++m) {
        int64_t V1 = V + E + F, F1 = C + T, E1 = 2 * E + C + T, C1 = 4 * C + 2 * T;
        // Far's rows: face points sum of sizes, edge points <= 2 + two faces,
        // vertex points <= 1 + 2 * valence (+ faces); bounded by sumSq-based terms.
        int64_t w = C + 2 * E + 2 * sumSq + V + 2 * C + 12 * T;
        weights += w;
        bytes += w * 12 + (V1 + E1 + F1) * 96 + C1 * 16;
        V = V1;
        F = F1;
        E = E1;
        C = C1;
        sumSq = 16 * F1;
        T *= 2;
        if (V > (int64_t(1) << 40))
            break;
    }
    est.vertices = V;
    est.faces = F;
    est.weights = weights;
    est.bytes = bytes + V * 3 * 8;
    return est;
}

void PolarRefiner::RefineUniform(int level) {
    if (level < 0)
        throw Error(_mesh.name, 0, "level " + str(level) + " is negative");
    if (level > kMaxLevel)
        throw Error(_mesh.name, 0,
                    "level " + str(level) + " is above the maximum " + str(kMaxLevel));
    // C^2PS doubles the polar valence each level; every level must stay
    // within what Far can represent (its valence limit).
    for (PolarConfig const& c : _levels[0].poles) {
        int64_t valence = int64_t(c.GetValence()) << level;
        if (valence > Far::VALENCE_LIMIT)
            throw Error(_mesh.name, 0,
                        "level " + str(level) + " would raise the valence of pole " +
                            str(c.pole) + " from " + str(c.GetValence()) + " to " +
                            std::to_string(valence) + ", above OpenSubdiv's valence limit of " +
                            str(Far::VALENCE_LIMIT));
    }
    RefinementEstimate est = EstimateRefinement(level);
    if (est.bytes > _options.maxBytes)
        throw Error(_mesh.name, 0,
                    "level " + str(level) + " would need about " + std::to_string(est.bytes >> 20) +
                        " MiB (" + std::to_string(est.vertices) + " vertices, " +
                        std::to_string(est.weights) + " stencil weights), above the limit of " +
                        std::to_string(_options.maxBytes >> 20) + " MiB");
    while (GetMaxLevel() < level)
        refineOneLevel();
}

void PolarRefiner::refineOneLevel() {
    int m = GetMaxLevel();
    bool uniform2Link = _options.uniformFirstStep && m == 0;
    // Sharpness only needs carrying when the control mesh has tags: boundary
    // edges and corners Far marks sharp itself, again at every rebuilt level.
    bool carrySharpness = !_mesh.creaseSharpness.empty() || !_mesh.cornerSharpness.empty();
    internal::StepResult step = internal::StepLevel(_levels[m], _mesh.sdcOptions, _mesh.name,
                                                    uniform2Link, carrySharpness);
    _operators.push_back(std::move(step.op));
    _levels.push_back(std::move(step.next));
}

namespace internal {

StepResult StepLevel(PolarLevel const& cur, Sdc::Options const& sdc, std::string const& name,
                     bool uniform2Link, bool fullTopology) {
    auto refiner = internal::CreateFarRefiner(cur, sdc, name);
    Far::TopologyRefiner::UniformOptions uo(1);
    uo.fullTopologyInLastLevel = fullTopology;
    refiner->RefineUniform(uo);
    Far::TopologyLevel const& L0 = refiner->GetLevel(0);
    Far::TopologyLevel const& L1 = refiner->GetLevel(1);
    int V1 = L1.GetNumVertices();
    FAR_POLAR_CHECK(L0.GetNumVertices() == cur.numVertices, "Far changed the vertex count");

    // Far's Catmull-Clark weights for every child vertex.
    internal::RowRecorder rec(V1, cur.numVertices);
    {
        OpenSubdiv::Far::PrimvarRefinerReal<double> primvar(*refiner);
        internal::RowRecorder::SrcArray src;
        auto dst = rec.Rows();
        primvar.Interpolate(1, src, dst);
        rec.Finish();
    }

    // Polar rows and the carried configurations.
    struct PolarRow {
        int kind;  // -1 Far's row; else a PolarRowKind: 0 pole, 1 1-link, 2 2-link
        int config, j;
    };
    std::vector<PolarRow> polarRow(V1, PolarRow{-1, -1, -1});
    PolarLevel next;
    next.numVertices = V1;
    std::vector<int> splitQuadOf(L1.GetNumFaces(), -1);  // level-1 face -> config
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
                        splitQuadOf[f] = (int)c;
            }
        }
        polarRow[nc.pole] = PolarRow{0, (int)c, 0};
        for (int j = 0; j < 2 * n; ++j) {
            polarRow[nc.link1[j]] = PolarRow{1, (int)c, j};
            polarRow[nc.link2[j]] = PolarRow{2, (int)c, j};
        }
    }

    // The operator [V_m | M_m] -> [V_m+1 | M_m+1].
    SparseRows op;
    op.numColumns = cur.GetExtendedSize();
    size_t reserve = 0;
    for (int r = 0; r < V1; ++r)
        reserve += rec.Size(r);
    op.indices.reserve(reserve + 16 * cur.poles.size());
    op.weights.reserve(reserve + 16 * cur.poles.size());
    op.offsets.reserve(V1 + 5 * cur.poles.size() + 1);
    for (int r = 0; r < V1; ++r) {
        PolarRow const& pr = polarRow[r];
        if (pr.kind < 0) {
            int s = rec.Size(r);
            int const* idx = rec.Indices(r);
            double const* w = rec.Weights(r);
            for (int k = 0; k < s; ++k)
                op.Add(idx[k], w[k]);
            op.EndRow();
            continue;
        }
        auto add = [&op](int col, double w) { op.Add(col, w); };
        AddPolarRow(add, cur.poles[pr.config], cur.GetMomentIndex(pr.config, 0),
                    PolarRowKind(pr.kind), pr.j, uniform2Link);
        op.EndRow();
    }
    for (size_t c = 0; c < cur.poles.size(); ++c)
        for (int k = 0; k < kNumMoments; ++k) {
            AddFourierRow([&op](int col, double w) { op.Add(col, w); },
                          PolarScheme::RefinedMoment(Moment(k)), cur.poles[c].pole,
                          cur.GetMomentIndex((int)c, 0));
            op.EndRow();
        }

    // Topology of level m+1: Far's faces, fan-corner quads split in two.
    int nf1 = L1.GetNumFaces();
    next.faceSizes.reserve(nf1 + 2 * cur.poles.size());
    next.faceVertices.reserve(4 * (size_t)nf1);
    for (PolarConfig& nc : next.poles)
        nc.fanFaces.assign(nc.link1.size(), -1);
    // position of each new 1-link vertex in its configuration
    std::vector<int> linkPos(V1, -1);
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
    // Sharpness read from the refined level (Far decrements it per level).
    for (int e = 0; fullTopology && e < L1.GetNumEdges(); ++e) {
        float s = L1.GetEdgeSharpness(e);
        if (s > 0.0f) {
            auto ev = L1.GetEdgeVertices(e);
            next.creaseVertexPairs.push_back(ev[0]);
            next.creaseVertexPairs.push_back(ev[1]);
            next.creaseSharpness.push_back(s);
        }
    }
    for (int v = 0; fullTopology && v < V1; ++v) {
        float s = L1.GetVertexSharpness(v);
        if (s > 0.0f) {
            next.cornerVertices.push_back(v);
            next.cornerSharpness.push_back(s);
        }
    }
    StepResult result;
    result.op = std::move(op);
    result.next = std::move(next);
    result.refiner = std::move(refiner);
    return result;
}

}  // namespace internal

std::vector<double> RefineExtended(PolarRefiner const& refiner, std::vector<double> const& control,
                                   int level) {
    PolarLevel const& base = refiner.GetLevel(0);
    FAR_POLAR_CHECK(control.size() == 3 * (size_t)base.numVertices,
                    "RefinePositions: expected 3 coordinates per control vertex");
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(),
                    "RefinePositions: refine to the level first");
    std::vector<double> cur(3 * (size_t)base.GetExtendedSize());
    std::copy(control.begin(), control.end(), cur.begin());
    refiner.GetFourierOperator().Apply(control.data(), cur.data() + control.size());
    for (int m = 0; m < level; ++m) {
        SparseRows const& op = refiner.GetLevelOperator(m);
        std::vector<double> nxt(3 * (size_t)op.GetNumRows());
        op.Apply(cur.data(), nxt.data());
        cur.swap(nxt);
    }
    return cur;
}

std::vector<double> RefinePositions(PolarRefiner const& refiner, std::vector<double> const& control,
                                    int level) {
    std::vector<double> ext = RefineExtended(refiner, control, level);
    ext.resize(3 * (size_t)refiner.GetLevel(level).numVertices);
    return ext;
}

}  // namespace far_polar
