//
// Tests of the stencil tables (far_polar/polarStencilTableFactory.h): real Far
// tables evaluated by Osd::CpuEvaluator and Far's UpdateValues; per-level,
// composed and flattened tables agree with each other and with the double
// operators; weights are affine; cost per refined vertex is flat in valence.
//
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/polarLimit.h"
#include "far_polar/primvarRefiner.h"

#include "farReference.h"
#include "shapeCatalog.h"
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

// Evaluates a chain's stages in one Osd vertex buffer at their offsets;
// returns the level-L vertices.
std::vector<double> EvalChainOsd(PolarStencilChain const& chain,
                                 std::vector<double> const& control) {
    std::unique_ptr<Osd::CpuVertexBuffer> buf(Osd::CpuVertexBuffer::Create(3, chain.bufferSize));
    std::vector<float> ctrl(control.begin(), control.end());
    buf->UpdateData(ctrl.data(), 0, chain.numControlVertices);
    for (auto const& s : chain.stages)
        Osd::CpuEvaluator::EvalStencils(buf.get(), Osd::BufferDescriptor(3 * s.srcOffset, 3, 3),
                                        buf.get(), Osd::BufferDescriptor(3 * s.dstOffset, 3, 3),
                                        s.table.get());
    float const* p = buf->BindCpuBuffer() + 3 * chain.outputOffset;
    return std::vector<double>(p, p + 3 * chain.numOutputVertices);
}

PolarStencilTableFactory::Options ChainOptions(StencilLayout layout) {
    PolarStencilTableFactory::Options o;
    o.layout = layout;
    return o;
}

// Evaluates the per-level chain in one Osd vertex buffer (PolarBufferLayout).
std::vector<double> EvalPerLevelOsd(PolarRefiner const& r, std::vector<double> const& control) {
    PolarStencilChain chain =
        PolarStencilTableFactory::Create(r, ChainOptions(StencilLayout::PerLevel));
    PolarBufferLayout layout(r);
    EXPECT_EQ(chain.bufferSize, layout.totalSize);
    EXPECT_EQ(chain.outputOffset, layout.levelOffset.back());
    return EvalChainOsd(chain, control);
}

// Evaluates Fourier + composed tables (or the flattened table) through Osd.
std::vector<double> EvalComposedOsd(PolarRefiner const& r, std::vector<double> const& control,
                                    bool flatten) {
    int v0 = r.GetLevelData(0).numVertices, s0 = r.GetLevelData(0).GetExtendedSize();
    PolarStencilChain chain = PolarStencilTableFactory::Create(
        r, ChainOptions(flatten ? StencilLayout::Flattened : StencilLayout::Composed));
    EXPECT_EQ(chain.stages.back().table->GetNumControlVertices(), flatten ? v0 : s0);
    return EvalChainOsd(chain, control);
}

ControlMesh WavyCapForTables() {
    return PolarCap(12, 4,
                    [](double r, double t) { return 0.1 * r * r + 0.05 * r * std::sin(2 * t); });
}

}  // namespace

TEST(PolarStencilTables, PerLevelAndComposedAgreeThroughOsd) {
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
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
}

TEST(PolarStencilTables, DoubleTablesAgreeToRoundoff) {
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
        PolarRefiner r(m);
        r.RefineUniform(3);
        std::vector<double> ref = RefinePositions(r, m.positions, 3);
        using F = PolarStencilTableFactoryReal<double>;
        // per level, through Far's own UpdateValues
        F::Options perLevel;
        perLevel.layout = StencilLayout::PerLevel;
        F::Chain chain = F::Create(r, perLevel);
        ASSERT_EQ(chain.stages.size(), 4u);  // Fourier, then three levels
        std::vector<double> cur = m.positions;
        std::vector<double> moments = ApplyTable(*chain.stages[0].table, m.positions);
        cur.insert(cur.end(), moments.begin(), moments.end());
        for (size_t k = 1; k < chain.stages.size(); ++k)
            cur = ApplyTable(*chain.stages[k].table, cur);
        cur.resize(ref.size());
        EXPECT_LE(MaxAbsDiff(cur, ref), 1e-12);
        std::vector<double> s0 = m.positions;
        s0.insert(s0.end(), moments.begin(), moments.end());
        F::Options composed, flattened;
        composed.layout = StencilLayout::Composed;
        flattened.layout = StencilLayout::Flattened;
        EXPECT_LE(MaxAbsDiff(ApplyTable(*F::Create(r, composed).stages.back().table, s0), ref),
                  1e-12);
        EXPECT_LE(
            MaxAbsDiff(ApplyTable(*F::Create(r, flattened).stages.back().table, m.positions), ref),
            1e-12);
        // the whole chains, evaluated by the chain itself
        for (StencilLayout layout :
             {StencilLayout::Composed, StencilLayout::Flattened, StencilLayout::PerLevel}) {
            F::Options o;
            o.layout = layout;
            EXPECT_LE(MaxAbsDiff(F::Create(r, o).EvaluateOutput(m.positions), ref), 1e-12)
                << "layout " << int(layout);
        }
    }
}

TEST(PolarStencilTables, FloatAndDoubleAgreeToFloatPrecision) {
    ControlMesh m = WavyCapForTables();
    PolarRefiner r(m);
    r.RefineUniform(4);
    PolarStencilTableFactory::Options flat;
    flat.layout = StencilLayout::Flattened;
    PolarStencilTableFactoryReal<double>::Options flatDouble;
    flatDouble.layout = StencilLayout::Flattened;
    auto dChain = PolarStencilTableFactoryReal<double>::Create(r, flatDouble);
    auto fChain = PolarStencilTableFactory::Create(r, flat);
    auto const* d = dChain.stages.at(0).table.get();
    auto const* f = fChain.stages.at(0).table.get();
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
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
        PolarRefiner r(m);
        r.RefineUniform(3);
        for (int l = 0; l < 3; ++l) {
            SparseRows const& op = r.GetLevelOperator(l);
            internal::PolarLevel const& L = r.GetLevelData(l);
            for (int row = 0; row < op.GetNumRows(); ++row) {
                double sum = 0.0;
                for (int k = op.offsets[row]; k < op.offsets[row + 1]; ++k) {
                    int col = op.indices[k];
                    double affine = col < L.numVertices
                                        ? 1.0
                                        : ((col - L.numVertices) % 5 == kMean ? 1.0 : 0.0);
                    sum += affine * op.weights[k];
                }
                bool momentRow = row >= r.GetLevelData(l + 1).numVertices;
                bool meanRow = momentRow && (row - r.GetLevelData(l + 1).numVertices) % 5 == kMean;
                EXPECT_NEAR(sum, momentRow && !meanRow ? 0.0 : 1.0, 1e-12)
                    << "level " << l << " row " << row;
            }
        }
        PolarStencilTableFactoryReal<double>::Options flat;
        flat.layout = StencilLayout::Flattened;
        auto chain = PolarStencilTableFactoryReal<double>::Create(r, flat);
        auto const* t = chain.stages.at(0).table.get();
        for (int s = 0; s < t->GetNumStencils(); ++s) {
            auto st = t->GetStencil(s);
            double sum = 0.0;
            for (int k = 0; k < st.GetSize(); ++k)
                sum += st.GetWeights()[k];
            EXPECT_NEAR(sum, 1.0, 1e-12) << "stencil " << s;
        }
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
            PolarConfig const& c = r.GetLevelData(l + 1).poles[0];
            for (int v : c.link1)
                *maxPolarRow = std::max(*maxPolarRow, op.GetRowSize(v));
            for (int v : c.link2)
                *maxPolarRow = std::max(*maxPolarRow, op.GetRowSize(v));
        }
        return double(weights) / r.GetLevelData(level).numVertices;
    };
    int maxRow8 = 0, maxRow2048 = 0;
    double w8 = weightsPerVertex(8, 257, 3, &maxRow8);
    double w2048 = weightsPerVertex(2048, 2, 3, &maxRow2048);
    EXPECT_LE(maxRow8, 12);
    EXPECT_LE(maxRow2048, 12);
    EXPECT_LT(w2048, 1.5 * w8) << "weights per vertex: valence 8 " << w8 << ", 2048 " << w2048;
}

TEST(PoleLimitStencils, MatchTheClosedFormJets) {
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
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
}

TEST(PoleLimitStencils, VertexLimitRowsBecomeAFarLimitTable) {
    // More rows than source columns (every level-1 vertex over S_1): the Far
    // limit table must hold exactly the rows given.
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
        PolarRefiner r(m);
        r.RefineUniform(1);
        LimitRows rows = CreateLimitRows(r, 1);
        using F = PolarStencilTableFactoryReal<double>;
        F::Options o;
        o.layout = StencilLayout::PerLevel;  // the limit table reads S_1 itself
        o.limitStencils = true;
        o.limitSecondDerivatives = true;
        F::Chain chain = F::Create(r, o);
        ASSERT_TRUE(chain.limit);
        auto const* table = chain.limit.get();
        EXPECT_EQ(chain.limitSrcOffset, chain.outputOffset);
        ASSERT_GT(table->GetNumStencils(), table->GetNumControlVertices() / 2);
        ASSERT_EQ(table->GetNumStencils(), r.GetLevelData(1).numVertices);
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
            PoleJet::Vec3 a{du[v].p[0], du[v].p[1], du[v].p[2]},
                b{dv[v].p[0], dv[v].p[1], dv[v].p[2]};
            PoleJet::Vec3 n{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                            a[0] * b[1] - a[1] * b[0]};
            double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(n[c] / len, lim.normal[3 * v + c], 1e-9) << v;
        }
    }
}
