//
// Tests of the stencil tables (far_polar/polarStencilTableFactory.h): real Far
// tables evaluated by Osd::CpuEvaluator and Far's UpdateValues; per-level,
// composed and flattened tables agree with each other and with the double
// operators; weights are affine; cost per refined vertex is flat in valence.
//
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/polarLimit.h"

#include "farReference.h"
#include "testUtils.h"

#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

using namespace far_polar;
using namespace far_polar::test;
namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;

namespace {

using Table = PolarStencilTableFactory::Table;
static_assert(std::is_same<Table, Far::StencilTable>::value, "float tables are Far::StencilTable");
static_assert(
    std::is_same<PolarStencilTableFactoryReal<double>::Table, Far::StencilTableReal<double>>::value,
    "double tables are Far::StencilTableReal<double>");

double Extent(std::vector<double> const& p) {
    double lo = INFINITY, hi = -INFINITY;
    for (double x : p)
        lo = std::min(lo, x), hi = std::max(hi, x);
    return hi - lo;
}

// Evaluates the per-level chain in one Osd vertex buffer (PolarBufferLayout).
std::vector<double> EvalPerLevelOsd(PolarRefiner const& r, std::vector<double> const& control) {
    PolarBufferLayout layout(r);
    std::unique_ptr<Osd::CpuVertexBuffer> buf(Osd::CpuVertexBuffer::Create(3, layout.totalSize));
    std::vector<float> ctrl(control.begin(), control.end());
    buf->UpdateData(ctrl.data(), 0, r.GetLevel(0).numVertices);
    auto fourier = PolarStencilTableFactory::CreateFourierTable(r);
    auto levels = PolarStencilTableFactory::CreateLevelTables(r);
    if (fourier->GetNumStencils() > 0)
        Osd::CpuEvaluator::EvalStencils(buf.get(), Osd::BufferDescriptor(0, 3, 3), buf.get(),
                                        Osd::BufferDescriptor(3 * layout.numVertices[0], 3, 3),
                                        fourier.get());
    for (size_t m = 0; m < levels.size(); ++m)
        Osd::CpuEvaluator::EvalStencils(
            buf.get(), Osd::BufferDescriptor(3 * layout.levelOffset[m], 3, 3), buf.get(),
            Osd::BufferDescriptor(3 * layout.levelOffset[m + 1], 3, 3), levels[m].get());
    float const* p = buf->BindCpuBuffer() + 3 * layout.levelOffset.back();
    return std::vector<double>(p, p + 3 * layout.numVertices.back());
}

// Evaluates Fourier + composed tables through Osd.
std::vector<double> EvalComposedOsd(PolarRefiner const& r, std::vector<double> const& control,
                                    bool flatten) {
    int v0 = r.GetLevel(0).numVertices, s0 = r.GetLevel(0).GetExtendedSize();
    PolarStencilTableFactory::Options o;
    o.flattenMoments = flatten;
    auto composed = PolarStencilTableFactory::CreateComposedTable(r, -1, o);
    EXPECT_EQ(composed->GetNumControlVertices(), flatten ? v0 : s0);
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(3, s0));
    std::vector<float> ctrl(control.begin(), control.end());
    src->UpdateData(ctrl.data(), 0, v0);
    auto fourier = PolarStencilTableFactory::CreateFourierTable(r);
    if (!flatten && fourier->GetNumStencils() > 0)
        Osd::CpuEvaluator::EvalStencils(src.get(), Osd::BufferDescriptor(0, 3, 3), src.get(),
                                        Osd::BufferDescriptor(3 * v0, 3, 3), fourier.get());
    int nv = composed->GetNumStencils();
    std::unique_ptr<Osd::CpuVertexBuffer> dst(Osd::CpuVertexBuffer::Create(3, nv));
    Osd::CpuEvaluator::EvalStencils(src.get(), Osd::BufferDescriptor(0, 3, 3), dst.get(),
                                    Osd::BufferDescriptor(0, 3, 3), composed.get());
    float const* p = dst->BindCpuBuffer();
    return std::vector<double>(p, p + 3 * nv);
}

ControlMesh WavyCapForTables() {
    return PolarCap(12, 4,
                    [](double r, double t) { return 0.1 * r * r + 0.05 * r * std::sin(2 * t); });
}

}  // namespace

TEST(PolarStencilTables, PerLevelAndComposedAgreeThroughOsd) {
    ControlMesh m = LoadShape("catmark_bishop.obj");
    PolarRefiner r(m);
    r.RefineUniform(3);
    std::vector<double> ref = RefinePositions(r, m.positions, 3);
    double tol = 2e-6 * Extent(m.positions);  // float evaluation
    std::vector<double> perLevel = EvalPerLevelOsd(r, m.positions);
    std::vector<double> composed = EvalComposedOsd(r, m.positions, false);
    std::vector<double> flat = EvalComposedOsd(r, m.positions, true);
    EXPECT_LE(MaxAbsDiff(perLevel, ref), tol);
    EXPECT_LE(MaxAbsDiff(composed, ref), tol);
    EXPECT_LE(MaxAbsDiff(flat, ref), tol);
    EXPECT_LE(MaxAbsDiff(perLevel, composed), tol);
}

TEST(PolarStencilTables, DoubleTablesAgreeToRoundoff) {
    ControlMesh m = LoadShape("catmark_bishop.obj");
    PolarRefiner r(m);
    r.RefineUniform(3);
    std::vector<double> ref = RefinePositions(r, m.positions, 3);
    using F = PolarStencilTableFactoryReal<double>;
    // per level, through Far's own UpdateValues
    std::vector<double> cur = m.positions;
    std::vector<double> moments = ApplyTable(*F::CreateFourierTable(r), m.positions);
    cur.insert(cur.end(), moments.begin(), moments.end());
    for (auto const& t : F::CreateLevelTables(r))
        cur = ApplyTable(*t, cur);
    cur.resize(ref.size());
    EXPECT_LE(MaxAbsDiff(cur, ref), 1e-12);
    std::vector<double> s0 = m.positions;
    s0.insert(s0.end(), moments.begin(), moments.end());
    EXPECT_LE(MaxAbsDiff(ApplyTable(*F::CreateComposedTable(r), s0), ref), 1e-12);
    F::Options flat;
    flat.flattenMoments = true;
    EXPECT_LE(MaxAbsDiff(ApplyTable(*F::CreateComposedTable(r, 3, flat), m.positions), ref), 1e-12);
}

TEST(PolarStencilTables, FloatAndDoubleAgreeToFloatPrecision) {
    ControlMesh m = WavyCapForTables();
    PolarRefiner r(m);
    r.RefineUniform(4);
    PolarStencilTableFactoryReal<double>::Options flat;
    flat.flattenMoments = true;
    auto d = PolarStencilTableFactoryReal<double>::CreateComposedTable(r, 4, flat);
    auto f = PolarStencilTableFactory::CreateComposedTable(r, 4, flat);
    ASSERT_EQ(d->GetWeights().size(), f->GetWeights().size());
    for (size_t i = 0; i < d->GetWeights().size(); ++i)
        EXPECT_NEAR(f->GetWeights()[i], d->GetWeights()[i],
                    1e-7 * std::max(1.0, std::fabs(d->GetWeights()[i])));
    EXPECT_EQ(f->GetControlIndices(), d->GetControlIndices());
    std::vector<double> viaFloat = EvalComposedOsd(r, m.positions, true);
    EXPECT_LE(MaxAbsDiff(viaFloat, RefinePositions(r, m.positions, 4)), 1e-5 * Extent(m.positions));
}

TEST(PolarStencilTables, EveryStencilIsAnAffineCombination) {
    // Vertex rows of every table sum to 1 once each moment column counts with
    // its own affine weight (mean 1, the trigonometric moments 0); the
    // flattened composed table's rows sum to 1 outright.
    ControlMesh m = LoadShape("catmark_bishop.obj");
    PolarRefiner r(m);
    r.RefineUniform(3);
    for (int l = 0; l < 3; ++l) {
        SparseRows const& op = r.GetLevelOperator(l);
        PolarLevel const& L = r.GetLevel(l);
        for (int row = 0; row < op.GetNumRows(); ++row) {
            double sum = 0.0;
            for (int k = op.offsets[row]; k < op.offsets[row + 1]; ++k) {
                int col = op.indices[k];
                double affine =
                    col < L.numVertices ? 1.0 : ((col - L.numVertices) % 5 == kMean ? 1.0 : 0.0);
                sum += affine * op.weights[k];
            }
            bool momentRow = row >= r.GetLevel(l + 1).numVertices;
            bool meanRow = momentRow && (row - r.GetLevel(l + 1).numVertices) % 5 == kMean;
            EXPECT_NEAR(sum, momentRow && !meanRow ? 0.0 : 1.0, 1e-12)
                << "level " << l << " row " << row;
        }
    }
    PolarStencilTableFactoryReal<double>::Options flat;
    flat.flattenMoments = true;
    auto t = PolarStencilTableFactoryReal<double>::CreateComposedTable(r, 3, flat);
    for (int s = 0; s < t->GetNumStencils(); ++s) {
        auto st = t->GetStencil(s);
        double sum = 0.0;
        for (int k = 0; k < st.GetSize(); ++k)
            sum += st.GetWeights()[k];
        EXPECT_NEAR(sum, 1.0, 1e-12) << "stencil " << s;
    }
}

TEST(PolarStencilTables, PerLevelCostIsFlatInValence) {
    // Weights per refined vertex of the per-level tables, at valence 8 and
    // 2048 on caps of the same number of control faces: the Fourier rows keep
    // every polar row at a handful of weights.
    auto weightsPerVertex = [](int n, int rings, int level, int* maxPolarRow) {
        PolarRefiner r(FlatCap(n, rings));
        r.RefineUniform(level);
        size_t weights = 0;
        *maxPolarRow = 0;
        for (int l = 0; l < level; ++l) {
            SparseRows const& op = r.GetLevelOperator(l);
            weights += op.GetNumWeights();
            PolarConfig const& c = r.GetLevel(l + 1).poles[0];
            for (int v : c.link1)
                *maxPolarRow = std::max(*maxPolarRow, op.GetRowSize(v));
            for (int v : c.link2)
                *maxPolarRow = std::max(*maxPolarRow, op.GetRowSize(v));
        }
        return double(weights) / r.GetLevel(level).numVertices;
    };
    int maxRow8 = 0, maxRow2048 = 0;
    double w8 = weightsPerVertex(8, 257, 3, &maxRow8);
    double w2048 = weightsPerVertex(2048, 2, 3, &maxRow2048);
    EXPECT_LE(maxRow8, 12);
    EXPECT_LE(maxRow2048, 12);
    EXPECT_LT(w2048, 1.5 * w8) << "weights per vertex: valence 8 " << w8 << ", 2048 " << w2048;
}

TEST(PoleLimitStencils, MatchTheClosedFormJets) {
    ControlMesh m = LoadShape("catmark_bishop.obj");
    PolarRefiner r(m);
    auto table = PolarStencilTableFactoryReal<double>::CreatePoleLimitTable(r);
    ASSERT_EQ(table->GetNumStencils(), r.GetNumPoles());
    EXPECT_EQ(table->GetNumControlVertices(), m.numVertices);
    std::vector<Point3> src(m.numVertices);
    for (int v = 0; v < m.numVertices; ++v)
        for (int c = 0; c < 3; ++c)
            src[v].p[c] = m.positions[3 * v + c];
    int np = r.GetNumPoles();
    std::vector<Point3> pos(np), du(np), dv(np), duu(np), duv(np), dvv(np);
    table->UpdateValues(src, pos);
    table->UpdateDerivs(src, du, dv);
    table->Update2ndDerivs(src, duu, duv, dvv);
    std::vector<PoleJet> jets = ComputePoleJets(r, m.positions);
    for (int p = 0; p < np; ++p)
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(pos[p].p[c], jets[p].limit[c], 1e-12);
            EXPECT_NEAR(du[p].p[c], jets[p].du[c], 1e-12);
            EXPECT_NEAR(dv[p].p[c], jets[p].dv[c], 1e-12);
            EXPECT_NEAR(duu[p].p[c], jets[p].duu[c], 1e-12);
            EXPECT_NEAR(duv[p].p[c], jets[p].duv[c], 1e-12);
            EXPECT_NEAR(dvv[p].p[c], jets[p].dvv[c], 1e-12);
        }
}

TEST(PoleLimitStencils, VertexLimitRowsBecomeAFarLimitTable) {
    // More rows than source columns (every level-1 vertex over S_1): the Far
    // limit table must hold exactly the rows given.
    ControlMesh m = LoadShape("catmark_bishop.obj");
    PolarRefiner r(m);
    r.RefineUniform(1);
    LimitRows rows = CreateLimitRows(r, 1);
    auto table = PolarStencilTableFactoryReal<double>::FromLimitRows(
        rows.position, rows.du, rows.dv, rows.duu, rows.duv, rows.dvv);
    ASSERT_GT(table->GetNumStencils(), table->GetNumControlVertices() / 2);
    ASSERT_EQ(table->GetNumStencils(), r.GetLevel(1).numVertices);
    std::vector<double> ext = RefineExtended(r, m.positions, 1);
    std::vector<Point3> src(ext.size() / 3), pos(table->GetNumStencils()), du(pos.size()),
        dv(pos.size());
    for (size_t i = 0; i < src.size(); ++i)
        for (int c = 0; c < 3; ++c)
            src[i].p[c] = ext[3 * i + c];
    table->UpdateValues(src, pos);
    table->UpdateDerivs(src, du, dv);
    VertexLimits lim = EvaluateLimits(rows, ext);
    for (size_t v = 0; v < pos.size(); ++v) {
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(pos[v].p[c], lim.position[3 * v + c], 1e-12) << v;
        PoleJet::Vec3 a{du[v].p[0], du[v].p[1], du[v].p[2]}, b{dv[v].p[0], dv[v].p[1], dv[v].p[2]};
        PoleJet::Vec3 n{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                        a[0] * b[1] - a[1] * b[0]};
        double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(n[c] / len, lim.normal[3 * v + c], 1e-9) << v;
    }
}
