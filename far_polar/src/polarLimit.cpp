//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Limits of level-L vertices (section 7 of the paper): the pole in closed form
// (eq. 32); elsewhere one more step, then at the child vertex either the bi-3
// rule at a knot-line crossing (regular neighbourhoods, which include the
// 1-link: its child lies on the next 2-link) or Far's Catmull-Clark limit masks.
//
#include "far_polar/polarLimit.h"

#include "farLevel.h"
#include "far_polar/error.h"
#include "polarRows.h"
#include "polarStep.h"

#include <array>
#include <cmath>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

// Uniform cubic B-spline at a knot: value, first and second derivative weights
// of the control points at offsets -1, 0, 1.
constexpr double kB[3] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};
constexpr double kB1[3] = {-0.5, 0.0, 0.5};
constexpr double kB2[3] = {1.0, -2.0, 1.0};

// The six weight arrays of one row being built over a common sparsity.
struct Row6 {
    std::vector<int> idx;
    std::vector<std::array<double, 6>> w;
    void add(int c, std::array<double, 6> const& x) {
        for (size_t i = 0; i < idx.size(); ++i)
            if (idx[i] == c) {
                for (int k = 0; k < 6; ++k)
                    w[i][k] += x[k];
                return;
            }
        idx.push_back(c);
        w.push_back(x);
    }
};

// Returns the 3x3 grid around c (P[i+1][j+1] for offsets i, j in {-1,0,1}) when
// c is an interior, smooth, 4-valent vertex with four quads; else false.
bool regularGrid(Far::TopologyLevel const& L, int c, int grid[3][3]) {
    if (L.IsVertexBoundary(c) || L.IsVertexNonManifold(c) || L.GetVertexSharpness(c) > 0.0f)
        return false;
    auto faces = L.GetVertexFaces(c);
    auto edges = L.GetVertexEdges(c);
    if (faces.size() != 4 || edges.size() != 4)
        return false;
    for (int e : edges)
        if (L.GetEdgeSharpness(e) > 0.0f)
            return false;
    // Face k, rotated to start at c, is (c, a_k, d_k, b_k); around c, a_{k+1} = b_k.
    int a[4], d[4], b[4];
    for (int k = 0; k < 4; ++k) {
        auto fv = L.GetFaceVertices(faces[k]);
        if (fv.size() != 4)
            return false;
        int i = 0;
        while (fv[i] != c)
            ++i;
        a[k] = fv[(i + 1) % 4];
        d[k] = fv[(i + 2) % 4];
        b[k] = fv[(i + 3) % 4];
    }
    // Order the faces so that each one's b is the next one's a.
    int order[4] = {0, -1, -1, -1};
    for (int k = 1; k < 4; ++k) {
        for (int f = 0; f < 4; ++f)
            if (a[f] == b[order[k - 1]])
                order[k] = f;
        if (order[k] < 0)
            return false;
    }
    if (b[order[3]] != a[order[0]])
        return false;
    int e[4], dd[4];
    for (int k = 0; k < 4; ++k) {
        e[k] = a[order[k]];
        dd[k] = d[order[k]];
    }
    // u along e0, v along e1 (counter-clockwise next): u x v is the outward normal.
    grid[1][1] = c;
    grid[2][1] = e[0];
    grid[1][2] = e[1];
    grid[0][1] = e[2];
    grid[1][0] = e[3];
    grid[2][2] = dd[0];
    grid[0][2] = dd[1];
    grid[0][0] = dd[2];
    grid[2][0] = dd[3];
    return true;
}

}  // namespace

namespace {

// Records only the rows of PrimvarRefiner::Limit that are asked for (Limit
// writes every vertex of the level; rows never refer to other rows).
class SelectedRows {
public:
    using Src = internal::RowRecorder::Src;  // source vertex i, as for Interpolate
    using SrcArray = internal::RowRecorder::SrcArray;
    struct Row {
        SelectedRows* rec;
        int row;
        void Clear() { rec->_current = rec->_wanted[row] ? row : -1; }
        void AddWithWeight(Src const& s, double w) {
            if (rec->_current == row)
                rec->_rows[row].push_back({s.index, w});
        }
    };
    struct RowArray {
        SelectedRows* rec;
        Row operator[](int i) { return Row{rec, i}; }
    };
    explicit SelectedRows(std::vector<uint8_t> const& wanted)
        : _wanted(wanted), _rows(wanted.size()) {}
    RowArray Rows() { return RowArray{this}; }
    std::vector<std::pair<int, double>> const& Get(int r) const { return _rows[r]; }

private:
    std::vector<uint8_t> const& _wanted;
    std::vector<std::vector<std::pair<int, double>>> _rows;
    int _current = -1;
};

// Far's Catmull-Clark limit masks (position, two tangents) of the vertices
// flagged in \p wanted, as rows over the level's extended space. Taken at the
// level itself when its faces around those vertices are quads (every level
// after the first); on the control mesh, whose faces may be any polygon, at
// the child vertices one Far step later, composed with that step. \p far is
// the (unrefined) Far refiner of the level.
void catmarkLimitRows(PolarRefiner const& refiner, int level, Far::TopologyRefiner const& far,
                      std::vector<uint8_t> const& wanted, std::vector<Row6>& out) {
    internal::PolarLevel const& cur = refiner.GetLevelData(level);
    ControlMesh const& mesh = refiner.GetControlMesh();
    bool anyWanted = false;
    for (uint8_t w : wanted)
        anyWanted |= w != 0;
    if (!anyWanted)
        return;
    if (level > 0) {
        SelectedRows pos(wanted), t1(wanted), t2(wanted);
        auto p = pos.Rows();
        auto a = t1.Rows();
        auto b = t2.Rows();
        Far::PrimvarRefinerReal<double>(far).Limit(SelectedRows::SrcArray{}, p, a, b);
        for (int v = 0; v < cur.numVertices; ++v) {
            if (!wanted[v])
                continue;
            for (auto const& e : pos.Get(v))
                out[v].add(e.first, {e.second, 0, 0, 0, 0, 0});
            for (auto const& e : t1.Get(v))
                out[v].add(e.first, {0, e.second, 0, 0, 0, 0});
            for (auto const& e : t2.Get(v))
                out[v].add(e.first, {0, 0, e.second, 0, 0, 0});
        }
        return;
    }
    // The first step again, with Far's full topology in the refined level
    // (PrimvarRefiner::Limit needs it; the refiner's own step skips it).
    internal::StepOptions so;
    so.uniform2Link = refiner.GetOptions().uniformFirstStep;
    so.fullTopology = true;
    internal::StepResult step = internal::StepLevel(cur, mesh.sdcOptions, mesh.name, so);
    Far::TopologyRefiner const* stepped = step.refiner.get();
    SparseRows const* op = &step.op;
    Far::TopologyLevel const& L0 = stepped->GetLevel(0);
    std::vector<uint8_t> childWanted(stepped->GetLevel(1).GetNumVertices(), 0);
    for (int v = 0; v < cur.numVertices; ++v)
        if (wanted[v])
            childWanted[L0.GetVertexChildVertex(v)] = 1;
    SelectedRows pos(childWanted), t1(childWanted), t2(childWanted);
    auto p = pos.Rows();
    auto a = t1.Rows();
    auto b = t2.Rows();
    Far::PrimvarRefinerReal<double>(*stepped).Limit(SelectedRows::SrcArray{}, p, a, b);
    for (int v = 0; v < cur.numVertices; ++v) {
        if (!wanted[v])
            continue;
        int c = L0.GetVertexChildVertex(v);
        int which = 0;
        for (SelectedRows const* rec : {&pos, &t1, &t2}) {
            for (auto const& e : rec->Get(c))
                for (int k = op->offsets[e.first]; k < op->offsets[e.first + 1]; ++k) {
                    std::array<double, 6> w{};
                    w[which] = e.second * op->weights[k];
                    out[v].add(op->indices[k], w);
                }
            ++which;
        }
    }
}

}  // namespace

namespace {

// Derivatives are taken in the parameter of level L+1: a level-L bi-3
// evaluation scales by 1/2 per derivative order.
constexpr double kS1 = 0.5, kS2 = 0.25;

// Eq. (32) from the level-L eigencoefficients of configuration p; p_k of
// level L+1 are p_k / 2 (k = 1, 2) and p_k / 4 (k = 3, 4, 5) (Lemma 5).
void poleRow(internal::PolarLevel const& cur, int p, Row6& row) {
    const double scale[6] = {1, kS1, kS1, kS2, kS2, kS2};
    std::array<FourierRow, 6> jet;
    for (int d = 0; d < 6; ++d)
        jet[d] = PoleJet::DerivativeRow(d);
    auto weights = [&](int m) {  // m < 0: the pole, else moment m
        std::array<double, 6> w;
        for (int d = 0; d < 6; ++d)
            w[d] = scale[d] * (m < 0 ? jet[d].pole : jet[d].moment[m]);
        return w;
    };
    row.add(cur.poles[p].pole, weights(-1));
    for (int m = 0; m < kNumMoments; ++m)
        row.add(cur.GetMomentIndex(p, m), weights(m));
}

// Section 7: subdivide once, then the bi-3 rule at the knot-line crossing of
// the refined 2-link point j = 2h of configuration c. Its 3x3 grid is
// (radially) the refined 1-, 2- and 3-link at j-1, j, j+1; u runs outwards, v
// along the links in the fan's winding.
void oneLinkRow(internal::PolarLevel const& cur, int c, int h, bool uniform2Link, Row6& row) {
    PolarConfig const& cfg = cur.poles[c];
    int N = 2 * cfg.GetValence(), j = 2 * h;
    int base = cur.GetMomentIndex(c, 0);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
            std::array<double, 6> w = {kB[i] * kB[k],  kB1[i] * kB[k],  kB[i] * kB1[k],
                                       kB2[i] * kB[k], kB1[i] * kB1[k], kB[i] * kB2[k]};
            int jj = (j + k - 1 + N) % N;
            auto add = [&](int col, double x) {
                std::array<double, 6> y;
                for (int q = 0; q < 6; ++q)
                    y[q] = w[q] * x;
                row.add(col, y);
            };
            if (i == 0)
                internal::AddPolarRow(add, cfg, base, internal::PolarRowKind::Link1, jj,
                                      uniform2Link);
            else if (i == 1)
                internal::AddPolarRow(add, cfg, base, internal::PolarRowKind::Link2, jj,
                                      uniform2Link);
            else
                internal::AddThreeLinkRow(add, cfg, jj);
        }
}

// Interior, smooth, 4-valent with four quads: one step refines its 3x3 grid by
// the uniform rules into a grid of regular patches, and the knot evaluation is
// the same on both grids.
void regularRow(int const grid[3][3], Row6& row) {
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            row.add(grid[i][k],
                    {kB[i] * kB[k], kS1 * kB1[i] * kB[k], kS1 * kB[i] * kB1[k],
                     kS2 * kB2[i] * kB[k], kS2 * kB1[i] * kB1[k], kS2 * kB[i] * kB2[k]});
}

// The six weight arrays over one sparsity, as LimitRows holds them.
void emitRows(std::vector<Row6> const& rows, int numColumns, LimitRows& out) {
    for (auto* a : {&out.du, &out.dv, &out.duu, &out.duv, &out.dvv})
        a->clear();
    out.position.numColumns = numColumns;
    for (Row6 const& row : rows) {
        for (size_t i = 0; i < row.idx.size(); ++i) {
            auto const& w = row.w[i];
            out.position.Add(row.idx[i], w[0]);
            out.du.push_back(w[1]);
            out.dv.push_back(w[2]);
            out.duu.push_back(w[3]);
            out.duv.push_back(w[4]);
            out.dvv.push_back(w[5]);
        }
        out.position.EndRow();
    }
}

}  // namespace

LimitRows CreateLimitRows(PolarRefiner const& refiner, int level) {
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(), "CreateLimitRows: refine first");
    internal::PolarLevel const& cur = refiner.GetLevelData(level);
    ControlMesh const& mesh = refiner.GetControlMesh();
    int nv = cur.numVertices;
    bool uniform2Link = refiner.GetOptions().uniformFirstStep && level == 0;

    // Role of each vertex in a configuration.
    std::vector<int> poleOf(nv, -1), linkConfig(nv, -1), linkIndex(nv, -1);
    for (size_t c = 0; c < cur.poles.size(); ++c) {
        PolarConfig const& cfg = cur.poles[c];
        poleOf[cfg.pole] = (int)c;
        for (int h = 0; h < cfg.GetValence(); ++h) {
            linkConfig[cfg.link1[h]] = (int)c;
            linkIndex[cfg.link1[h]] = h;
        }
    }

    // Far's topology of the level: at level 0 the refiner's own.
    std::unique_ptr<Far::TopologyRefiner> built;
    if (level > 0)
        built = internal::CreateFarRefiner(cur, mesh.sdcOptions, mesh.name);
    Far::TopologyRefiner const& far =
        level > 0 ? *built : internal::RefinerAccess::BaseRefiner(refiner);
    Far::TopologyLevel const& L = far.GetLevel(0);

    LimitRows out;
    out.kind.resize(nv);
    std::vector<Row6> rows(nv);
    std::vector<uint8_t> catmark(nv, 0);
    for (int v = 0; v < nv; ++v) {
        int grid[3][3];
        if (poleOf[v] >= 0) {
            out.kind[v] = LimitKind::Pole;
            poleRow(cur, poleOf[v], rows[v]);
        } else if (linkConfig[v] >= 0) {
            out.kind[v] = LimitKind::Bicubic;
            oneLinkRow(cur, linkConfig[v], linkIndex[v], uniform2Link, rows[v]);
        } else if (regularGrid(L, v, grid)) {
            out.kind[v] = LimitKind::Bicubic;
            regularRow(grid, rows[v]);
        } else {
            out.kind[v] = LimitKind::Catmark;
            catmark[v] = 1;
        }
    }
    catmarkLimitRows(refiner, level, far, catmark, rows);
    built.reset();
    emitRows(rows, cur.GetExtendedSize(), out);
    return out;
}

VertexLimits EvaluateLimits(LimitRows const& rows, std::vector<double> const& extended) {
    SparseRows const& P = rows.position;
    FAR_POLAR_CHECK(extended.size() == 3 * (size_t)P.numColumns,
                    "EvaluateLimits: expected the level's extended values");
    int nv = P.GetNumRows();
    VertexLimits out;
    out.position.assign(3 * (size_t)nv, 0.0);
    out.normal.assign(3 * (size_t)nv, 0.0);
    out.gaussian.assign(nv, 0.0);
    out.mean.assign(nv, 0.0);
    out.kind = rows.kind;
    using Vec3 = std::array<double, 3>;
    for (int v = 0; v < nv; ++v) {
        Vec3 x{}, du{}, dv{}, duu{}, duv{}, dvv{};
        for (int k = P.offsets[v]; k < P.offsets[v + 1]; ++k) {
            double const* s = &extended[3 * (size_t)P.indices[k]];
            for (int c = 0; c < 3; ++c) {
                x[c] += P.weights[k] * s[c];
                du[c] += rows.du[k] * s[c];
                dv[c] += rows.dv[k] * s[c];
                duu[c] += rows.duu[k] * s[c];
                duv[c] += rows.duv[k] * s[c];
                dvv[c] += rows.dvv[k] * s[c];
            }
        }
        Vec3 n{};
        double K = 0.0, H = 0.0;
        CurvatureFromDerivatives(du, dv, duu, duv, dvv, &K, &H, &n);
        for (int c = 0; c < 3; ++c) {
            out.position[3 * v + c] = x[c];
            out.normal[3 * v + c] = n[c];
        }
        if (rows.kind[v] != LimitKind::Catmark) {
            out.gaussian[v] = K;
            out.mean[v] = H;
        }
    }
    return out;
}

std::vector<PoleJet> ComputePoleJets(PolarRefiner const& refiner,
                                     std::vector<double> const& control) {
    // With a pole preparation, the original control points through its operator first.
    std::vector<double> prepared;
    if (refiner.GetPreparation())
        prepared = PrepareControlPoints(refiner, control, 3);
    std::vector<double> const& controlPositions = refiner.GetPreparation() ? prepared : control;
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    FAR_POLAR_CHECK(controlPositions.size() == 3 * (size_t)L0.numVertices,
                    "ComputePoleJets: expected 3 coordinates per control vertex");
    SparseRows const& F = refiner.GetFourierOperator();
    std::vector<double> moments(3 * (size_t)F.GetNumRows());
    F.Apply(controlPositions.data(), moments.data());
    std::vector<PoleJet> jets;
    for (size_t c = 0; c < L0.poles.size(); ++c) {
        PoleJet::Vec3 q00;
        std::array<PoleJet::Vec3, kNumMoments> m;
        for (int i = 0; i < 3; ++i)
            q00[i] = controlPositions[3 * (size_t)L0.poles[c].pole + i];
        for (int k = 0; k < kNumMoments; ++k)
            for (int i = 0; i < 3; ++i)
                m[k][i] = moments[3 * (5 * c + k) + i];
        jets.push_back(PoleJet::FromMoments(q00, m));
    }
    return jets;
}

}  // namespace far_polar
