//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Limits of level-L vertices (section 7 of the paper): the pole in closed form
// (eq. 32); elsewhere one more step, then at the child vertex either the bi-3
// rule at a knot-line crossing (regular neighbourhoods, which include the
// 1-link: its child lies on the next 2-link) or Far's Catmull-Clark limit masks.
//
#include "far_polar/polarLimit.h"

#include "far_polar/error.h"
#include "farLevel.h"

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
                for (int k = 0; k < 6; ++k) w[i][k] += x[k];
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
    if (faces.size() != 4 || edges.size() != 4) return false;
    for (int e : edges)
        if (L.GetEdgeSharpness(e) > 0.0f) return false;
    // Face k, rotated to start at c, is (c, a_k, d_k, b_k); around c, a_{k+1} = b_k.
    int a[4], d[4], b[4];
    for (int k = 0; k < 4; ++k) {
        auto fv = L.GetFaceVertices(faces[k]);
        if (fv.size() != 4) return false;
        int i = 0;
        while (fv[i] != c) ++i;
        a[k] = fv[(i + 1) % 4];
        d[k] = fv[(i + 2) % 4];
        b[k] = fv[(i + 3) % 4];
    }
    // Order the faces so that each one's b is the next one's a.
    int order[4] = {0, -1, -1, -1};
    for (int k = 1; k < 4; ++k) {
        for (int f = 0; f < 4; ++f)
            if (a[f] == b[order[k - 1]]) order[k] = f;
        if (order[k] < 0) return false;
    }
    if (b[order[3]] != a[order[0]]) return false;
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

LimitRows CreateLimitRows(PolarRefiner const& refiner, int level) {
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(), "CreateLimitRows: refine first");
    PolarLevel const& cur = refiner.GetLevel(level);
    bool uniform2Link = refiner.GetOptions().uniformFirstStep && level == 0;
    internal::StepResult step = internal::StepLevel(cur, refiner.GetControlMesh().sdcOptions,
                                                    refiner.GetControlMesh().name, uniform2Link);
    Far::TopologyLevel const& L0 = step.refiner->GetLevel(0);
    Far::TopologyLevel const& L1 = step.refiner->GetLevel(1);
    int nv = cur.numVertices, V1 = L1.GetNumVertices();

    // Far's limit masks on the once-refined level (Catmull-Clark topology;
    // only rows whose one-ring the fan split does not touch are used).
    internal::RowRecorder pos(V1, V1), tan1(V1, V1), tan2(V1, V1);
    {
        Far::PrimvarRefinerReal<double> primvar(*step.refiner);
        internal::RowRecorder::SrcArray src;
        auto p = pos.Rows();
        auto t1 = tan1.Rows();
        auto t2 = tan2.Rows();
        primvar.Limit(src, p, t1, t2);
        pos.Finish();
        tan1.Finish();
        tan2.Finish();
    }

    std::vector<int> poleOf(nv, -1);
    for (size_t c = 0; c < cur.poles.size(); ++c) poleOf[cur.poles[c].pole] = (int)c;

    LimitRows out;
    out.kind.resize(nv);
    // Rows over S_{L+1}, six weights each, then composed with the step's operator.
    std::array<SparseRows, 6> rows;
    for (auto& r : rows) r.numColumns = step.next.GetExtendedSize();
    Row6 row;
    for (int v = 0; v < nv; ++v) {
        row.idx.clear();
        row.w.clear();
        int c = L0.GetVertexChildVertex(v);
        int grid[3][3];
        if (poleOf[v] >= 0) {
            // Eq. (32) with the eigencoefficients of level L+1.
            out.kind[v] = LimitKind::Pole;
            int p = poleOf[v];
            std::array<FourierRow, 6> e;
            for (int k = 0; k < 6; ++k) e[k] = PoleJet::EigenRow(k);
            auto jetOf = [&](auto get) {
                return std::array<double, 6>{get(0),
                                             get(1),
                                             get(2),
                                             2.0 * (get(3) + get(4)),
                                             2.0 * get(5),
                                             2.0 * (get(3) - get(4))};
            };
            row.add(step.next.poles[p].pole, jetOf([&](int k) { return e[k].pole; }));
            for (int m = 0; m < kNumMoments; ++m)
                row.add(step.next.GetMomentIndex(p, m),
                        jetOf([&](int k) { return e[k].moment[m]; }));
        } else if (regularGrid(L1, c, grid)) {
            out.kind[v] = LimitKind::Bicubic;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    row.add(grid[i][j], {kB[i] * kB[j], kB1[i] * kB[j], kB[i] * kB1[j],
                                         kB2[i] * kB[j], kB1[i] * kB1[j], kB[i] * kB2[j]});
        } else {
            out.kind[v] = LimitKind::Catmark;
            for (int k = 0; k < pos.Size(c); ++k)
                row.add(pos.Indices(c)[k], {pos.Weights(c)[k], 0, 0, 0, 0, 0});
            for (int k = 0; k < tan1.Size(c); ++k)
                row.add(tan1.Indices(c)[k], {0, tan1.Weights(c)[k], 0, 0, 0, 0});
            for (int k = 0; k < tan2.Size(c); ++k)
                row.add(tan2.Indices(c)[k], {0, 0, tan2.Weights(c)[k], 0, 0, 0});
        }
        for (int k = 0; k < 6; ++k) {
            for (size_t i = 0; i < row.idx.size(); ++i) rows[k].Add(row.idx[i], row.w[i][k]);
            rows[k].EndRow();
        }
    }
    std::array<SparseRows, 6> composed;
    for (int k = 0; k < 6; ++k) composed[k] = Compose(rows[k], step.op, -1.0);  // keep zeros
    out.position = std::move(composed[0]);
    out.du = std::move(composed[1].weights);
    out.dv = std::move(composed[2].weights);
    out.duu = std::move(composed[3].weights);
    out.duv = std::move(composed[4].weights);
    out.dvv = std::move(composed[5].weights);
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
                                     std::vector<double> const& controlPositions) {
    PolarLevel const& L0 = refiner.GetLevel(0);
    FAR_POLAR_CHECK(controlPositions.size() == 3 * (size_t)L0.numVertices,
                    "ComputePoleJets: expected 3 coordinates per control vertex");
    SparseRows const& F = refiner.GetFourierOperator();
    std::vector<double> moments(3 * (size_t)F.GetNumRows());
    F.Apply(controlPositions.data(), moments.data());
    std::vector<PoleJet> jets;
    for (size_t c = 0; c < L0.poles.size(); ++c) {
        PoleJet::Vec3 q00;
        std::array<PoleJet::Vec3, kNumMoments> m;
        for (int i = 0; i < 3; ++i) q00[i] = controlPositions[3 * (size_t)L0.poles[c].pole + i];
        for (int k = 0; k < kNumMoments; ++k)
            for (int i = 0; i < 3; ++i) m[k][i] = moments[3 * (5 * c + k) + i];
        jets.push_back(PoleJet::FromMoments(q00, m));
    }
    return jets;
}

}  // namespace far_polar
