//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The steps of PolarPatchTableFactory::Create: Far's patches outside links
// 0-2 of every pole, the C^2PS ring patches of levels 1..D there, and the
// polar end cap (see polarPatchTableFactory.h for the construction).
//
#include "polarPatchTableBuilder.h"

#include "farLevel.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"
#include "polarRings.h"
#include "polarRows.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTableFactory.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace far_polar {
namespace internal {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;

namespace {

std::string str(int i) {
    return std::to_string(i);
}

int otherEnd(Far::TopologyLevel const& L, int e, int v) {
    auto ev = L.GetEdgeVertices(e);
    return ev[0] == v ? ev[1] : ev[0];
}

int findQuad(Far::TopologyLevel const& L, int a, int b, int c, int d) {
    int e = L.FindEdge(a, b);
    if (e < 0)
        return -1;
    for (int f : L.GetEdgeFaces(e)) {
        auto fv = L.GetFaceVertices(f);
        if (fv.size() != 4)
            continue;
        int found = 0;
        for (int x : fv)
            found += x == a || x == b || x == c || x == d;
        if (found == 4)
            return f;
    }
    return -1;
}

// Why 2-link vertex h of R is not regular (interior, smooth, 4-valent with
// four quads, one outward edge, which sets R->link3[h]); empty when it is.
std::string irregular2LinkVertex(Far::TopologyLevel const& L, PoleRings* R, int h) {
    int n = (int)R->link2.size();
    int q = R->link2[h];
    if (L.IsVertexBoundary(q) || L.IsVertexNonManifold(q))
        return "2-link vertex " + str(q) + " is on a boundary";
    auto edges = L.GetVertexEdges(q);
    auto faces = L.GetVertexFaces(q);
    if (edges.size() != 4 || faces.size() != 4)
        return "2-link vertex " + str(q) + " has valence " + str(edges.size()) + " (4 needed)";
    for (int f : faces)
        if (L.GetFaceVertices(f).size() != 4)
            return "2-link vertex " + str(q) + " touches a face that is not a quad";
    if (L.GetVertexSharpness(q) > 0.0f)
        return "2-link vertex " + str(q) + " has a corner tag";
    int prev = R->link2[(h + n - 1) % n], next = R->link2[(h + 1) % n];
    for (int e : edges) {
        if (L.GetEdgeSharpness(e) > 0.0f)
            return "an edge at 2-link vertex " + str(q) + " has a crease tag";
        int o = otherEnd(L, e, q);
        if (o != R->link1[h] && o != prev && o != next)
            R->link3[h] = o;
    }
    if (R->link3[h] < 0)
        return "2-link vertex " + str(q) + " has no outward edge";
    return std::string();
}

// Why the 2-link of R is not regular (a vertex that is not, or the 3-link not
// a loop of n distinct vertices joined by quads); empty when it is. Sets link3.
std::string irregular2Link(Far::TopologyLevel const& L, PoleRings* R) {
    int n = (int)R->link2.size();
    for (int h = 0; h < n; ++h) {
        std::string why = irregular2LinkVertex(L, R, h);
        if (!why.empty())
            return why;
    }
    std::vector<int> s(R->link3);
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
        return "the 3-link visits a vertex twice";
    for (int h = 0; h < n; ++h)
        if (findQuad(L, R->link2[h], R->link2[(h + 1) % n], R->link3[(h + 1) % n], R->link3[h]) < 0)
            return "no quad between links 2 and 3 at column " + str(h);
    return std::string();
}

// The rings of one pole. The quads between links 1 and 2 always exist (polar
// detection); *irregular is set to why the 2-link is not regular, empty when
// it is. Only a regular 2-link gets the C^2PS rings of level 1 (they read
// link 3); an irregular one has link3 all -1.
PoleRings extractRings(Far::TopologyLevel const& L, PolarConfig const& cfg, std::string const& name,
                       std::string* irregular) {
    int n = cfg.GetValence();
    PoleRings R;
    R.link1 = cfg.link1;
    R.link2 = cfg.link2;
    R.fan = cfg.fanFaces;
    R.link3.assign(n, -1);
    R.quad12.assign(n, -1);
    for (int h = 0; h < n; ++h) {
        R.quad12[h] =
            findQuad(L, R.link1[h], R.link1[(h + 1) % n], R.link2[(h + 1) % n], R.link2[h]);
        if (R.quad12[h] < 0)
            throw Error(name, 0,
                        "polar patches: pole " + str(cfg.pole) + " (valence " + str(n) +
                            "): no quad between links 1 and 2 at column " + str(h));
    }
    *irregular = irregular2Link(L, &R);
    if (!irregular->empty())
        R.link3.assign(n, -1);
    return R;
}

// Row accumulation over a common column space (dense scratch, sparse output).
struct RowBuilder {
    std::vector<double> acc;
    std::vector<int> mark, cols;
    int gen = 0;
    explicit RowBuilder(int numColumns) : acc(numColumns, 0.0), mark(numColumns, -1) {}
    void begin() {
        ++gen;
        cols.clear();
    }
    void add(int c, double w) {
        if (mark[c] != gen) {
            mark[c] = gen;
            acc[c] = 0.0;
            cols.push_back(c);
        }
        acc[c] += w;
    }
    void addRow(SparseRows const& S, int r, double w) {
        if (w == 0.0)
            return;
        for (int k = S.offsets[r]; k < S.offsets[r + 1]; ++k)
            add(S.indices[k], w * S.weights[k]);
    }
    void end(SparseRows& out) {
        for (int c : cols)
            if (acc[c] != 0.0)
                out.Add(c, acc[c]);
        out.EndRow();
    }
};

}  // namespace

// far_polar::Compose(A, B) (tolerance 0: exact zeros dropped), B a ring grid
// whose rows past its head are rows of another table: rows r < headRows of
// the product into head, the others appended to tail. The accumulator is
// kept between calls (generation marks: no clearing). The same operations in
// the same order as Compose, so the rows are bitwise Compose's. Each row's
// inputs are read before its output is written (tail may be B's body).
void RingComposer::Compose(SparseRows const& A, RingGrid const& B, SparseRows& head, int headRows,
                           SparseRows* tail) {
    FAR_POLAR_CHECK(A.numColumns == B.GetNumRows(), "ring step: inner dimensions differ");
    int numColumns = B.head.numColumns;
    if ((int)slots.size() < numColumns) {
        slots.resize(numColumns, Slot{0.0, 0});
        touched.resize(numColumns);  // a row's distinct columns
    }
    head = SparseRows();
    head.numColumns = numColumns;
    int hn = B.head.GetNumRows();
    Slot* acc = slots.data();
    for (int r = 0; r < A.GetNumRows(); ++r) {
        unsigned g = ++gen;
        if (g == 0) {  // wrapped: clear the marks once
            for (Slot& x : slots)
                x.mark = 0;
            g = gen = 1;
        }
        int* t = touched.data();
        int nt = 0;
        for (int k = A.offsets[r]; k < A.offsets[r + 1]; ++k) {
            double wa = A.weights[k];
            int br = A.indices[k];
            SparseRows const& S = br < hn ? B.head : *B.body;
            int sr = br < hn ? br : B.bodyFirst + br - hn;
            int const* idx = S.indices.data();
            double const* w = S.weights.data();
            for (int l = S.offsets[sr], e = S.offsets[sr + 1]; l < e; ++l) {
                int c = idx[l];
                Slot& x = acc[c];
                if (x.mark != g) {
                    x.mark = g;
                    x.acc = 0.0;
                    t[nt++] = c;
                }
                x.acc += wa * w[l];
            }
        }
        SparseRows& C = r < headRows ? head : *tail;
        for (int i = 0; i < nt; ++i) {
            double w = acc[t[i]].acc;
            if (w != 0.0)
                C.Add(t[i], w);
        }
        C.EndRow();
    }
}

namespace {

// True when the columns (-1: none) are distinct.
bool distinctColumns(std::vector<int> columns) {
    std::sort(columns.begin(), columns.end());
    columns.erase(std::remove(columns.begin(), columns.end(), -1), columns.end());
    return std::adjacent_find(columns.begin(), columns.end()) == columns.end();
}

// Rows first..end-1 of rows appended to rows, column c renamed to
// columns[c] (>= 0).
void appendRenamedCopy(SparseRows& rows, int first, int end, std::vector<int> const& columns) {
    size_t b = rows.offsets[first], e = rows.offsets[end], o = rows.indices.size();
    rows.indices.reserve(o + (e - b));  // no reallocation below: reads stay valid
    rows.weights.reserve(o + (e - b));
    rows.offsets.reserve(rows.offsets.size() + (end - first));
    for (size_t i = b; i < e; ++i) {
        int c = columns[rows.indices[i]];
        FAR_POLAR_CHECK(c >= 0, "a polar row reads a column off its grid");
        rows.indices.push_back(c);
        rows.weights.push_back(rows.weights[i]);
    }
    for (int r = first + 1; r <= end; ++r)
        rows.offsets.push_back(rows.offsets[r] - (int)b + (int)o);
}

// Rows first..first+count-1 of src appended to dst (one copy of each array).
void appendRows(SparseRows& dst, SparseRows const& src, int first, int count) {
    if (count <= 0)
        return;
    int b = src.offsets[first], e = src.offsets[first + count];
    int shift = (int)dst.indices.size() - b;
    dst.indices.insert(dst.indices.end(), src.indices.begin() + b, src.indices.begin() + e);
    dst.weights.insert(dst.weights.end(), src.weights.begin() + b, src.weights.begin() + e);
    size_t o = dst.offsets.size();
    dst.offsets.insert(dst.offsets.end(), src.offsets.begin() + first + 1,
                       src.offsets.begin() + first + count + 1);
    for (size_t i = o; i < dst.offsets.size(); ++i)
        dst.offsets[i] += shift;
}

// A level-1 vertex that follows the C^2PS rules (pole < 0: Far's rule).
struct PolarRef {
    int pole = -1;
    PolarRowKind kind = PolarRowKind::Pole;
    int j = 0;
};

// Which level-1 vertices of Far's refiner are C^2PS vertices of an irregular
// pole: its new pole, 1-link (edge children of the spokes, face children of
// the fan triangles) and 2-link (vertex children of the 1-link, edge children
// of the rims).
std::vector<PolarRef> markPolarChildren(Far::TopologyRefiner const& far, PolarLevel const& L0,
                                        std::vector<PoleRings> const& rings,
                                        std::vector<uint8_t> const& irregular) {
    Far::TopologyLevel const& FL = far.GetLevel(0);
    std::vector<PolarRef> polar(far.GetLevel(1).GetNumVertices());
    for (int p = 0; p < (int)rings.size(); ++p) {
        if (!irregular[p])
            continue;
        for (int f : rings[p].quad12)
            FAR_POLAR_CHECK(FL.GetFaceChildVertex(f) >= 0,
                            "Far did not refine a 1-2 quad of an irregular pole");
        PolarConfig const& cfg = L0.poles[p];
        int n = cfg.GetValence();
        auto mark = [&](int child, PolarRowKind kind, int j) {
            if (child < 0)  // not refined (sparse): nothing reads it
                return;
            polar[child].pole = p;
            polar[child].kind = kind;
            polar[child].j = j;
        };
        mark(FL.GetVertexChildVertex(cfg.pole), PolarRowKind::Pole, 0);
        for (int h = 0; h < n; ++h) {
            int a = cfg.link1[h], b = cfg.link1[(h + 1) % n];
            mark(FL.GetEdgeChildVertex(FL.FindEdge(cfg.pole, a)), PolarRowKind::Link1, 2 * h);
            mark(FL.GetFaceChildVertex(cfg.fanFaces[h]), PolarRowKind::Link1, 2 * h + 1);
            mark(FL.GetVertexChildVertex(a), PolarRowKind::Link2, 2 * h);
            mark(FL.GetEdgeChildVertex(FL.FindEdge(a, b)), PolarRowKind::Link2, 2 * h + 1);
        }
    }
    return polar;
}

// Far's rows of refined level `level` over level - 1 (level 1: over
// [control | moments], the C^2PS vertices by rules (1)-(3) of configuration
// polar[r].pole of \p configs, its moments at V0 + 5 polar[r].pole); of the
// face-varying values of channel \p fvar when it is >= 0.
SparseRows farLevelRows(Far::PrimvarRefinerReal<double> const& primvar,
                        Far::TopologyRefiner const& far, int level,
                        std::vector<PolarConfig> const& configs, std::vector<PolarRef> const& polar,
                        int V0, int M, bool uniformFirst, int fvar) {
    Far::TopologyLevel const &P = far.GetLevel(level - 1), &C = far.GetLevel(level);
    int numParent = fvar < 0 ? P.GetNumVertices() : P.GetNumFVarValues(fvar);
    int numChild = fvar < 0 ? C.GetNumVertices() : C.GetNumFVarValues(fvar);
    RowRecorder rec(numChild, numParent, 16 * (size_t)numChild);
    RowRecorder::SrcArray src;
    auto dst = rec.Rows();
    if (fvar < 0)
        primvar.Interpolate(level, src, dst);
    else
        primvar.InterpolateFaceVarying(level, src, dst, fvar);
    rec.Finish();
    SparseRows cur;
    cur.numColumns = level == 1 ? V0 + M : numParent;
    RowBuilder rb(cur.numColumns);
    for (int r = 0; r < numChild; ++r) {
        if (level == 1 && polar[r].pole >= 0) {
            PolarRef const& pr = polar[r];
            rb.begin();
            AddPolarRow([&rb](int c, double w) { rb.add(c, w); }, configs[pr.pole],
                        V0 + 5 * pr.pole, pr.kind, pr.j, uniformFirst);
            rb.end(cur);
            continue;
        }
        FAR_POLAR_CHECK(rec.Has(r), "Far refined a vertex without a row");
        for (int k = 0; k < rec.Size(r); ++k)
            cur.Add(rec.Indices(r)[k], rec.Weights(r)[k]);
        cur.EndRow();
    }
    return cur;
}

// Far's local (end-cap) points over [control | moments], appended to `out`
// (Far's refined points over [control | moments]). Local point stencils index
// all levels of the refiner, level 0 first.
void appendFarLocalRows(Far::StencilTableReal<double> const* local, int V0, int M,
                        SparseRows& out) {
    if (!local || local->GetNumStencils() == 0)
        return;
    int refined = out.GetNumRows();
    RowBuilder rb(V0 + M);
    for (int i = 0; i < local->GetNumStencils(); ++i) {
        auto st = local->GetStencil(i);
        rb.begin();
        for (int k = 0; k < st.GetSize(); ++k) {
            int idx = st.GetVertexIndices()[k];
            double w = st.GetWeights()[k];
            FAR_POLAR_CHECK(idx >= 0 && idx < V0 + refined,
                            "Far's local point refers past its refined points");
            if (idx < V0)
                rb.add(idx, w);
            else
                rb.addRow(out, idx - V0, w);
        }
        rb.end(out);
    }
}

// Far's refined points, level by level (each over the level before), with the
// level-1 rows marked in \p polar replaced by rules (1)-(3) over [control |
// moments], composed level by level, then Far's local points \p local on top
// (vertex data, or channel \p fvar's values when it is >= 0).
SparseRows c2psFarLevels(Far::TopologyRefiner const& far,
                         Far::StencilTableReal<double> const* local,
                         std::vector<PolarConfig> const& configs,
                         std::vector<PolarRef> const& polar, int V0, int M, bool uniformFirst,
                         int fvar) {
    SparseRows out;
    out.numColumns = V0 + M;
    Far::PrimvarRefinerReal<double> primvar(far);
    SparseRows prev;  // the previous level over [control | moments]
    for (int level = 1; level <= far.GetMaxLevel(); ++level) {
        SparseRows cur =
            farLevelRows(primvar, far, level, configs, polar, V0, M, uniformFirst, fvar);
        if (level > 1)
            cur = Compose(cur, prev);
        appendRows(out, cur, 0, cur.GetNumRows());
        prev = std::move(cur);
    }
    appendFarLocalRows(local, V0, M, out);
    return out;
}

// Far's refined and local points over [control | moments] when some pole is
// irregular: c2psFarLevels with the level-1 C^2PS vertices of every irregular
// pole. Every refined or end-cap point that reads a level-1 C^2PS vertex then
// sees the C^2PS value; the others are Far's Catmull-Clark points, which
// C^2PS does not change.
SparseRows c2psFarRows(Far::TopologyRefiner const& far, Far::PatchTable const& table,
                       PolarLevel const& L0, std::vector<PoleRings> const& rings,
                       std::vector<uint8_t> const& irregular, int V0, int M, bool uniformFirst) {
    // Far refines the 1-2 quads at least once (their corners touch the fan
    // triangles, which Far's adaptive refinement isolates), so their patches
    // are over level-1 points.
    FAR_POLAR_CHECK(far.GetMaxLevel() >= 1,
                    "Far did not refine the 1-2 quads of an irregular pole");
    std::vector<PolarRef> polar = markPolarChildren(far, L0, rings, irregular);
    return c2psFarLevels(far, table.GetLocalPointStencilTable<double>(), L0.poles, polar, V0, M,
                         uniformFirst, -1);
}

// Far's refined points (all levels) and local points over the control
// vertices, as Far's stencil tables give them.
SparseRows farStencilRowsOf(Far::TopologyRefiner const& far, Far::PatchTable const& table, int V0) {
    Far::StencilTableFactoryReal<double>::Options so;
    so.generateControlVerts = false;
    so.generateIntermediateLevels = true;
    so.generateOffsets = true;
    std::unique_ptr<Far::StencilTableReal<double> const> st;
    if (far.GetMaxLevel() > 0)
        st.reset(Far::StencilTableFactoryReal<double>::Create(far, so));
    Far::StencilTableReal<double> const* local = table.GetLocalPointStencilTable<double>();
    if (local && local->GetNumStencils() > 0) {
        if (st)
            st.reset(Far::StencilTableFactoryReal<double>::AppendLocalPointStencilTable(
                far, st.get(), local));
        else
            st.reset(new Far::StencilTableReal<double>(*local));
    }
    SparseRows rows;
    rows.numColumns = V0;
    if (!st)
        return rows;
    for (int r = 0; r < st->GetNumStencils(); ++r) {
        auto s = st->GetStencil(r);
        for (int k = 0; k < s.GetSize(); ++k)
            rows.Add(s.GetVertexIndices()[k], s.GetWeights()[k]);
        rows.EndRow();
    }
    return rows;
}

Osd::PatchParam makeParam(int ptex, int u, int v, int depth, bool nonquad) {
    Osd::PatchParam p;
    p.Set(ptex, (short)u, (short)v, (unsigned short)depth, nonquad, 0, 0, true);
    p.sharpness = 0.0f;
    return p;
}

}  // namespace

PolarPatchTableBuilder::PolarPatchTableBuilder(PolarRefiner const& refiner, Options const& options)
    : _refiner(refiner),
      _options(options),
      _mesh(refiner.GetControlMesh()),
      _L0(refiner.GetLevelData(0)),
      _D(options.polarDepth),
      _V0(_L0.numVertices),
      _P((int)_L0.poles.size()),
      _M(5 * _P),
      _T(new PolarPatchTable()) {}

PolarPatchTableBuilder::~PolarPatchTableBuilder() = default;

void PolarPatchTableBuilder::CheckOptions() const {
    if (_D < 1 || _D > 16)
        throw Error(_mesh.name, 0, "polar patches: polar depth " + str(_D) + " is outside 1..16");
    if (_options.isolationLevel < 0 || _options.isolationLevel > 10)
        throw Error(
            _mesh.name, 0,
            "polar patches: isolation level " + str(_options.isolationLevel) + " is outside 0..10");
    for (PolarConfig const& c : _L0.poles) {
        int64_t cells = int64_t(c.GetValence()) << _D;
        if (cells > (int64_t(1) << 24))
            throw Error(_mesh.name, 0,
                        "polar patches: pole " + str(c.pole) + " at depth " + str(_D) + " needs " +
                            std::to_string(cells) + " columns (above 2^24)");
    }
}

void PolarPatchTableBuilder::checkIsolation(int p, std::string const& why) const {
    if (why.empty() || _options.isolationLevel >= 1)
        return;
    PolarConfig const& c = _L0.poles[p];
    throw Error(_mesh.name, 0,
                "polar patches: pole " + str(c.pole) + " (valence " + str(c.GetValence()) +
                    "): " + why +
                    "; its 1-2 quads need Far's patches at isolation level 1 or more "
                    "(isolation level 0 given)");
}

void PolarPatchTableBuilder::FindPoleRings() {
    _T->_numControl = _V0;
    _T->_depth = _D;
    _T->_moments = _refiner.GetFourierOperator();
    // The level-0 topology: the refiner's own Far refiner when only the polar
    // faces are built (Far's refiner of the patches is then made only if some
    // 1-2 quads need Far's patches, BuildFarPatches).
    if (_options.polarFacesOnly) {
        _topo = &_refiner.GetBaseFarRefiner();
    } else {
        _far = CreateFarRefiner(_L0, _mesh.sdcOptions, _mesh.name);
        _topo = _far.get();
    }
    Far::TopologyLevel const& FL = _topo->GetLevel(0);
    _polarFace.assign(_L0.GetNumFaces(), 0);
    _irregular.assign(_P, 0);
    for (int p = 0; p < _P; ++p) {
        std::string why;
        _rings.push_back(extractRings(FL, _L0.poles[p], _mesh.name, &why));
        _irregular[p] = !why.empty();
        _anyIrregular |= _irregular[p] != 0;
        checkIsolation(p, why);
        for (int f : _rings.back().fan)
            _polarFace[f] = 1;
        if (!_irregular[p])
            for (int f : _rings.back().quad12)
                _polarFace[f] = 1;
    }
    _ptex.reset(new Far::PtexIndices(*_topo));
    _T->_numPtexFaces = _ptex->GetNumFaces();
}

Far::PatchTableFactory::Options PolarPatchTableBuilder::farOptions() const {
    Far::PatchTableFactory::Options po(_options.isolationLevel);
    po.SetEndCapType(_options.endCap == Options::EndCap::GregoryBasis
                         ? Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS
                         : Far::PatchTableFactory::Options::ENDCAP_BSPLINE_BASIS);
    po.SetPatchPrecision<double>();
    po.generateVaryingTables = false;
    if (_options.generateFVarTables) {
        po.generateFVarTables = true;
        po.generateFVarLegacyLinearPatches = false;
        po.SetFVarPatchPrecision<double>();
    }
    return po;
}

// The faces given to Far: every face but the polar ones, or with
// Options::polarFacesOnly the 1-2 quads of the irregular poles and the
// options' farFaces only.
std::vector<int> PolarPatchTableBuilder::farFaces() const {
    std::vector<int> selected;
    if (!_options.polarFacesOnly) {
        for (int f = 0; f < _L0.GetNumFaces(); ++f)
            if (!_polarFace[f])
                selected.push_back(f);
        return selected;
    }
    for (int p = 0; p < _P; ++p)
        if (_irregular[p])
            selected.insert(selected.end(), _rings[p].quad12.begin(), _rings[p].quad12.end());
    for (int f : _options.farFaces) {
        if (f < 0 || f >= _L0.GetNumFaces())
            throw Error(_mesh.name, 0,
                        "polar patches: face " + str(f) + " of farFaces is not a face (" +
                            str(_L0.GetNumFaces()) + " faces)");
        if (_polarFace[f])
            throw Error(_mesh.name, 0,
                        "polar patches: face " + str(f) + " of farFaces is a polar face");
        selected.push_back(f);
    }
    std::sort(selected.begin(), selected.end());
    selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
    return selected;
}

void PolarPatchTableBuilder::BuildFarPatches() {
    _farRows.numColumns = _V0;
    std::vector<int> selected = farFaces();
    if (!selected.empty()) {
        if (!_far)
            _far = CreateFarRefiner(_L0, _mesh.sdcOptions, _mesh.name);
        Far::PatchTableFactory::Options po = farOptions();
        Far::ConstIndexArray sel(selected.data(), (int)selected.size());
        _far->RefineAdaptive(po.GetRefineAdaptiveOptions(), sel);
        _T->_far.reset(Far::PatchTableFactory::Create(*_far, po, sel));
        farStencilRows();
        copyFarArrays();
    }
    _T->_numFarLocal = _farRows.GetNumRows();
}

void PolarPatchTableBuilder::farStencilRows() {
    if (!_anyIrregular)
        _farRows = farStencilRowsOf(*_far, *_T->_far, _V0);
    else
        _farRows = c2psFarRows(*_far, *_T->_far, _L0, _rings, _irregular, _V0, _M,
                               _refiner.GetOptions().uniformFirstStep);
}

// Far's arrays, its patches and indices (remapped into our point space).
void PolarPatchTableBuilder::copyFarArrays() {
    PolarPatchTable& T = *_T;
    Far::PatchTable const& FT = *T._far;
    for (int idx : FT.GetPatchControlVerticesTable())
        T._indices.push_back(idx < _V0 ? idx : idx + _M);
    int base = 0, ibase = 0;
    for (int a = 0; a < FT.GetNumPatchArrays(); ++a) {
        int np = FT.GetNumPatches(a);
        Far::PatchDescriptor desc = FT.GetPatchArrayDescriptor(a);
        T._arrays.emplace_back(desc, np, ibase, base);
        for (int i = 0; i < np; ++i) {
            Far::PatchParam fp = FT.GetPatchParam(a, i);
            Osd::PatchParam op;
            op.field0 = fp.field0;
            op.field1 = fp.field1;
            op.sharpness = 0.0f;
            T._params.push_back(op);
            T._kind.push_back(PolarPatchKind::Far);
            T._level.push_back(-1);
        }
        base += np;
        ibase += np * desc.GetNumControlVertices();
    }
    T._numFarArrays = FT.GetNumPatchArrays();
    T._numFarPatches = base;
}

// Sizes known up front (growing the arrays by doubling copies them and faults
// twice the pages): ring rows 5 n 2^m per level, cap rows 2 n 2^D, about 11
// weights each; 4 n 2^D cells of 16 indices.
void PolarPatchTableBuilder::reservePolarPoints() {
    PolarPatchTable& T = *_T;
    size_t points = _farRows.GetNumRows(), weights = _farRows.GetNumWeights(), cells = 0;
    for (PolarConfig const& c : _L0.poles) {
        size_t n = c.GetValence();
        points += 5 * (n << (_D + 1)) + 2 * (n << _D);
        cells += 2 * (n << (_D + 1)) + 2 * (n << _D);
    }
    weights += 12 * (points - _farRows.GetNumRows());
    T._local.offsets.reserve(points + 1);
    T._local.indices.reserve(weights);
    T._local.weights.reserve(weights);
    T._indices.reserve(T._indices.size() + 16 * cells);
    T._params.reserve(T._params.size() + cells);
    T._kind.reserve(T._kind.size() + cells);
    T._level.reserve(T._level.size() + cells);
}

// A level-0 ring grid: the pole, five moments, links 1-3 (entries -1 give
// empty rows), over numColumns columns.
static SparseRows ringGrid(int pole, int momentBase, std::vector<int> const* const links[3],
                           int numColumns) {
    SparseRows lev;
    lev.numColumns = numColumns;
    lev.Add(pole, 1.0);
    lev.EndRow();
    for (int k = 0; k < kNumMoments; ++k) {
        lev.Add(momentBase + k, 1.0);
        lev.EndRow();
    }
    for (int l = 0; l < 3; ++l)
        for (int x : *links[l]) {
            if (x >= 0)
                lev.Add(x, 1.0);
            lev.EndRow();
        }
    return lev;
}

// Level-0 grid of pole p over [control | moments]: pole, moments, links 1-3.
// An irregular pole has no link 3 (empty rows: rows 1..3 of level 1 read rows
// 1..2 only, and rows 4..5 of level 1, which read it, are dropped).
SparseRows PolarPatchTableBuilder::levelZeroGrid(int p) const {
    PoleRings const& R = _rings[p];
    std::vector<int> const* const links[3] = {&R.link1, &R.link2, &R.link3};
    return ringGrid(_L0.poles[p].pole, _V0 + 5 * p, links, _V0 + _M);
}

// The ring rows 1..5 of levels 1..D of pole p from its level-0 grid \p lev
// (only rows 1..3 of level 1 of an irregular pole, and only for D = 1),
// appended to \p local (point index of its row 0: \p localBase), their point
// indices in \p ringBase (per level, row 1); returns the level-D grid.
RingGrid PolarPatchTableBuilder::appendRingRows(int p, SparseRows grid, SparseRows& local,
                                                int localBase, std::vector<int>& ringBase) const {
    bool uniformFirst = _refiner.GetOptions().uniformFirstStep;
    ringBase.assign(_D + 1, -1);
    int N = _L0.poles[p].GetValence();
    RingGrid lev;
    lev.head = std::move(grid);
    for (int m = 0; m < _D; ++m) {
        SparseRows const& op = ringStep(N, uniformFirst && m == 0, lev.GetNumRows());
        RingGrid next;
        N *= 2;
        if (_irregular[p] && m == 0) {
            // Level 1 of an irregular pole: only the end cap of D = 1 reads
            // it (rows 1..3); the 1-2 quads are Far's.
            _ring.Compose(op, lev, next.head, op.GetNumRows(), nullptr);
            if (_D == 1) {
                ringBase[1] = localBase + local.GetNumRows();
                appendRows(local, next.head, 6, 3 * N);
            }
        } else {  // rows 1..5 of the level straight into local
            int first = local.GetNumRows();
            _ring.Compose(op, lev, next.head, 6, &local);
            next.body = &local;
            next.bodyFirst = first;
            next.bodyRows = kRingRowsOut * N;
            ringBase[m + 1] = localBase + first;
        }
        lev = std::move(next);
    }
    return lev;
}

// The rows of one ring step from valence N (EmitRingStep) over numColumns
// columns, made once per (N, uniform) for all poles.
SparseRows const& PolarPatchTableBuilder::ringStep(int N, bool uniform, int numColumns) const {
    SparseRows& op = _ringSteps[std::make_pair(N, uniform)];
    if (op.GetNumRows() == 0) {
        size_t opRows = 6 + (size_t)kRingRowsOut * 2 * N;
        op.offsets.reserve(opRows + 1);
        op.indices.reserve(10 * opRows);
        op.weights.reserve(10 * opRows);
        EmitRingStep(N, uniform, op);
    }
    op.numColumns = numColumns;
    return op;
}

// The end cap's rows -1 and 0 at level D (N = n 2^D) from the level-D grid,
// appended to \p local; returns the point index of the first.
int PolarPatchTableBuilder::appendCapRows(int p, RingGrid const& lev, SparseRows& local,
                                          int localBase) const {
    int N = _L0.poles[p].GetValence() << _D;
    RowBuilder rb(lev.head.numColumns);
    std::array<FourierRow, 3> jet = {PoleJet::DerivativeRow(0), PoleJet::DerivativeRow(1),
                                     PoleJet::DerivativeRow(2)};
    int hn = lev.head.GetNumRows();
    auto addRow = [&](int r, double w) {
        if (r < hn)
            rb.addRow(lev.head, r, w);
        else
            rb.addRow(*lev.body, lev.bodyFirst + r - hn, w);
    };
    auto addJet = [&](FourierRow const& fr, double w) {
        addRow(0, w * fr.pole);
        for (int k = 0; k < kNumMoments; ++k)
            addRow(1 + k, w * fr.moment[k]);
    };
    int capBase = localBase + local.GetNumRows();
    std::vector<double> cs(2 * (size_t)N);  // cos, sin of 2 pi j / N (both rows)
    for (int j = 0; j < N; ++j) {
        cs[2 * j] = std::cos(2.0 * M_PI * j / N);
        cs[2 * j + 1] = std::sin(2.0 * M_PI * j / N);
    }
    for (int row = -1; row <= 0; ++row)
        for (int j = 0; j < N; ++j) {
            double c = cs[2 * j], s = cs[2 * j + 1];
            rb.begin();
            int q1 = RingIndex(N, 1, j);
            if (row == -1) {  // q_1j - 2 T_j
                addRow(q1, 1.0);
                addJet(jet[1], -2.0 * c);
                addJet(jet[2], -2.0 * s);
            } else {  // (6 p0 - 2 q_1j + 2 T_j) / 4
                addJet(jet[0], 1.5);
                addRow(q1, -0.5);
                addJet(jet[1], 0.5 * c);
                addJet(jet[2], 0.5 * s);
            }
            rb.end(local);
        }
    return capBase;
}

// The vertex-data ring and cap rows of every pole, written once into the
// table's local points. They are composed over the pole's level-0 grid
// (column r = grid row r: pole, moments, links 1-3) and the columns then
// renamed to the grid's; the next pole of the same valence and kind of
// 2-link copies them, renamed to its grid. Every grid row is one column of
// weight 1 (or empty), so this is the same arithmetic, in the same order, as
// composing over [control | moments] (the rows are bitwise the same) when
// the grid's columns are distinct; a pole whose grid repeats a vertex is
// composed over [control | moments] directly.
void PolarPatchTableBuilder::BuildPolarPoints() {
    SparseRows& local = _T->_local;
    local.numColumns = _V0 + _M;
    reservePolarPoints();
    appendRows(local, _farRows, 0, _farRows.GetNumRows());
    _ringBase.assign(_P, std::vector<int>());
    _capBase.assign(_P, 0);
    std::map<std::pair<int, bool>, std::array<int, 3>> shared;  // pole, its first and end rows
    std::vector<int> toPole(_V0 + _M, -1);  // the copied pole's columns to this pole's
    for (int p = 0; p < _P; ++p) {
        std::vector<int> columns = gridColumns(p);
        int first = local.GetNumRows();
        if (!distinctColumns(columns)) {
            RingGrid lev = appendRingRows(p, levelZeroGrid(p), local, _V0 + _M, _ringBase[p]);
            _capBase[p] = appendCapRows(p, lev, local, _V0 + _M);
            continue;
        }
        auto key = std::make_pair(_L0.poles[p].GetValence(), _irregular[p] != 0);
        auto it = shared.find(key);
        if (it == shared.end()) {
            appendOwnGridRows(p, local);
            shared[key] = {p, first, local.GetNumRows()};
            for (int k = local.offsets[first]; k < (int)local.indices.size(); ++k) {
                int c = columns[local.indices[k]];
                FAR_POLAR_CHECK(c >= 0, "a polar row reads an empty grid row");
                local.indices[k] = c;
            }
            continue;
        }
        int q = it->second[0];
        std::vector<int> from = gridColumns(q);
        for (int i = 0; i < (int)from.size(); ++i)
            if (from[i] >= 0)
                toPole[from[i]] = columns[i];
        appendRenamedCopy(local, it->second[1], it->second[2], toPole);
        for (int c : from)
            if (c >= 0)
                toPole[c] = -1;
        int shift = first - it->second[1];
        _ringBase[p] = _ringBase[q];
        for (int& b : _ringBase[p])
            b = b < 0 ? -1 : b + shift;
        _capBase[p] = _capBase[q] + shift;
    }
}

// The columns of pole p's level-0 grid rows (levelZeroGrid; -1: an empty row).
std::vector<int> PolarPatchTableBuilder::gridColumns(int p) const {
    PoleRings const& R = _rings[p];
    std::vector<int> c = {_L0.poles[p].pole};
    for (int k = 0; k < kNumMoments; ++k)
        c.push_back(_V0 + 5 * p + k);
    for (auto const* link : {&R.link1, &R.link2, &R.link3})
        c.insert(c.end(), link->begin(), link->end());
    return c;
}

// Pole p's ring and cap rows over its own level-0 grid (column r: row r of
// gridColumns(p)) appended to local, their point indices in _ringBase[p] and
// _capBase[p].
void PolarPatchTableBuilder::appendOwnGridRows(int p, SparseRows& local) {
    int n = _L0.poles[p].GetValence();
    std::vector<int> own[3];
    for (int l = 0; l < 3; ++l)
        for (int h = 0; h < n; ++h)
            own[l].push_back(l == 2 && _irregular[p] ? -1 : 6 + l * n + h);
    std::vector<int> const* const links[3] = {&own[0], &own[1], &own[2]};
    RingGrid lev =
        appendRingRows(p, ringGrid(0, 1, links, 6 + 3 * n), local, _V0 + _M, _ringBase[p]);
    _capBase[p] = appendCapRows(p, lev, local, _V0 + _M);
}

void PolarPatchTableBuilder::BuildPtexRegions() {
    _T->_regions.assign(_T->_numPtexFaces, PtexRegion());
    for (int p = 0; p < _P; ++p) {
        int n = _L0.poles[p].GetValence();
        PolePatches pp;
        pp.valence = n;
        pp.farQuads = _irregular[p] != 0;
        pp.firstLevel = _irregular[p] && _D > 1 ? 2 : 1;
        pp.cornerPtex.resize(n);
        pp.quadPtex.resize(n);
        pp.linkPtex.resize(2 * n);
        for (int h = 0; h < n; ++h) {
            quadRegion(p, h, pp);
            fanRegions(p, h, pp);
        }
        _T->_poles.push_back(std::move(pp));
    }
}

// The 1-2 quad h of pole p: its corners to (r, tau).
void PolarPatchTableBuilder::quadRegion(int p, int h, PolePatches& pp) {
    PoleRings const& R = _rings[p];
    int hn = (h + 1) % pp.valence;
    int qf = R.quad12[h];
    auto fv = _topo->GetLevel(0).GetFaceVertices(qf);
    auto polar = [&](int v, double out[2]) {
        if (v == R.link1[h])
            out[0] = 1, out[1] = h;
        else if (v == R.link1[hn])
            out[0] = 1, out[1] = h + 1;
        else if (v == R.link2[h])
            out[0] = 2, out[1] = h;
        else
            out[0] = 2, out[1] = h + 1;
    };
    double c0[2], c1[2], c3[2];
    polar(fv[0], c0);
    polar(fv[1], c1);
    polar(fv[3], c3);
    int qp = _ptex->GetFaceId(qf);
    pp.quadPtex[h] = qp;
    PtexRegion& RQ = _T->_regions[qp];
    RQ.kind = _irregular[p] ? 3 : 1;
    RQ.pole = p;
    RQ.sector = h;
    for (int i = 0; i < 2; ++i) {
        RQ.O[i] = c0[i];
        RQ.A[i] = c1[i] - c0[i];
        RQ.B[i] = c3[i] - c0[i];
    }
}

// The three ptex faces of fan triangle h of pole p.
void PolarPatchTableBuilder::fanRegions(int p, int h, PolePatches& pp) {
    PoleRings const& R = _rings[p];
    int tf = R.fan[h];
    auto tv = _topo->GetLevel(0).GetFaceVertices(tf);
    int first = _ptex->GetFaceId(tf);
    for (int c = 0; c < 3; ++c) {
        PtexRegion& RG = _T->_regions[first + c];
        RG.pole = p;
        RG.sector = h;
        if (tv[c] == _L0.poles[p].pole) {
            RG.kind = 2;
            pp.cornerPtex[h] = first + c;
        } else if (tv[c] == R.link1[h]) {
            RG.kind = 1;
            RG.O[0] = 1, RG.O[1] = h;
            RG.A[0] = 0, RG.A[1] = 0.5;
            RG.B[0] = -0.5, RG.B[1] = 0;
            pp.linkPtex[2 * h] = first + c;
        } else {
            RG.kind = 1;
            RG.O[0] = 1, RG.O[1] = h + 1;
            RG.A[0] = -0.5, RG.A[1] = 0;
            RG.B[0] = 0, RG.B[1] = -0.5;
            pp.linkPtex[2 * h + 1] = first + c;
        }
    }
}

void PolarPatchTableBuilder::BuildPolarPatches() {
    _firstPolarPatch = (int)_T->_params.size();
    _firstPolarIndex = (int)_T->_indices.size();
    for (int p = 0; p < _P; ++p)
        appendPolePatches(p);
}

void PolarPatchTableBuilder::appendPolePatches(int p) {
    PolePatches& pp = _T->_poles[p];
    pp.firstPatch.assign(_D + 1, -1);
    pp.firstBand.assign(_D + 1, 2);
    pp.firstBand[_D] = 0;
    for (int m = pp.firstLevel; m <= _D; ++m) {
        int N = pp.valence << m;
        pp.firstPatch[m] = (int)_T->_params.size();
        CellLevel L{p, m, std::ldexp(1.0, -m), std::ldexp(1.0, m), levelGrid(p, m)};
        // Level 1 of an irregular pole (D = 1): the end cap only, radii [0, 1].
        int lastBand = m == 1 && _irregular[p] ? 1 : 3;
        for (int k = pp.firstBand[m]; k <= lastBand; ++k)
            for (int j = 0; j < N; ++j)
                appendPatch(L, k, j);
    }
}

static void gridRowOutOfRange(int k) {  // throws
    FAR_POLAR_CHECK(false, k >= 1 ? "ring row out of range" : "cap row out of range");
}

// The point index of row k (-1..5), column j of the level's grid. Patches
// read columns within a few of 0..N-1: wrapped by steps of N.
inline int LevelGrid::operator()(int k, int j) const {
    while (j < 0)
        j += N;
    while (j >= N)
        j -= N;
    if (k >= 1) {
        if (k > 5)
            gridRowOutOfRange(k);
        return ringBase + (k - 1) * N + j;
    }
    if (!capLevel || k < -1)
        gridRowOutOfRange(k);
    return capBase + (k + 1) * N + j;
}

// The level-m grid of valence n 2^m whose ring rows start at ringBase[m] and
// cap rows (level D only) at capBase.
static LevelGrid levelGridOf(int n, int D, std::vector<int> const& ringBase, int capBase, int m) {
    LevelGrid g;
    g.N = n << m;
    g.ringBase = ringBase[m];
    g.capBase = capBase;
    g.capLevel = m == D;
    return g;
}

static int gridPoint(int n, int D, std::vector<int> const& ringBase, int capBase, int m, int k,
                     int j) {
    return levelGridOf(n, D, ringBase, capBase, m)(k, j);
}

LevelGrid PolarPatchTableBuilder::levelGrid(int p, int m) const {
    return levelGridOf(_L0.poles[p].GetValence(), _D, _ringBase[p], _capBase[p], m);
}

// The patch of cell (band k, column j) of level m of pole p: radii
// [k, k+1] 2^-m, angles [j, j+1] 2^-m, in the ptex face that holds it.
void PolarPatchTableBuilder::appendPatch(CellLevel const& L, int k, int j) {
    PolePatches const& pp = _T->_poles[L.p];
    int m = L.m, h = j >> m;
    double r0 = k * L.delta, t0 = j * L.delta;
    int region;
    if (r0 >= 1.0)
        region = pp.quadPtex[h];
    else if (r0 >= 0.5)
        region = pp.linkPtex[2 * h + ((t0 - h) < 0.5 ? 0 : 1)];
    else
        region = pp.cornerPtex[h];
    if (_T->_regions[region].kind == 2) {
        int cp[16], grid[16][2];
        for (int i = 0; i < 4; ++i)
            for (int l = 0; l < 4; ++l) {
                grid[4 * i + l][0] = k - 1 + l;
                grid[4 * i + l][1] = j - 1 + i;
                cp[4 * i + l] = L.grid(k - 1 + l, j - 1 + i);
            }
        _T->_params.push_back(makeParam(region, 0, 0, 0, false));
        _T->_indices.insert(_T->_indices.end(), cp, cp + 16);
        keepCell(L.p, m, k, j, grid);
    } else {
        affinePatch(L, k, j, region);
    }
    _T->_kind.push_back(m == _D && k < 2 ? PolarPatchKind::Cap : PolarPatchKind::Ring);
    _T->_level.push_back(m);
}

// A cell in an affine ptex region: its sub-square of the ptex face (depth m)
// and its control points in the order of the ptex axes.
void PolarPatchTableBuilder::affinePatch(CellLevel const& L, int k, int j, int region) {
    PtexRegion const& RG = _T->_regions[region];
    int m = L.m;
    double delta = L.delta;
    double r0 = k * delta, t0 = j * delta;
    if (region != _axes.region) {  // the region's axes in grid steps
        _axes.region = region;
        _axes.sR = std::fabs(RG.A[0]) + std::fabs(RG.A[1]);
        _axes.Ar = (int)std::lround(RG.A[0] / _axes.sR);
        _axes.At = (int)std::lround(RG.A[1] / _axes.sR);
        _axes.Br = (int)std::lround(RG.B[0] / _axes.sR);
        _axes.Bt = (int)std::lround(RG.B[1] / _axes.sR);
    }
    double sR = _axes.sR;
    double f = delta / sR;
    double aa = sR * sR;
    double umin = 1e30, vmin = 1e30;
    for (int a = 0; a <= 1; ++a)
        for (int b = 0; b <= 1; ++b) {
            double X[2] = {r0 + a * delta - RG.O[0], t0 + b * delta - RG.O[1]};
            umin = std::min(umin, (X[0] * RG.A[0] + X[1] * RG.A[1]) / aa);
            vmin = std::min(vmin, (X[0] * RG.B[0] + X[1] * RG.B[1]) / aa);
        }
    int u0 = (int)std::lround(umin / f), v0 = (int)std::lround(vmin / f);
    double X0[2] = {RG.O[0] + u0 * f * RG.A[0] + v0 * f * RG.B[0],
                    RG.O[1] + u0 * f * RG.A[1] + v0 * f * RG.B[1]};
    int row0 = (int)std::lround(X0[0] * L.scale);
    int col0 = (int)std::lround(X0[1] * L.scale);
    int Ar = _axes.Ar, At = _axes.At, Br = _axes.Br, Bt = _axes.Bt;
    int cp[16], grid[16][2];
    for (int i = 0; i < 4; ++i)
        for (int l = 0; l < 4; ++l) {
            grid[4 * i + l][0] = row0 + (l - 1) * Ar + (i - 1) * Br;
            grid[4 * i + l][1] = col0 + (l - 1) * At + (i - 1) * Bt;
            cp[4 * i + l] = L.grid(grid[4 * i + l][0], grid[4 * i + l][1]);
        }
    bool nonquad = sR < 0.75;
    _T->_params.push_back(makeParam(region, u0, v0, m, nonquad));
    _T->_indices.insert(_T->_indices.end(), cp, cp + 16);
    keepCell(L.p, m, k, j, grid);
}

void PolarPatchTableBuilder::keepCell(int p, int m, int k, int j, int const cp[16][2]) {
    if (!_options.generateFVarTables)
        return;
    PolarCell cell;
    cell.p = p, cell.m = m, cell.k = k, cell.j = j;
    std::copy(&cp[0][0], &cp[0][0] + 32, &cell.cp[0][0]);
    _cells.push_back(cell);
}

// --- Face-varying patches.

static std::vector<std::vector<std::array<double, 3>>> fanLinks(int D, bool linearAll);

void PolarPatchTableBuilder::BuildFVarPatches() {
    if (!_options.generateFVarTables)
        return;
    FAR_POLAR_CHECK(_cells.size() == _T->_params.size() - (size_t)_firstPolarPatch,
                    "a polar patch without its cell");
    _T->_fvar.resize(_mesh.fvarChannels.size());
    for (int c = 0; c < (int)_T->_fvar.size(); ++c) {
        PolarPatchTable::FVarChannel& F = _T->_fvar[c];
        F.numControl = _L0.fvar[c].numValues;
        F.width = _mesh.fvarChannels[c].width;
        F.moments = _refiner.GetFVarFourierOperator(c);
        F.local.numColumns = F.numControl + F.moments.GetNumRows();
        copyFarFVar(c, F);
        appendFVarPolarPoints(c, F);
        _fanPoints.clear();
        _fanLinks = fanLinks(_D, _mesh.sdcOptions.GetFVarLinearInterpolation() ==
                                     OpenSubdiv::Sdc::Options::FVAR_LINEAR_ALL);
        appendFVarPolarPatches(c, F);
    }
}

// Far's face-varying values of channel c (refined levels, then local points)
// over the control values, as Far's stencil tables give them.
static SparseRows farFVarRowsOf(Far::TopologyRefiner const& far, Far::PatchTable const& table,
                                int c, int numColumns) {
    using Factory = Far::StencilTableFactoryReal<double>;
    Factory::Options so;
    so.interpolationMode = Factory::INTERPOLATE_FACE_VARYING;
    so.fvarChannel = (unsigned)c;
    so.generateControlVerts = false;
    so.generateIntermediateLevels = true;
    so.generateOffsets = true;
    std::unique_ptr<Far::StencilTableReal<double> const> st;
    if (far.GetMaxLevel() > 0)
        st.reset(Factory::Create(far, so));
    Far::StencilTableReal<double> const* local =
        table.GetLocalPointFaceVaryingStencilTable<double>(c);
    if (local && local->GetNumStencils() > 0) {
        if (st)
            st.reset(Factory::AppendLocalPointStencilTableFaceVarying(far, st.get(), local, c));
        else
            st.reset(new Far::StencilTableReal<double>(*local));
    }
    SparseRows rows;
    rows.numColumns = numColumns;
    for (int r = 0; st && r < st->GetNumStencils(); ++r) {
        auto s = st->GetStencil(r);
        for (int k = 0; k < s.GetSize(); ++k)
            rows.Add(s.GetVertexIndices()[k], s.GetWeights()[k]);
        rows.EndRow();
    }
    return rows;
}

// Far's face-varying patches of channel c: its rows, arrays, values (remapped
// past the channel's moments) and params.
void PolarPatchTableBuilder::copyFarFVar(int c, PolarPatchTable::FVarChannel& F) {
    Far::PatchTable const* FT = _T->_far.get();
    if (!FT)
        return;
    FAR_POLAR_CHECK(FT->GetNumFVarChannels() == (int)_T->_fvar.size(),
                    "Far made face-varying patches for another number of channels");
    SparseRows rows = _anyIrregular ? c2psFarFVarRows(c, F) : SparseRows();
    if (rows.GetNumRows() == 0)
        rows = farFVarRowsOf(*_far, *FT, c, F.local.numColumns);
    appendRows(F.local, rows, 0, rows.GetNumRows());
    F.numFarLocal = rows.GetNumRows();
    int M = F.moments.GetNumRows(), base = 0;
    for (int a = 0; a < FT->GetNumPatchArrays(); ++a) {
        int np = FT->GetNumPatches(a);
        F.arrays.emplace_back(FT->GetFVarPatchDescriptorRegular(c),
                              FT->GetFVarPatchDescriptorIrregular(c), np, (int)F.indices.size(),
                              base);
        for (int idx : FT->GetPatchArrayFVarValues(a, c))
            F.indices.push_back(idx < F.numControl ? idx : idx + M);
        Far::ConstPatchParamArray fp = FT->GetPatchArrayFVarPatchParams(a, c);
        for (int i = 0; i < np; ++i) {
            Osd::PatchParam op;
            op.field0 = fp[i].field0;
            op.field1 = fp[i].field1;
            op.sharpness = 0.0f;
            F.params.push_back(op);
        }
        base += np;
    }
}

// Far's values of channel c over [values | moments] where the channel is
// continuous at a pole with an irregular 2-link (its 1-2 quads are Far's
// patches): the level-1 values of that pole's C^2PS vertices by rules
// (1)-(3) on the channel's configuration, as c2psFarRows does for the
// positions. Empty (no rows) where no such pole exists.
SparseRows PolarPatchTableBuilder::c2psFarFVarRows(int c,
                                                   PolarPatchTable::FVarChannel const& F) const {
    PolarFVarLevel const& ch = _L0.fvar[c];
    std::vector<uint8_t> mask(_P, 0);
    bool any = false;
    for (int p = 0; p < _P; ++p) {
        mask[p] = _irregular[p] && p < (int)ch.poleConfig.size() && ch.poleConfig[p] >= 0;
        any |= mask[p] != 0;
    }
    if (!any)
        return SparseRows();
    std::vector<PolarRef> byVertex = markPolarChildren(*_far, _L0, _rings, mask);
    Far::TopologyLevel const& L1 = _far->GetLevel(1);
    std::vector<PolarRef> byValue(L1.GetNumFVarValues(c));
    for (int f = 0; f < L1.GetNumFaces(); ++f) {
        auto fv = L1.GetFaceVertices(f);
        auto fval = L1.GetFaceFVarValues(f, c);
        for (int k = 0; k < fv.size(); ++k) {
            PolarRef r = byVertex[fv[k]];
            if (r.pole < 0)
                continue;
            r.pole = ch.poleConfig[r.pole];  // the channel's configuration
            byValue[fval[k]] = r;
        }
    }
    return c2psFarLevels(*_far, _T->_far->GetLocalPointFaceVaryingStencilTable<double>(c),
                         ch.configs, byValue, F.numControl, F.moments.GetNumRows(),
                         _refiner.GetOptions().uniformFirstStep, c);
}

// The level-0 value grid of pole p where channel c is continuous: the pole's
// value, its five moments, the values of links 1-3 (link 3 read from the
// 2-3 quads, whose link-2 edges are continuous; none at an irregular pole).
SparseRows PolarPatchTableBuilder::fvarGrid(int c, int p,
                                            PolarPatchTable::FVarChannel const& F) const {
    PolarFVarLevel const& ch = _L0.fvar[c];
    PolarConfig const& vc = ch.configs[ch.poleConfig[p]];
    PoleRings const& R = _rings[p];
    int n = (int)R.link1.size();
    Far::TopologyLevel const& FL = _topo->GetLevel(0);
    std::vector<int> link3(n, -1);
    for (int h = 0; h < n && !_irregular[p]; ++h) {
        int f = findQuad(FL, R.link2[h], R.link2[(h + 1) % n], R.link3[(h + 1) % n], R.link3[h]);
        auto fv = FL.GetFaceVertices(f);
        auto fval = FL.GetFaceFVarValues(f, c);
        for (int k = 0; k < fv.size(); ++k)
            if (fv[k] == R.link3[h])
                link3[h] = fval[k];
    }
    std::vector<int> const* const links[3] = {&vc.link1, &vc.link2, &link3};
    return ringGrid(vc.pole, F.numControl + 5 * ch.poleConfig[p], links, F.local.numColumns);
}

// The C^2PS ring and cap values of channel c at every pole where it is
// continuous (the same rows as the positions', on the channel's values).
void PolarPatchTableBuilder::appendFVarPolarPoints(int c, PolarPatchTable::FVarChannel& F) {
    PolarFVarLevel const& ch = _L0.fvar[c];
    int localBase = F.numControl + F.moments.GetNumRows();
    F.polarPole.assign(_P, 0);
    _fvarRingBase.assign(_P, std::vector<int>());
    _fvarCapBase.assign(_P, 0);
    for (int p = 0; p < _P; ++p) {
        if (p >= (int)ch.poleConfig.size() || ch.poleConfig[p] < 0)
            continue;
        F.polarPole[p] = 1;
        RingGrid lev = appendRingRows(p, fvarGrid(c, p, F), F.local, localBase, _fvarRingBase[p]);
        _fvarCapBase[p] = appendCapRows(p, lev, F.local, localBase);
    }
}

// The polar patches of channel c: one array, REGULAR patches with the vertex
// patches' params where the channel's poles are C^2PS's, QUADS (bilinear,
// the param's regular bit cleared) for the linear fan rule's cells.
void PolarPatchTableBuilder::appendFVarPolarPatches(int c, PolarPatchTable::FVarChannel& F) {
    int numPolar = (int)_cells.size();
    if (numPolar == 0)
        return;
    F.arrays.emplace_back(Far::PatchDescriptor(Far::PatchDescriptor::REGULAR),
                          Far::PatchDescriptor(Far::PatchDescriptor::QUADS), numPolar,
                          (int)F.indices.size(), _firstPolarPatch);
    for (int k = 0; k < numPolar; ++k) {
        PolarCell const& cell = _cells[k];
        Osd::PatchParam param = _T->_params[_firstPolarPatch + k];
        if (!F.polarPole[cell.p]) {
            appendLinearFanPoints(c, cell, F);
            param.Set(param.GetFaceId(), param.GetU(), param.GetV(), param.GetDepth(),
                      param.NonQuadRoot(), param.GetBoundary(), param.GetTransition(), false);
            F.params.push_back(param);
            continue;
        }
        F.params.push_back(param);
        int n = _L0.poles[cell.p].GetValence();
        for (int i = 0; i < 16; ++i)
            F.indices.push_back(gridPoint(n, _D, _fvarRingBase[cell.p], _fvarCapBase[cell.p],
                                          cell.m, cell.cp[i][0], cell.cp[i][1]));
    }
}

// The value of channel c at vertex v of face f.
static int faceValue(Far::TopologyLevel const& L, int f, int v, int c) {
    auto fv = L.GetFaceVertices(f);
    auto fval = L.GetFaceFVarValues(f, c);
    for (int k = 0; k < fv.size(); ++k)
        if (fv[k] == v)
            return fval[k];
    FAR_POLAR_CHECK(false, "a face without the vertex");
    return -1;
}

// The linear fan rule's 1-link of level l in one sector as weights on the
// sector's (P, A, B): L_0 = (A, B); L_l[2i] = (P + L_{l-1}[i]) / 2 (spoke and
// edge children); L_l[2i+1] the face child of (P, L_{l-1}[i], L_{l-1}[i+1]):
// Far's linear rule (P + X + Y) / 3 in mode FVAR_LINEAR_ALL, the seam fans'
// (2 P + X + Y) / 4 otherwise (polarStep.cpp's seamFanRows).
static std::vector<std::vector<std::array<double, 3>>> fanLinks(int D, bool linearAll) {
    std::vector<std::vector<std::array<double, 3>>> L(D + 1);
    L[0] = {{0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
    for (int l = 1; l <= D; ++l) {
        std::vector<std::array<double, 3>> const& prev = L[l - 1];
        std::vector<std::array<double, 3>>& cur = L[l];
        cur.resize(2 * (prev.size() - 1) + 1);
        for (size_t i = 0; i < prev.size(); ++i) {
            cur[2 * i] = {0.5 + 0.5 * prev[i][0], 0.5 * prev[i][1], 0.5 * prev[i][2]};
            if (i + 1 == prev.size())
                break;
            double wp = linearAll ? 1.0 / 3.0 : 0.5, wx = linearAll ? 1.0 / 3.0 : 0.25;
            for (int c = 0; c < 3; ++c)
                cur[2 * i + 1][c] = wx * (prev[i][c] + prev[i + 1][c]);
            cur[2 * i + 1][0] += wp;
        }
    }
    return L;
}

// The corners of the face a seam-pole cell lies in, in the linear fan rule's
// limit (bilinear on every face of the ring between the 1- and 2-links of
// level l, those faces refined linearly): inner corners (i, i+1) at radius
// 2^-l, outer at 2^-(l-1), as rows over the channel's values; the fan's
// innermost triangles (the cap's band 0) use the pole value inside.
struct FanFace {
    int l = 0, i = 0;
    bool innerPole = false;
    std::vector<std::pair<int, double>> corner[4];  // inner i, inner i+1, outer i, outer i+1
};

void PolarPatchTableBuilder::fanFace(int c, PolarCell const& cell, FanFace& F) const {
    PoleRings const& R = _rings[cell.p];
    int n = (int)R.link1.size(), h = cell.j >> cell.m, hn = (h + 1) % n;
    F.l = cell.k >= 2 ? cell.m - 1 : cell.m;
    F.innerPole = cell.k == 0;
    double width = std::ldexp(1.0, -F.l), tau0 = std::ldexp((double)cell.j, -cell.m) - h;
    F.i = std::min((int)std::floor(tau0 / width + 1e-9), (1 << F.l) - 1);
    Far::TopologyLevel const& FL = _topo->GetLevel(0);
    for (auto& k : F.corner)
        k.clear();
    if (F.l == 0 && !F.innerPole) {  // the 1-2 quad with its own values
        int q = R.quad12[h];
        F.corner[0] = {{faceValue(FL, q, R.link1[h], c), 1.0}};
        F.corner[1] = {{faceValue(FL, q, R.link1[hn], c), 1.0}};
        F.corner[2] = {{faceValue(FL, q, R.link2[h], c), 1.0}};
        F.corner[3] = {{faceValue(FL, q, R.link2[hn], c), 1.0}};
        return;
    }
    int t = R.fan[h];
    int PAB[3] = {faceValue(FL, t, _L0.poles[cell.p].pole, c), faceValue(FL, t, R.link1[h], c),
                  faceValue(FL, t, R.link1[hn], c)};
    auto row = [&](std::array<double, 3> const& w) {
        std::vector<std::pair<int, double>> out;
        for (int e = 0; e < 3; ++e)
            if (w[e] != 0.0)
                out.push_back({PAB[e], w[e]});
        return out;
    };
    auto const& L = _fanLinks;
    if (F.innerPole) {  // (P, L_D[i], L_D[i+1]) with P inside
        F.corner[0] = F.corner[1] = {{PAB[0], 1.0}};
        F.corner[2] = row(L[F.l][F.i]);
        F.corner[3] = row(L[F.l][F.i + 1]);
        return;
    }
    F.corner[0] = row(L[F.l][F.i]);
    F.corner[1] = row(L[F.l][F.i + 1]);
    // The outer corners: level l-1's 1-link refined linearly.
    auto outer = [&](int x) {
        std::array<double, 3> w = L[F.l - 1][x / 2];
        if (x % 2)
            for (int e = 0; e < 3; ++e)
                w[e] = 0.5 * (w[e] + L[F.l - 1][x / 2 + 1][e]);
        return row(w);
    };
    F.corner[2] = outer(F.i);
    F.corner[3] = outer(F.i + 1);
}

// The 4 corner values of a cell at a seam pole (or in mode FVAR_LINEAR_ALL),
// a QUADS patch: the bilinear function of its face (fanFace) at the cell's
// corners (control points 5, 6, 10, 9 of its REGULAR layout: (s, t) = (0, 0),
// (1, 0), (1, 1), (0, 1)), padded to the array's stride of 16. The limit is
// continuous inside a sector's fan and inside its 1-2 quad, so a corner is
// shared by every cell of the same (sector, side) at the same (r, tau).
void PolarPatchTableBuilder::appendLinearFanPoints(int c, PolarCell const& cell,
                                                   PolarPatchTable::FVarChannel& F) {
    FanFace face;
    fanFace(c, cell, face);
    int n = _L0.poles[cell.p].GetValence(), h = cell.j >> cell.m;
    double delta = std::ldexp(1.0, -cell.m), width = std::ldexp(1.0, -face.l);
    double r0 = face.innerPole ? 0.0 : width;  // the inner corners' radius
    bool fan = !(face.l == 0 && !face.innerPole);
    int localBase = F.numControl + F.moments.GetNumRows();
    int first = -1;
    for (int corner : {5, 6, 10, 9}) {
        int row = cell.cp[corner][0], col = cell.cp[corner][1];
        // (pole, sector, side) and (r, tau - h) in units of 2^-D
        std::array<uint64_t, 2> key = {((uint64_t)cell.p * (uint64_t)n + h) * 2 + fan,
                                       ((uint64_t)row << (_D - cell.m) << 32) +
                                           ((uint64_t)(col - (h << cell.m)) << (_D - cell.m))};
        auto found = _fanPoints.find(key);
        int point;
        if (found != _fanPoints.end()) {
            point = found->second;
        } else {
            double rho = (row * delta - r0) / width;
            double phi = (col * delta - h) / width - face.i;
            double w[4] = {(1 - rho) * (1 - phi), (1 - rho) * phi, rho * (1 - phi), rho * phi};
            std::map<int, double> acc;
            for (int q = 0; q < 4; ++q)
                for (auto const& [value, weight] : face.corner[q])
                    acc[value] += w[q] * weight;
            point = localBase + F.local.GetNumRows();
            _fanPoints[key] = point;
            for (auto const& [value, weight] : acc)
                if (weight != 0.0)
                    F.local.Add(value, weight);
            F.local.EndRow();
        }
        F.indices.push_back(point);
        if (first < 0)
            first = point;
    }
    F.indices.insert(F.indices.end(), 12, first);
}

std::unique_ptr<PolarPatchTable const> PolarPatchTableBuilder::Finish() {
    PolarPatchTable& T = *_T;
    int numPolar = (int)T._params.size() - _firstPolarPatch;
    if (numPolar > 0)
        T._arrays.emplace_back(Far::PatchDescriptor(Far::PatchDescriptor::REGULAR), numPolar,
                               _firstPolarIndex, _firstPolarPatch);
    return std::unique_ptr<PolarPatchTable const>(_T.release());
}

}  // namespace internal
}  // namespace far_polar
