//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The patch table of the C^2PS limit surface: Far's patches outside links 0-2
// of every pole, the C^2PS ring patches of levels 1..D there, and the polar
// end cap (see polarPatchTableFactory.h for the construction).
//
#include "far_polar/polarPatchTableFactory.h"

#include "farLevel.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"
#include "polarRings.h"
#include "polarRows.h"

#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTableFactory.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

namespace far_polar {

namespace Far = OpenSubdiv::Far;

PolarPatchTable::PolarPatchTable() = default;
PolarPatchTable::~PolarPatchTable() = default;

namespace {

std::string str(int i) {
    return std::to_string(i);
}

// Level-0 rows of one pole: links 1, 2, 3 and the faces between them.
struct PoleRings {
    std::vector<int> link1, link2, link3;
    std::vector<int> fan, quad12;  // fan triangle h, quad (q1h, q1h+1, q2h+1, q2h)
};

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

// The rings of one pole. The quads between links 1 and 2 always exist (polar
// detection); *irregular is set to why the 2-link is not regular (every
// 2-link vertex interior, smooth, 4-valent with four quads, the 3-link a loop
// of n distinct vertices joined by quads), empty when it is. Only a regular
// 2-link gets the C^2PS rings of level 1 (they read link 3).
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
    irregular->clear();
    auto why = [&](std::string const& w) {
        *irregular = w;
        R.link3.assign(n, -1);
        return R;
    };
    for (int h = 0; h < n; ++h) {
        int q = R.link2[h];
        if (L.IsVertexBoundary(q) || L.IsVertexNonManifold(q))
            return why("2-link vertex " + str(q) + " is on a boundary");
        auto edges = L.GetVertexEdges(q);
        auto faces = L.GetVertexFaces(q);
        if (edges.size() != 4 || faces.size() != 4)
            return why("2-link vertex " + str(q) + " has valence " + str(edges.size()) +
                       " (4 needed)");
        for (int f : faces)
            if (L.GetFaceVertices(f).size() != 4)
                return why("2-link vertex " + str(q) + " touches a face that is not a quad");
        if (L.GetVertexSharpness(q) > 0.0f)
            return why("2-link vertex " + str(q) + " has a corner tag");
        int prev = R.link2[(h + n - 1) % n], next = R.link2[(h + 1) % n];
        for (int e : edges) {
            if (L.GetEdgeSharpness(e) > 0.0f)
                return why("an edge at 2-link vertex " + str(q) + " has a crease tag");
            int o = otherEnd(L, e, q);
            if (o != R.link1[h] && o != prev && o != next)
                R.link3[h] = o;
        }
        if (R.link3[h] < 0)
            return why("2-link vertex " + str(q) + " has no outward edge");
    }
    std::vector<int> s(R.link3);
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
        return why("the 3-link visits a vertex twice");
    for (int h = 0; h < n; ++h)
        if (findQuad(L, R.link2[h], R.link2[(h + 1) % n], R.link3[(h + 1) % n], R.link3[h]) < 0)
            return why("no quad between links 2 and 3 at column " + str(h));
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
        for (int k = S.offsets[r]; k < S.offsets[r + 1]; ++k) {
            int c = S.indices[k];
            if (mark[c] != gen) {
                mark[c] = gen;
                acc[c] = 0.0;
                cols.push_back(c);
            }
            acc[c] += w * S.weights[k];
        }
    }
    void end(SparseRows& out) {
        for (int c : cols)
            if (acc[c] != 0.0)
                out.Add(c, acc[c]);
        out.EndRow();
    }
};

void appendRows(SparseRows& dst, SparseRows const& src, int first, int count) {
    for (int r = first; r < first + count; ++r) {
        for (int k = src.offsets[r]; k < src.offsets[r + 1]; ++k)
            dst.Add(src.indices[k], src.weights[k]);
        dst.EndRow();
    }
}

// Far's refined and local points over [control | moments] when some pole is
// irregular: Far's rows level by level (each over the level before), with the
// level-1 rows of the C^2PS vertices of every irregular pole -- its new pole,
// 1-link (edge children of the spokes, face children of the fan triangles)
// and 2-link (vertex children of the 1-link, edge children of the rims) --
// replaced by rules (1)-(3) over [control | moments], composed level by level,
// then Far's local (end-cap) points on top. Every refined or end-cap point
// that reads a level-1 C^2PS vertex then sees the C^2PS value; the others are
// Far's Catmull-Clark points, which C^2PS does not change.
SparseRows c2psFarRows(Far::TopologyRefiner const& far, Far::PatchTable const& table,
                       internal::PolarLevel const& L0, std::vector<PoleRings> const& rings,
                       std::vector<uint8_t> const& irregular, int V0, int M, bool uniformFirst) {
    SparseRows out;
    out.numColumns = V0 + M;
    int maxLevel = far.GetMaxLevel();
    // Far refines the 1-2 quads at least once (their corners touch the fan
    // triangles, which Far's adaptive refinement isolates), so their patches
    // are over level-1 points.
    FAR_POLAR_CHECK(maxLevel >= 1, "Far did not refine the 1-2 quads of an irregular pole");
    // Which level-1 vertices follow the C^2PS rules.
    struct PolarRef {
        int pole = -1;
        internal::PolarRowKind kind = internal::PolarRowKind::Pole;
        int j = 0;
    };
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
        auto mark = [&](int child, internal::PolarRowKind kind, int j) {
            if (child < 0)  // not refined (sparse): nothing reads it
                return;
            polar[child].pole = p;
            polar[child].kind = kind;
            polar[child].j = j;
        };
        mark(FL.GetVertexChildVertex(cfg.pole), internal::PolarRowKind::Pole, 0);
        for (int h = 0; h < n; ++h) {
            int a = cfg.link1[h], b = cfg.link1[(h + 1) % n];
            mark(FL.GetEdgeChildVertex(FL.FindEdge(cfg.pole, a)), internal::PolarRowKind::Link1,
                 2 * h);
            mark(FL.GetFaceChildVertex(cfg.fanFaces[h]), internal::PolarRowKind::Link1, 2 * h + 1);
            mark(FL.GetVertexChildVertex(a), internal::PolarRowKind::Link2, 2 * h);
            mark(FL.GetEdgeChildVertex(FL.FindEdge(a, b)), internal::PolarRowKind::Link2,
                 2 * h + 1);
        }
    }
    Far::PrimvarRefinerReal<double> primvar(far);
    SparseRows prev;  // the previous level over [control | moments]
    for (int level = 1; level <= maxLevel; ++level) {
        int numParent = far.GetLevel(level - 1).GetNumVertices();
        int numChild = far.GetLevel(level).GetNumVertices();
        internal::RowRecorder rec(numChild, numParent, 16 * (size_t)numChild);
        internal::RowRecorder::SrcArray src;
        auto dst = rec.Rows();
        primvar.Interpolate(level, src, dst);
        rec.Finish();
        SparseRows cur;
        cur.numColumns = level == 1 ? V0 + M : numParent;
        RowBuilder rb(cur.numColumns);
        for (int r = 0; r < numChild; ++r) {
            if (level == 1 && polar[r].pole >= 0) {
                PolarRef const& pr = polar[r];
                rb.begin();
                internal::AddPolarRow([&rb](int c, double w) { rb.add(c, w); }, L0.poles[pr.pole],
                                      V0 + 5 * pr.pole, pr.kind, pr.j, uniformFirst);
                rb.end(cur);
                continue;
            }
            FAR_POLAR_CHECK(rec.Has(r), "Far refined a vertex without a row");
            for (int k = 0; k < rec.Size(r); ++k)
                cur.Add(rec.Indices(r)[k], rec.Weights(r)[k]);
            cur.EndRow();
        }
        if (level > 1)
            cur = Compose(cur, prev);
        appendRows(out, cur, 0, cur.GetNumRows());
        prev = std::move(cur);
    }
    // Local points: indices into all levels of the refiner, level 0 first.
    Far::StencilTableReal<double> const* local = table.GetLocalPointStencilTable<double>();
    if (local && local->GetNumStencils() > 0) {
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
    return out;
}

Osd::PatchParam makeParam(int ptex, int u, int v, int depth, bool nonquad) {
    Osd::PatchParam p;
    p.Set(ptex, (short)u, (short)v, (unsigned short)depth, nonquad, 0, 0, true);
    p.sharpness = 0.0f;
    return p;
}

}  // namespace

std::unique_ptr<PolarPatchTable const> PolarPatchTableFactory::Create(PolarRefiner const& refiner,
                                                                      Options options) {
    ControlMesh const& mesh = refiner.GetControlMesh();
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    int D = options.polarDepth;
    if (D < 1 || D > 16)
        throw Error(mesh.name, 0, "polar patches: polar depth " + str(D) + " is outside 1..16");
    if (options.isolationLevel < 0 || options.isolationLevel > 10)
        throw Error(
            mesh.name, 0,
            "polar patches: isolation level " + str(options.isolationLevel) + " is outside 0..10");
    for (PolarConfig const& c : L0.poles) {
        int64_t cells = int64_t(c.GetValence()) << D;
        if (cells > (int64_t(1) << 24))
            throw Error(mesh.name, 0,
                        "polar patches: pole " + str(c.pole) + " at depth " + str(D) + " needs " +
                            std::to_string(cells) + " columns (above 2^24)");
    }
    std::unique_ptr<PolarPatchTable> T(new PolarPatchTable());
    int V0 = L0.numVertices;
    int P = (int)L0.poles.size();
    int M = 5 * P;
    T->_numControl = V0;
    T->_depth = D;
    T->_moments = refiner.GetFourierOperator();

    auto far = internal::CreateFarRefiner(L0, mesh.sdcOptions, mesh.name);
    // (Taken again after RefineAdaptive: refining may move the refiner's levels.)
    Far::TopologyLevel const* FL = &far->GetLevel(0);
    std::vector<PoleRings> rings;
    std::vector<uint8_t> polarFace(L0.GetNumFaces(), 0);
    // Irregular poles (a 2-link that is not regular): their 1-2 quads go to
    // Far's patches over the C^2PS level-1 points, their rings start at level 2.
    std::vector<uint8_t> irregular(P, 0);
    bool anyIrregular = false;
    for (int p = 0; p < P; ++p) {
        PolarConfig const& c = L0.poles[p];
        std::string why;
        rings.push_back(extractRings(*FL, c, mesh.name, &why));
        irregular[p] = !why.empty();
        anyIrregular |= irregular[p] != 0;
        if (irregular[p] && options.isolationLevel < 1)
            throw Error(mesh.name, 0,
                        "polar patches: pole " + str(c.pole) + " (valence " + str(c.GetValence()) +
                            "): " + why +
                            "; its 1-2 quads need Far's patches at isolation level 1 or more "
                            "(isolation level 0 given)");
        for (int f : rings.back().fan)
            polarFace[f] = 1;
        if (!irregular[p])
            for (int f : rings.back().quad12)
                polarFace[f] = 1;
    }
    Far::PtexIndices ptex(*far);
    T->_numPtexFaces = ptex.GetNumFaces();

    // --- Far's part: adaptive refinement and patches on the other faces.
    std::vector<int> selected;
    for (int f = 0; f < L0.GetNumFaces(); ++f)
        if (!polarFace[f])
            selected.push_back(f);
    Far::PatchTableFactory::Options po(options.isolationLevel);
    po.SetEndCapType(options.endCap == Options::EndCap::GregoryBasis
                         ? Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS
                         : Far::PatchTableFactory::Options::ENDCAP_BSPLINE_BASIS);
    po.SetPatchPrecision<double>();
    po.generateVaryingTables = false;
    int farPoints = 0;
    SparseRows farRows;
    farRows.numColumns = V0;
    if (!selected.empty()) {
        Far::ConstIndexArray sel(selected.data(), (int)selected.size());
        far->RefineAdaptive(po.GetRefineAdaptiveOptions(), sel);
        T->_far.reset(Far::PatchTableFactory::Create(*far, po, sel));
        if (!anyIrregular) {
            Far::StencilTableFactoryReal<double>::Options so;
            so.generateControlVerts = false;
            so.generateIntermediateLevels = true;
            so.generateOffsets = true;
            std::unique_ptr<Far::StencilTableReal<double> const> st;
            if (far->GetMaxLevel() > 0)
                st.reset(Far::StencilTableFactoryReal<double>::Create(*far, so));
            Far::StencilTableReal<double> const* local =
                T->_far->GetLocalPointStencilTable<double>();
            if (local && local->GetNumStencils() > 0) {
                if (st) {
                    st.reset(Far::StencilTableFactoryReal<double>::AppendLocalPointStencilTable(
                        *far, st.get(), local));
                } else {
                    st.reset(new Far::StencilTableReal<double>(*local));
                }
            }
            if (st) {
                farPoints = st->GetNumStencils();
                for (int r = 0; r < farPoints; ++r) {
                    auto s = st->GetStencil(r);
                    for (int k = 0; k < s.GetSize(); ++k)
                        farRows.Add(s.GetVertexIndices()[k], s.GetWeights()[k]);
                    farRows.EndRow();
                }
            }
        } else {
            farRows = c2psFarRows(*far, *T->_far, L0, rings, irregular, V0, M,
                                  refiner.GetOptions().uniformFirstStep);
            farPoints = farRows.GetNumRows();
        }
        // Far's arrays, its patches and indices (remapped into our point space).
        Far::PatchTable const& FT = *T->_far;
        auto const& cvs = FT.GetPatchControlVerticesTable();
        for (int idx : cvs)
            T->_indices.push_back(idx < V0 ? idx : idx + M);
        int base = 0, ibase = 0;
        for (int a = 0; a < FT.GetNumPatchArrays(); ++a) {
            int np = FT.GetNumPatches(a);
            Far::PatchDescriptor desc = FT.GetPatchArrayDescriptor(a);
            T->_arrays.emplace_back(desc, np, ibase, base);
            for (int i = 0; i < np; ++i) {
                Far::PatchParam fp = FT.GetPatchParam(a, i);
                Osd::PatchParam op;
                op.field0 = fp.field0;
                op.field1 = fp.field1;
                op.sharpness = 0.0f;
                T->_params.push_back(op);
                T->_kind.push_back(PolarPatchKind::Far);
                T->_level.push_back(-1);
            }
            base += np;
            ibase += np * desc.GetNumControlVertices();
        }
        T->_numFarArrays = FT.GetNumPatchArrays();
        T->_numFarPatches = base;
    }
    T->_numFarLocal = farPoints;
    FL = &far->GetLevel(0);

    // --- The local point rows: Far's, then the rings and caps of every pole.
    SparseRows& local = T->_local;
    local.numColumns = V0 + M;
    {
        // Sizes known up front (growing the arrays by doubling copies them and
        // faults twice the pages): ring rows 5 n 2^m per level, cap rows 2 n 2^D,
        // about 11 weights each; 4 n 2^D cells of 16 indices.
        size_t points = farRows.GetNumRows(), weights = farRows.GetNumWeights(), cells = 0;
        for (PolarConfig const& c : L0.poles) {
            size_t n = c.GetValence();
            points += 5 * (n << (D + 1)) + 2 * (n << D);
            cells += 2 * (n << (D + 1)) + 2 * (n << D);
        }
        weights += 12 * (points - farRows.GetNumRows());
        local.offsets.reserve(points + 1);
        local.indices.reserve(weights);
        local.weights.reserve(weights);
        T->_indices.reserve(T->_indices.size() + 16 * cells);
        T->_params.reserve(T->_params.size() + cells);
        T->_kind.reserve(T->_kind.size() + cells);
        T->_level.reserve(T->_level.size() + cells);
    }
    appendRows(local, farRows, 0, farRows.GetNumRows());
    int localBase = V0 + M;  // point index of local row 0

    T->_regions.assign(T->_numPtexFaces, PolarPatchTable::PtexRegion());
    std::vector<std::vector<int>> ringBase(P);  // per pole per level: point index of row 1
    std::vector<int> capBase(P);
    RowBuilder rb(V0 + M);
    bool uniformFirst = refiner.GetOptions().uniformFirstStep;
    for (int p = 0; p < P; ++p) {
        PolarConfig const& cfg = L0.poles[p];
        PoleRings const& R = rings[p];
        int n = cfg.GetValence();
        // Level 0 grid over [control | moments].
        SparseRows lev;
        lev.numColumns = V0 + M;
        lev.Add(cfg.pole, 1.0);
        lev.EndRow();
        for (int k = 0; k < kNumMoments; ++k) {
            lev.Add(V0 + 5 * p + k, 1.0);
            lev.EndRow();
        }
        // An irregular pole has no link 3: rows 1..3 of level 1 read rows
        // 1..2 only, and rows 4..5 of level 1 (which read it) are dropped.
        for (auto const* link : {&R.link1, &R.link2, &R.link3})
            for (int h = 0; h < n; ++h) {
                if ((*link)[h] >= 0)
                    lev.Add((*link)[h], 1.0);
                lev.EndRow();
            }
        ringBase[p].assign(D + 1, -1);
        int N = n;
        for (int m = 0; m < D; ++m) {
            SparseRows op;
            op.numColumns = lev.GetNumRows();
            size_t opRows = 6 + (size_t)internal::kRingRowsOut * 2 * N;
            op.offsets.reserve(opRows + 1);
            op.indices.reserve(10 * opRows);
            op.weights.reserve(10 * opRows);
            internal::EmitRingStep(N, uniformFirst && m == 0, op);
            lev = Compose(op, lev);
            N *= 2;
            if (irregular[p] && m == 0) {
                // Level 1 of an irregular pole: only the end cap of D = 1 reads
                // it (rows 1..3); the 1-2 quads are Far's.
                if (D == 1) {
                    ringBase[p][1] = localBase + local.GetNumRows();
                    appendRows(local, lev, 6, 3 * N);
                }
                continue;
            }
            ringBase[p][m + 1] = localBase + local.GetNumRows();
            appendRows(local, lev, 6, internal::kRingRowsOut * N);
        }
        // The end cap's rows 0 and -1 at level D (N = n 2^D).
        std::array<FourierRow, 3> jet = {PoleJet::DerivativeRow(0), PoleJet::DerivativeRow(1),
                                         PoleJet::DerivativeRow(2)};
        auto addJet = [&](FourierRow const& fr, double w) {
            rb.addRow(lev, 0, w * fr.pole);
            for (int k = 0; k < kNumMoments; ++k)
                rb.addRow(lev, 1 + k, w * fr.moment[k]);
        };
        capBase[p] = localBase + local.GetNumRows();
        for (int row = -1; row <= 0; ++row)
            for (int j = 0; j < N; ++j) {
                double c = std::cos(2.0 * M_PI * j / N);
                double s = std::sin(2.0 * M_PI * j / N);
                rb.begin();
                int q1 = internal::RingIndex(N, 1, j);
                if (row == -1) {  // q_1j - 2 T_j
                    rb.addRow(lev, q1, 1.0);
                    addJet(jet[1], -2.0 * c);
                    addJet(jet[2], -2.0 * s);
                } else {  // (6 p0 - 2 q_1j + 2 T_j) / 4
                    addJet(jet[0], 1.5);
                    rb.addRow(lev, q1, -0.5);
                    addJet(jet[1], 0.5 * c);
                    addJet(jet[2], 0.5 * s);
                }
                rb.end(local);
            }

        // Ptex regions of this pole.
        PolarPatchTable::PolePatches pp;
        pp.valence = n;
        pp.farQuads = irregular[p] != 0;
        pp.firstLevel = irregular[p] && D > 1 ? 2 : 1;
        pp.cornerPtex.resize(n);
        pp.quadPtex.resize(n);
        pp.linkPtex.resize(2 * n);
        for (int h = 0; h < n; ++h) {
            int hn = (h + 1) % n;
            // the 1-2 quad: corners to (r, tau)
            int qf = R.quad12[h];
            auto fv = FL->GetFaceVertices(qf);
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
            int qp = ptex.GetFaceId(qf);
            pp.quadPtex[h] = qp;
            auto& RQ = T->_regions[qp];
            RQ.kind = irregular[p] ? 3 : 1;
            RQ.pole = p;
            RQ.sector = h;
            for (int i = 0; i < 2; ++i) {
                RQ.O[i] = c0[i];
                RQ.A[i] = c1[i] - c0[i];
                RQ.B[i] = c3[i] - c0[i];
            }
            // the fan triangle's three ptex faces
            int tf = R.fan[h];
            auto tv = FL->GetFaceVertices(tf);
            int first = ptex.GetFaceId(tf);
            for (int c = 0; c < 3; ++c) {
                auto& RG = T->_regions[first + c];
                RG.pole = p;
                RG.sector = h;
                if (tv[c] == cfg.pole) {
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
        T->_poles.push_back(std::move(pp));
    }

    // --- The polar patches: one REGULAR array after Far's.
    int firstPolarPatch = (int)T->_params.size();
    int firstPolarIndex = (int)T->_indices.size();
    for (int p = 0; p < P; ++p) {
        PolarPatchTable::PolePatches& pp = T->_poles[p];
        int n = pp.valence;
        pp.firstPatch.assign(D + 1, -1);
        pp.firstBand.assign(D + 1, 2);
        pp.firstBand[D] = 0;
        auto point = [&](int m, int k, int j) {
            int N = n << m;
            int jj = ((j % N) + N) % N;
            if (k >= 1) {
                FAR_POLAR_CHECK(k <= 5, "ring row out of range");
                return ringBase[p][m] + (k - 1) * N + jj;
            }
            FAR_POLAR_CHECK(m == D && k >= -1, "cap row out of range");
            return capBase[p] + (k + 1) * N + jj;
        };
        for (int m = pp.firstLevel; m <= D; ++m) {
            int N = n << m;
            pp.firstPatch[m] = (int)T->_params.size();
            double delta = std::ldexp(1.0, -m);
            // Level 1 of an irregular pole (D = 1): the end cap only, radii [0, 1].
            int lastBand = m == 1 && irregular[p] ? 1 : 3;
            for (int k = pp.firstBand[m]; k <= lastBand; ++k)
                for (int j = 0; j < N; ++j) {
                    int h = j >> m;
                    double r0 = k * delta, t0 = j * delta;
                    int region;
                    if (r0 >= 1.0)
                        region = pp.quadPtex[h];
                    else if (r0 >= 0.5)
                        region = pp.linkPtex[2 * h + ((t0 - h) < 0.5 ? 0 : 1)];
                    else
                        region = pp.cornerPtex[h];
                    PolarPatchTable::PtexRegion const& RG = T->_regions[region];
                    int cp[16];
                    if (RG.kind == 2) {
                        for (int i = 0; i < 4; ++i)
                            for (int l = 0; l < 4; ++l)
                                cp[4 * i + l] = point(m, k - 1 + l, j - 1 + i);
                        T->_params.push_back(makeParam(region, 0, 0, 0, false));
                    } else {
                        double sR = std::fabs(RG.A[0]) + std::fabs(RG.A[1]);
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
                        double scale = std::ldexp(1.0, m);
                        int row0 = (int)std::lround(X0[0] * scale);
                        int col0 = (int)std::lround(X0[1] * scale);
                        int Ar = (int)std::lround(RG.A[0] / sR),
                            At = (int)std::lround(RG.A[1] / sR);
                        int Br = (int)std::lround(RG.B[0] / sR),
                            Bt = (int)std::lround(RG.B[1] / sR);
                        for (int i = 0; i < 4; ++i)
                            for (int l = 0; l < 4; ++l)
                                cp[4 * i + l] = point(m, row0 + (l - 1) * Ar + (i - 1) * Br,
                                                      col0 + (l - 1) * At + (i - 1) * Bt);
                        bool nonquad = sR < 0.75;
                        T->_params.push_back(makeParam(region, u0, v0, m, nonquad));
                    }
                    T->_indices.insert(T->_indices.end(), cp, cp + 16);
                    T->_kind.push_back(m == D && k < 2 ? PolarPatchKind::Cap
                                                       : PolarPatchKind::Ring);
                    T->_level.push_back(m);
                }
        }
    }
    int numPolar = (int)T->_params.size() - firstPolarPatch;
    if (numPolar > 0)
        T->_arrays.emplace_back(Far::PatchDescriptor(Far::PatchDescriptor::REGULAR), numPolar,
                                firstPolarIndex, firstPolarPatch);
    return std::unique_ptr<PolarPatchTable const>(T.release());
}

}  // namespace far_polar
