//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Pole preparation (see polePreparation.h): the cage is edited as a list of
// faces whose vertices and face-varying values are rows over the original
// points; Far's topology of the edited cage is rebuilt for each pass of
// detection.
//
#include "far_polar/polePreparation.h"

#include "farLevel.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"
#include "far_polar/primvarRefiner.h"
#include "polarDetection.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;
using Row = std::vector<std::pair<int, double>>;

std::string str(int i) {
    return std::to_string(i);
}

/// sum_k w_k rows[k], one entry per column.
Row blend(std::vector<std::pair<Row const*, double>> const& terms) {
    std::map<int, double> acc;
    for (auto const& t : terms)
        for (auto const& e : *t.first)
            acc[e.first] += t.second * e.second;
    return Row(acc.begin(), acc.end());
}

/// The cage being edited.
struct Cage {
    ControlMesh const* src = nullptr;
    std::vector<Row> vrows;                         // prepared vertex -> original vertices
    std::vector<std::vector<int>> faces;            // vertex indices
    std::vector<uint8_t> hole;                      // per face
    std::vector<std::vector<std::vector<int>>> fv;  // [channel][face] value indices
    std::vector<std::vector<Row>> fvrows;           // [channel][value] -> original values

    int addVertex(Row r) {
        vrows.push_back(std::move(r));
        return (int)vrows.size() - 1;
    }
    int addValue(size_t ch, Row r) {
        fvrows[ch].push_back(std::move(r));
        return (int)fvrows[ch].size() - 1;
    }
    /// Face \p f becomes pieces[0]; the other pieces are appended (values alike).
    void replaceFace(int f, std::vector<std::vector<int>> const& pieces,
                     std::vector<std::vector<std::vector<int>>> const& values) {
        faces[f] = pieces[0];
        for (size_t ch = 0; ch < fv.size(); ++ch)
            fv[ch][f] = values[ch][0];
        for (size_t i = 1; i < pieces.size(); ++i) {
            faces.push_back(pieces[i]);
            hole.push_back(0);
            for (size_t ch = 0; ch < fv.size(); ++ch)
                fv[ch].push_back(values[ch][i]);
        }
    }
};

Row unitRow(int i) {
    return Row{{i, 1.0}};
}

Cage makeCage(ControlMesh const& mesh) {
    Cage c;
    c.src = &mesh;
    for (int v = 0; v < mesh.numVertices; ++v)
        c.vrows.push_back(unitRow(v));
    size_t o = 0;
    for (int s : mesh.faceSizes) {
        c.faces.emplace_back(mesh.faceVertices.begin() + o, mesh.faceVertices.begin() + o + s);
        o += s;
    }
    c.hole.assign(mesh.faceSizes.size(), 0);
    for (int f : mesh.holeFaces)
        c.hole[f] = 1;
    for (FVarChannel const& ch : mesh.fvarChannels) {
        std::vector<std::vector<int>> per;
        o = 0;
        for (int s : mesh.faceSizes) {
            per.emplace_back(ch.valueIndices.begin() + o, ch.valueIndices.begin() + o + s);
            o += s;
        }
        c.fv.push_back(std::move(per));
        std::vector<Row> rows;
        for (int i = 0; i < ch.numValues; ++i)
            rows.push_back(unitRow(i));
        c.fvrows.push_back(std::move(rows));
    }
    return c;
}

SparseRows toOperator(std::vector<Row> const& rows, int numColumns) {
    SparseRows S;
    S.numColumns = numColumns;
    S.offsets.reserve(rows.size() + 1);
    for (Row const& r : rows) {
        for (auto const& e : r)
            S.Add(e.first, e.second);
        S.EndRow();
    }
    return S;
}

/// The cage as a control mesh, its points from the original ones.
ControlMesh toMesh(Cage const& c) {
    ControlMesh const& src = *c.src;
    ControlMesh m;
    m.numVertices = (int)c.vrows.size();
    for (size_t f = 0; f < c.faces.size(); ++f) {
        m.faceSizes.push_back((int)c.faces[f].size());
        m.faceVertices.insert(m.faceVertices.end(), c.faces[f].begin(), c.faces[f].end());
        if (c.hole[f])
            m.holeFaces.push_back((int)f);
    }
    m.creaseVertexPairs = src.creaseVertexPairs;
    m.creaseSharpness = src.creaseSharpness;
    m.cornerVertices = src.cornerVertices;
    m.cornerSharpness = src.cornerSharpness;
    m.sdcOptions = src.sdcOptions;
    m.name = src.name;
    if (!src.positions.empty()) {  // else a topology-only mesh
        m.positions.assign(3 * (size_t)m.numVertices, 0.0);
        toOperator(c.vrows, src.numVertices).Apply(src.positions.data(), m.positions.data(), 3);
    }
    for (size_t ch = 0; ch < c.fv.size(); ++ch) {
        FVarChannel const& sc = src.fvarChannels[ch];
        FVarChannel nc;
        nc.name = sc.name;
        nc.width = sc.width;
        nc.numValues = (int)c.fvrows[ch].size();
        for (auto const& vals : c.fv[ch])
            nc.valueIndices.insert(nc.valueIndices.end(), vals.begin(), vals.end());
        if (!sc.values.empty()) {  // else a topology-only channel
            nc.values.assign((size_t)nc.width * nc.numValues, 0.0);
            toOperator(c.fvrows[ch], sc.numValues)
                .Apply(sc.values.data(), nc.values.data(), sc.width);
        }
        m.fvarChannels.push_back(std::move(nc));
    }
    return m;
}

/// Far's topology of a control mesh (no face-varying data needed here).
std::unique_ptr<Far::TopologyRefiner> farTopology(ControlMesh const& m) {
    internal::PolarLevel level;
    level.numVertices = m.numVertices;
    level.faceSizes = m.faceSizes;
    level.faceVertices = m.faceVertices;
    level.faceHole.assign(m.faceSizes.size(), 0);
    for (int f : m.holeFaces)
        level.faceHole[f] = 1;
    level.creaseVertexPairs = m.creaseVertexPairs;
    level.creaseSharpness = m.creaseSharpness;
    level.cornerVertices = m.cornerVertices;
    level.cornerSharpness = m.cornerSharpness;
    return internal::CreateFarRefiner(level, m.sdcOptions, m.name);
}

/// "" when every vertex of the closed loop \p rim is interior and manifold
/// and touches, besides \p own faces, only quads and triangles on a rim edge
/// (a cap, a cone's other side): the loop can be a 1-link or, after a new
/// link, a 2-link. Else why not.
std::string capLike(Far::TopologyLevel const& L, std::vector<int> const& rim,
                    std::set<int> const& own) {
    int n = (int)rim.size();
    for (int h = 0; h < n; ++h) {
        int q = rim[h], prev = rim[(h + n - 1) % n], next = rim[(h + 1) % n];
        if (L.IsVertexNonManifold(q) || L.IsVertexBoundary(q))
            return "rim vertex " + str(q) + " is on a boundary or non-manifold";
        for (int f : L.GetVertexFaces(q)) {
            if (own.count(f))
                continue;
            auto fv = L.GetFaceVertices(f);
            if (fv.size() == 4)
                continue;
            bool onRim = false;
            if (fv.size() == 3)
                for (int k = 0; k < 3; ++k)
                    onRim |= fv[k] == prev || fv[k] == next;
            if (!onRim)
                return "rim vertex " + str(q) + " touches a " + str(fv.size()) +
                       "-sided face that is neither a quad nor a triangle on the rim";
        }
    }
    return std::string();
}

bool allOf(Far::TopologyLevel const& L, int v, int size) {
    for (int f : L.GetVertexFaces(v))
        if (L.GetFaceVertices(f).size() != size)
            return false;
    return L.GetVertexFaces(v).size() > 0;
}

bool hasDuplicates(std::vector<int> s) {
    std::sort(s.begin(), s.end());
    return std::adjacent_find(s.begin(), s.end()) != s.end();
}

/// Pokes face \p f around a new centre (the average of its vertices and of
/// its values in each channel); returns the centre.
int poke(Cage& c, int f) {
    std::vector<int> vs = c.faces[f];
    int s = (int)vs.size();
    std::vector<std::pair<Row const*, double>> terms;
    for (int v : vs)
        terms.push_back({&c.vrows[v], 1.0 / s});
    int centre = c.addVertex(blend(terms));
    std::vector<std::vector<int>> pieces;
    for (int k = 0; k < s; ++k)
        pieces.push_back({vs[k], vs[(k + 1) % s], centre});
    std::vector<std::vector<std::vector<int>>> values(c.fv.size());
    for (size_t ch = 0; ch < c.fv.size(); ++ch) {
        std::vector<int> vals = c.fv[ch][f];
        std::vector<std::pair<Row const*, double>> vt;
        for (int x : vals)
            vt.push_back({&c.fvrows[ch][x], 1.0 / s});
        int cv = c.addValue(ch, blend(vt));
        for (int k = 0; k < s; ++k)
            values[ch].push_back({vals[k], vals[(k + 1) % s], cv});
    }
    c.replaceFace(f, pieces, values);
    return centre;
}

/// Splits every quad (v, a, c, b) at \p v into (v, a, c) and (v, c, b).
void splitQuads(Cage& c, Far::TopologyLevel const& L, int v) {
    for (int f : L.GetVertexFaces(v)) {
        std::vector<int> q = c.faces[f];
        int k = int(std::find(q.begin(), q.end(), v) - q.begin());
        auto at = [k](std::vector<int> const& x, int i) { return x[(k + i) % 4]; };
        std::vector<std::vector<std::vector<int>>> values(c.fv.size());
        for (size_t ch = 0; ch < c.fv.size(); ++ch) {
            std::vector<int> const& x = c.fv[ch][f];
            values[ch] = {{at(x, 0), at(x, 1), at(x, 2)}, {at(x, 0), at(x, 2), at(x, 3)}};
        }
        c.replaceFace(f, {{at(q, 0), at(q, 1), at(q, 2)}, {at(q, 0), at(q, 2), at(q, 3)}}, values);
    }
}

/// Inserts a new link on the spokes of the fan \p cfg at fraction \p t from
/// the pole: fan triangle (p, q_h, q_h+1) becomes (p, r_h, r_h+1) and the quad
/// (r_h, q_h, q_h+1, r_h+1). Face-varying values: one new value per spoke and
/// value pair (pole, q_h) of a face, so seams along spokes stay seams.
std::vector<int> insertLink(Cage& c, PolarConfig const& cfg, double t) {
    int n = cfg.GetValence(), p = cfg.pole;
    std::vector<int> r(n);
    for (int h = 0; h < n; ++h)
        r[h] = c.addVertex(blend({{&c.vrows[p], 1.0 - t}, {&c.vrows[cfg.link1[h]], t}}));
    std::vector<std::map<std::pair<int, int>, int>> memo(c.fv.size());
    auto valueOn = [&](size_t ch, int vp, int vq) {
        auto it = memo[ch].find({vp, vq});
        if (it != memo[ch].end())
            return it->second;
        int nv = c.addValue(ch, blend({{&c.fvrows[ch][vp], 1.0 - t}, {&c.fvrows[ch][vq], t}}));
        memo[ch][{vp, vq}] = nv;
        return nv;
    };
    for (int h = 0; h < n; ++h) {
        int f = cfg.fanFaces[h], h1 = (h + 1) % n;
        std::vector<int> tri = c.faces[f];
        int k = int(std::find(tri.begin(), tri.end(), p) - tri.begin());
        std::vector<std::vector<std::vector<int>>> values(c.fv.size());
        for (size_t ch = 0; ch < c.fv.size(); ++ch) {
            std::vector<int> const& x = c.fv[ch][f];
            int vp = x[k], va = x[(k + 1) % 3], vb = x[(k + 2) % 3];
            int ra = valueOn(ch, vp, va), rb = valueOn(ch, vp, vb);
            values[ch] = {{vp, ra, rb}, {ra, va, vb, rb}};
        }
        c.replaceFace(f, {{p, r[h], r[h1]}, {r[h], cfg.link1[h], cfg.link1[h1], r[h1]}}, values);
    }
    return r;
}

/// Catmull-Clark's limit at the face point of each face of \p mesh, as rows
/// over its vertices (Far's limit masks one step later, composed with the step).
std::vector<Row> catmarkFaceLimits(ControlMesh const& mesh, std::vector<int> const& faces) {
    PolarRefiner::Options o;
    o.scheme = SubdivisionScheme::Catmark;
    ControlMesh plain = mesh;
    plain.fvarChannels.clear();
    PolarRefiner cc(plain, o);
    cc.RefineUniform(1);
    SparseRows lim = Compose(CreateLimitRows(cc, 1).position, cc.GetLevelOperator(0));
    std::vector<Row> out;
    for (int f : faces) {
        int v = mesh.numVertices + f;  // Far numbers face points after the vertex points
        Row r;
        for (int k = lim.offsets[v]; k < lim.offsets[v + 1]; ++k)
            r.push_back({lim.indices[k], lim.weights[k]});
        out.push_back(std::move(r));
    }
    return out;
}

struct Preparer {
    ControlMesh const& mesh;
    PolePreparationOptions const& opt;
    Cage cage;
    std::vector<PoleSpot> spots;
    std::map<int, size_t> spotOfPole;     // prepared pole vertex -> spot
    std::vector<PoleCandidate> original;  // detection on the control mesh
    // Per pole given a new link: the link's vertices and the old 1-link.
    std::map<int, std::vector<std::pair<std::vector<int>, std::vector<int>>>> links;
    // Spots an earlier trial edited without making them polar: left as they
    // are, with that trial's reason (n-gon faces, and quad-pole and fan vertices).
    std::map<int, std::string> skipFace, skipVertex;

    Preparer(ControlMesh const& m, PolePreparationOptions const& o)
        : mesh(m), opt(o), cage(makeCage(m)) {}

    void ngonCaps(Far::TopologyLevel const& L);
    void quadPoles(Far::TopologyLevel const& L);
    bool ringPass();
    void matchCentres();
    void finish();
};

void Preparer::ngonCaps(Far::TopologyLevel const& L) {
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        auto fv = L.GetFaceVertices(f);
        if ((int)fv.size() < opt.minNgonSize || L.IsFaceHole(f))
            continue;
        PoleSpot s;
        s.kind = PoleSpotKind::NgonCap;
        s.face = f;
        s.valence = fv.size();
        s.reason = "n-gon face of " + str(fv.size()) +
                   " vertices: Catmull-Clark's face point, not a polar vertex";
        std::vector<int> rim(fv.begin(), fv.end());
        std::string why =
            hasDuplicates(rim) ? "the face visits a vertex twice" : capLike(L, rim, {f});
        if (why.empty() && skipFace.count(f))
            why = skipFace[f];
        if (!why.empty()) {
            s.remedy = "no local edit: " + why;
            s.remaining = s.remedy;
        } else {
            s.remedy = "poke it into a fan of " + str(fv.size()) +
                       " triangles around its centre (a new link where the fan needs one)";
            s.preparedPole = poke(cage, f);
            s.edits.push_back("poked");
            spotOfPole[s.preparedPole] = spots.size();
        }
        spots.push_back(std::move(s));
    }
}

void Preparer::quadPoles(Far::TopologyLevel const& L) {
    std::vector<int> splitBy(L.GetNumFaces(), -1);
    for (int v = 0; v < L.GetNumVertices(); ++v) {
        int n = L.GetVertexFaces(v).size();
        if (n < opt.minQuadPoleValence || !allOf(L, v, 4) || L.IsVertexBoundary(v) ||
            L.IsVertexNonManifold(v))
            continue;
        PoleSpot s;
        s.kind = PoleSpotKind::QuadPole;
        s.vertex = v;
        s.valence = n;
        s.reason =
            "valence " + str(n) + " surrounded by quads: an extraordinary vertex of Catmull-Clark";
        std::string why;
        if (skipVertex.count(v))
            why = skipVertex[v];
        if (why.empty() && L.GetVertexSharpness(v) > 0.0f)
            why = "corner tag on the pole";
        for (int e : L.GetVertexEdges(v))
            if (why.empty() && L.GetEdgeSharpness(e) > 0.0f)
                why = "crease tag on an edge at the pole";
        for (int f : L.GetVertexFaces(v)) {
            if (why.empty() && L.IsFaceHole(f))
                why = "a hole face at the pole";
            if (why.empty() && splitBy[f] >= 0)
                why = "shares a quad with quad pole " + str(splitBy[f]);
        }
        if (!why.empty()) {
            s.remedy = "no local edit: " + why;
            s.remaining = s.remedy;
        } else {
            s.remedy = "split its quads along the diagonals through the pole into a fan of " +
                       str(2 * n) + " triangles, then insert a new link";
            for (int f : L.GetVertexFaces(v))
                splitBy[f] = v;
            splitQuads(cage, L, v);
            s.preparedPole = v;
            s.edits.push_back("split");
            spotOfPole[v] = spots.size();
        }
        spots.push_back(std::move(s));
    }
}

/// One pass of detection on the edited cage; a new link for every rejected
/// pole-like fan a link fixes (fans sharing a face wait for the next pass).
/// Returns whether anything changed.
bool Preparer::ringPass() {
    ControlMesh m = toMesh(cage);
    auto far = farTopology(m);
    Far::TopologyLevel const& L = far->GetLevel(0);
    internal::DetectionResult det = internal::DetectPoles(L, opt.minValence, false);
    std::set<int> used;
    bool changed = false;
    for (PoleCandidate const& cand : det.candidates) {
        if (cand.accepted)
            continue;
        int v = cand.vertex;
        PolarConfig cfg;
        if (!internal::ExamineFan(L, v, opt.minValence, cfg).empty())
            continue;
        std::set<int> own(cfg.fanFaces.begin(), cfg.fanFaces.end());
        bool known = spotOfPole.count(v) > 0;
        if (!capLike(L, cfg.link1, own).empty())
            continue;  // not pole-like (a vertex of a triangle mesh)
        if (!known && skipVertex.count(v)) {
            PoleSpot s;
            s.kind = PoleSpotKind::TriangleFan;
            s.vertex = v;
            s.valence = cfg.GetValence();
            s.reason = cand.reason;
            s.remedy = "no local edit: " + skipVertex[v];
            s.remaining = s.remedy;
            spotOfPole[v] = spots.size();
            spots.push_back(std::move(s));
            continue;
        }
        if (known && spots[spotOfPole[v]].preparedPole < 0)
            continue;
        if (!known) {
            if (v >= mesh.numVertices)
                continue;  // a vertex added by an earlier link
            PoleSpot s;
            s.kind = PoleSpotKind::TriangleFan;
            s.vertex = v;
            s.valence = cfg.GetValence();
            s.reason = cand.reason;
            for (PoleCandidate const& o : original)
                if (o.vertex == v)
                    s.reason = o.accepted ? "accepted before the other edits; then " + cand.reason
                                          : o.reason;
            s.remedy = "insert a new link between the pole and its 1-link";
            s.preparedPole = v;
            spotOfPole[v] = spots.size();
            spots.push_back(std::move(s));
        }
        bool busy = false;
        for (int f : cfg.fanFaces)
            busy |= used.count(f) > 0;
        if (busy)
            continue;
        used.insert(cfg.fanFaces.begin(), cfg.fanFaces.end());
        links[v].push_back({insertLink(cage, cfg, opt.ringPosition), cfg.link1});
        spots[spotOfPole[v]].edits.push_back("new link");
        changed = true;
    }
    return changed;
}

/// Moves each poked centre (and its new link, if any) so that the C^2PS limit
/// at the pole equals Catmull-Clark's limit at the n-gon's face point: with
/// 1-link l_h = a c + b_h (a = 1 - t after a new link, else 0), the pole's
/// limit p0 = w c + sum_h w_h l_h (PoleJet::EigenRow(0)) is affine in c.
void Preparer::matchCentres() {
    std::vector<int> faces;
    std::vector<size_t> which;
    for (size_t i = 0; i < spots.size(); ++i)
        if (spots[i].kind == PoleSpotKind::NgonCap && spots[i].preparedPole >= 0 &&
            links[spots[i].preparedPole].size() <= 1)
            faces.push_back(spots[i].face), which.push_back(i);
    if (faces.empty())
        return;
    std::vector<Row> target = catmarkFaceLimits(mesh, faces);
    ControlMesh m = toMesh(cage);
    auto far = farTopology(m);
    internal::DetectionResult det = internal::DetectPoles(far->GetLevel(0), opt.minValence, true);
    std::map<int, PolarConfig const*> cfgOf;
    for (PolarConfig const& c : det.poles)
        cfgOf[c.pole] = &c;
    FourierRow p0 = PoleJet::EigenRow(0);
    double t = opt.ringPosition;
    for (size_t i = 0; i < which.size(); ++i) {
        int c = spots[which[i]].preparedPole;
        if (!cfgOf.count(c))
            continue;
        PolarConfig const& cfg = *cfgOf[c];
        auto const& lk = links[c];
        bool ringed = !lk.empty();
        int n = cfg.GetValence();
        // The 1-link's rows without the centre: b_h = t q_h (new link) or l_h.
        std::vector<std::pair<Row const*, double>> terms{{&target[i], 1.0}};
        double W = 0.0;
        for (int h = 0; h < n; ++h) {
            double w = 0.0;
            for (int k = 0; k < kNumMoments; ++k)
                w += p0.moment[k] * PolarScheme::MomentWeight(Moment(k), n, h);
            W += w;
            int outer =
                ringed
                    ? lk[0].second[std::find(lk[0].first.begin(), lk[0].first.end(), cfg.link1[h]) -
                                   lk[0].first.begin()]
                    : cfg.link1[h];
            terms.push_back({&cage.vrows[outer], -w * (ringed ? t : 1.0)});
        }
        double a = p0.pole + (ringed ? (1.0 - t) * W : 0.0);
        if (std::fabs(a) < 1e-6)
            continue;
        for (auto& term : terms)
            term.second /= a;
        cage.vrows[c] = blend(terms);
        if (ringed)
            for (size_t h = 0; h < lk[0].first.size(); ++h)
                cage.vrows[lk[0].first[h]] =
                    blend({{&cage.vrows[c], 1.0 - t}, {&cage.vrows[lk[0].second[h]], t}});
    }
}

void Preparer::finish() {
    ControlMesh m = toMesh(cage);
    auto far = farTopology(m);
    internal::DetectionResult det = internal::DetectPoles(far->GetLevel(0), opt.minValence, false);
    std::unordered_map<int, PoleCandidate const*> byVertex;
    for (PoleCandidate const& c : det.candidates)
        byVertex[c.vertex] = &c;
    // Control fans rejected before and accepted now without an edit of their own.
    for (PoleCandidate const& o : original) {
        auto it = byVertex.find(o.vertex);
        if (o.accepted || spotOfPole.count(o.vertex) || it == byVertex.end() ||
            !it->second->accepted)
            continue;
        PoleSpot s;
        s.kind = PoleSpotKind::TriangleFan;
        s.vertex = o.vertex;
        s.valence = o.valence;
        s.reason = o.reason;
        s.remedy = "the edits of its neighbours";
        s.preparedPole = o.vertex;
        spots.push_back(std::move(s));
    }
    for (PoleSpot& s : spots) {
        if (s.preparedPole < 0)
            continue;
        auto it = byVertex.find(s.preparedPole);
        if (it == byVertex.end()) {
            s.remaining = "the prepared pole is not surrounded by triangles";
            continue;
        }
        s.polar = it->second->accepted;
        s.remaining = it->second->reason;
    }
}

PreparedCage assemble(ControlMesh const& mesh, Preparer& P);

PreparedCage runPreparation(ControlMesh const& mesh, PolePreparationOptions const& opt) {
    ValidateControlMesh(mesh);
    if (opt.minNgonSize < 4 || opt.minQuadPoleValence < 3 || opt.minValence < 3)
        throw Error(mesh.name, 0,
                    "pole preparation: minNgonSize must be at least 4, minQuadPoleValence and "
                    "minValence at least 3");
    if (!(opt.ringPosition > 0.0 && opt.ringPosition < 1.0))
        throw Error(mesh.name, 0, "pole preparation: ringPosition must lie in (0, 1)");
    auto far = farTopology(mesh);
    Far::TopologyLevel const& L = far->GetLevel(0);
    std::vector<PoleCandidate> original =
        internal::DetectPoles(L, opt.minValence, false).candidates;
    // Trials: a spot edited without becoming polar is left unedited in the
    // next trial (its edits would change the surface for nothing).
    std::map<int, std::string> skipFace, skipVertex;
    for (int trial = 0;; ++trial) {
        Preparer P(mesh, opt);
        P.original = original;
        P.skipFace = skipFace;
        P.skipVertex = skipVertex;
        P.ngonCaps(L);
        P.quadPoles(L);
        for (int pass = 0; pass < opt.maxRingPasses; ++pass)
            if (!P.ringPass())
                break;
        if (opt.matchPoleLimits)
            P.matchCentres();
        P.finish();
        bool again = false;
        for (PoleSpot const& s : P.spots)
            if (!s.edits.empty() && !s.polar) {
                std::string why = "edited, it stays rejected: " + s.remaining;
                if (s.kind == PoleSpotKind::NgonCap)
                    again |= skipFace.emplace(s.face, why).second;
                else
                    again |= skipVertex.emplace(s.vertex, why).second;
            }
        if (!again || trial >= 8)
            return assemble(mesh, P);
    }
}

PreparedCage assemble(ControlMesh const& mesh, Preparer& P) {
    PreparedCage out;
    out.mesh = toMesh(P.cage);
    out.vertexOperator = toOperator(P.cage.vrows, mesh.numVertices);
    for (size_t ch = 0; ch < P.cage.fvrows.size(); ++ch)
        out.fvarOperators.push_back(toOperator(P.cage.fvrows[ch], mesh.fvarChannels[ch].numValues));
    out.spots = std::move(P.spots);
    return out;
}

}  // namespace

PreparedCage PreparePoles(ControlMesh const& mesh, PolePreparationOptions const& options) {
    return runPreparation(mesh, options);
}

std::vector<PoleSpot> FindPoleSpots(ControlMesh const& mesh,
                                    PolePreparationOptions const& options) {
    std::vector<PoleSpot> spots = runPreparation(mesh, options).spots;
    for (PoleSpot& s : spots) {
        s.edits.clear();
        s.preparedPole = -1;
        s.polar = false;
    }
    return spots;
}

char const* PoleSpotKindName(PoleSpotKind kind) {
    switch (kind) {
        case PoleSpotKind::NgonCap:
            return "ngon";
        case PoleSpotKind::QuadPole:
            return "quad pole";
        case PoleSpotKind::TriangleFan:
            return "fan";
    }
    return "?";
}

}  // namespace far_polar
