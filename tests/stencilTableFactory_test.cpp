//
// far_polar tests -- StencilTableFactoryReal: Far's StencilTableFactory
// options and layouts on a PolarRefiner. Without poles the tables are Far's
// own (every option combination Far handles, every interpolation mode); with
// poles they refine as RefinePositions / RefineFaceVarying / RefineVarying
// and the last-level table is PolarStencilTableFactory's Flattened chain.
//
#include "far_polar/stencilTableFactory.h"

#include "farReference.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <opensubdiv/far/stencilTableFactory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace far_polar {
namespace test {
namespace {

namespace Far = OpenSubdiv::Far;

template <class A, class B>
void expectSameTable(A const& ours, B const& far, double tol, std::string const& what,
                     int farFirst = 0, bool ordered = false) {
    ASSERT_EQ(ours.GetNumControlVertices(), far.GetNumControlVertices()) << what;
    ASSERT_EQ(ours.GetNumStencils(), far.GetNumStencils() - farFirst) << what;
    ASSERT_EQ((int)ours.GetOffsets().size(), ours.GetNumStencils()) << what;
    int bad = 0;
    for (int s = 0; s < ours.GetNumStencils() && bad < 5; ++s) {
        int fs = s + farFirst;
        if (ours.GetSizes()[s] != far.GetSizes()[fs]) {
            ADD_FAILURE() << what << ": stencil " << s << " size " << ours.GetSizes()[s]
                          << " vs Far's " << far.GetSizes()[fs];
            ++bad;
            continue;
        }
        // Entries in index order: Far's order within a stencil follows its
        // own topology traversal (e.g. a crease vertex's edges), ours the
        // level rebuilt from faces; the sums are the same.
        auto entries = [ordered](auto const& t, int st) {
            std::vector<std::pair<int, double>> e;
            int o = t.GetOffsets()[st];
            for (int k = 0; k < t.GetSizes()[st]; ++k)
                e.emplace_back(t.GetControlIndices()[o + k], (double)t.GetWeights()[o + k]);
            if (!ordered)
                std::sort(e.begin(), e.end());
            return e;
        };
        auto a = entries(ours, s), b = entries(far, fs);
        for (size_t k = 0; k < a.size(); ++k) {
            if (a[k].first != b[k].first || std::fabs(a[k].second - b[k].second) > tol) {
                ADD_FAILURE() << what << ": stencil " << s << " entry " << k << " (" << a[k].first
                              << ", " << a[k].second << ") vs Far's (" << b[k].first << ", "
                              << b[k].second << ")";
                ++bad;
                break;
            }
        }
    }
}

template <typename REAL>
void compareWithFar(ControlMesh const& m, int refined, double tol, bool ordered) {
    using Ours = StencilTableFactoryReal<REAL>;
    using FarF = Far::StencilTableFactoryReal<REAL>;
    PolarRefiner::Options po;
    po.varying = true;
    PolarRefiner r(m, po);
    ASSERT_EQ(r.GetNumPoles(), 0) << m.name;
    r.RefineUniform(refined);
    auto far = FarRefiner(m, refined, /*withFVar=*/true);
    ASSERT_TRUE(far);
    std::vector<int> modes{FarF::INTERPOLATE_VERTEX, FarF::INTERPOLATE_VARYING};
    if (!m.fvarChannels.empty())
        modes.push_back(FarF::INTERPOLATE_FACE_VARYING);
    for (int mode : modes)
        for (int maxLevel : {0, 1, refined, 10})
            for (int gi = 0; gi < 2; ++gi)
                for (int fa = 0; fa < 2; ++fa)
                    for (int gc = 0; gc < 2; ++gc) {
                        if (!gi && !fa && gc)
                            continue;  // Far 3.5 overruns its arrays here
                        typename FarF::Options o;
                        o.interpolationMode = mode;
                        o.maxLevel = maxLevel;
                        o.generateIntermediateLevels = gi;
                        o.factorizeIntermediateLevels = fa;
                        o.generateControlVerts = gc;
                        o.generateOffsets = true;
                        std::unique_ptr<typename Ours::Table const> ours(Ours::Create(r, o));
                        std::unique_ptr<Far::StencilTableReal<REAL> const> theirs(
                            FarF::Create(*far, o));
                        std::string what = m.name + " mode " + std::to_string(mode) + " maxLevel " +
                                           std::to_string(maxLevel) + " gi" + std::to_string(gi) +
                                           " fa" + std::to_string(fa) + " gc" + std::to_string(gc);
                        int L = std::min(maxLevel, refined);
                        // Far 3.5 without intermediate levels nor factorizing
                        // returns every level (from the control stencils):
                        // its last-level stencils are ours.
                        int skip = 0;
                        if (!gi && !fa && L > 0)
                            skip = theirs->GetNumStencils() - ours->GetNumStencils();
                        expectSameTable(*ours, *theirs, tol, what, skip, ordered);
                    }
}

// Entry order within a stencil is Far's too, except at creases from level 2
// on (there Far orders a crease vertex's entries by its own edge traversal):
// creased shapes are compared as (index, weight) sets.
TEST(StencilTableFactory, WithoutPolesEveryOptionGivesFarsTableInFloat) {
    compareWithFar<float>(LoadShape("catmark_fvar_bound0.obj"), 3, 1e-6, /*ordered=*/true);
    for (char const* name : {"catmark_cube_creases0.obj", "catmark_chaikin1.obj"})
        compareWithFar<float>(LoadShape(name), 3, 1e-6, /*ordered=*/false);
}

TEST(StencilTableFactory, WithoutPolesEveryOptionGivesFarsTableInDouble) {
    compareWithFar<double>(LoadShape("catmark_fvar_bound1.obj"), 3, 1e-14, /*ordered=*/true);
    compareWithFar<double>(LoadShape("catmark_cube_creases0.obj"), 3, 1e-14, /*ordered=*/false);
}

/// Level-by-level values of a table with intermediate levels (factorized:
/// every stencil over the control points; not: over the previous level).
std::vector<std::vector<double>> levelsOf(Far::StencilTableReal<double> const& t,
                                          PolarRefiner const& r, std::vector<double> const& c,
                                          bool factorized, int width) {
    std::vector<std::vector<double>> out;
    std::vector<double> prev = c;
    int first = 0;
    for (int l = 1; l <= r.GetMaxLevel(); ++l) {
        int n = width == 2 ? r.GetLevel(l).GetNumFVarValues(0) : r.GetLevel(l).GetNumVertices();
        std::vector<double> cur((size_t)width * n, 0.0);
        std::vector<double> const& src = factorized ? c : prev;
        for (int s = 0; s < n; ++s) {
            int o = t.GetOffsets()[first + s];
            for (int k = 0; k < t.GetSizes()[first + s]; ++k)
                for (int d = 0; d < width; ++d)
                    cur[width * s + d] +=
                        t.GetWeights()[o + k] * src[width * t.GetControlIndices()[o + k] + d];
        }
        first += n;
        out.push_back(cur);
        prev = cur;
    }
    EXPECT_EQ(first, t.GetNumStencils());
    return out;
}

TEST(StencilTableFactory, WithPolesTablesRefineAsRefinePositionsAtEveryLevel) {
    using F = StencilTableFactoryReal<double>;
    PolarRefiner::Options po;
    po.varying = true;
    for (char const* name : {"globe.obj", "catmark_pole64.obj"}) {
        PolarRefiner r(ReadObj(DataPath(name)), po);
        ASSERT_GT(r.GetNumPoles(), 0);
        r.RefineUniform(3);
        std::vector<double> const& c = r.GetControlMesh().positions;
        double s = 1.0;
        for (double x : c)
            s = std::max(s, std::fabs(x));
        for (int fa = 0; fa < 2; ++fa)
            for (int mode : {F::INTERPOLATE_VERTEX, F::INTERPOLATE_VARYING}) {
                F::Options o;
                o.factorizeIntermediateLevels = fa;
                o.interpolationMode = mode;
                std::unique_ptr<F::Table const> t(F::Create(r, o));
                auto lv = levelsOf(*t, r, c, fa, 3);
                for (int l = 1; l <= 3; ++l) {
                    std::vector<double> want = mode == F::INTERPOLATE_VERTEX
                                                   ? RefinePositions(r, c, l)
                                                   : RefineVarying(r, c, 3, l);
                    EXPECT_LE(MaxAbsDiff(lv[l - 1], want), 1e-12 * s)
                        << name << " fa" << fa << " mode " << mode << " level " << l;
                }
            }
    }
}

TEST(StencilTableFactory, WithPolesFaceVaryingTablesRefineAsRefineFaceVarying) {
    using F = StencilTableFactoryReal<double>;
    for (ControlMesh const& m : {UvDome(6, 5, 0.03), UvSphere(8, 6)}) {
        PolarRefiner r(m);
        r.RefineUniform(3);
        for (int fa = 0; fa < 2; ++fa) {
            F::Options o;
            o.interpolationMode = F::INTERPOLATE_FACE_VARYING;
            o.factorizeIntermediateLevels = fa;
            std::unique_ptr<F::Table const> t(F::Create(r, o));
            EXPECT_EQ(t->GetNumControlVertices(), m.fvarChannels[0].numValues);
            auto lv = levelsOf(*t, r, m.fvarChannels[0].values, fa, 2);
            for (int l = 1; l <= 3; ++l)
                EXPECT_LE(MaxAbsDiff(lv[l - 1], RefineFaceVarying(r, 0, l)), 1e-12)
                    << m.name << " fa" << fa << " level " << l;
        }
    }
}

TEST(StencilTableFactory, LastLevelOnlyWithControlVertsIsTheFlattenedChainAfterIdentities) {
    PolarRefiner r(ReadObj(DataPath("globe.obj")));
    r.RefineUniform(3);
    PolarStencilTableFactoryReal<double>::Options co;
    co.layout = StencilLayout::Flattened;
    auto chain = PolarStencilTableFactoryReal<double>::Create(r, co);
    ASSERT_EQ(chain.stages.size(), 1u);
    using F = StencilTableFactoryReal<double>;
    F::Options o;
    o.generateIntermediateLevels = false;
    std::unique_ptr<F::Table const> t(F::Create(r, o));
    expectSameTable(*t, *chain.stages[0].table, 0.0, "flattened", 0, /*ordered=*/true);
    o.generateControlVerts = true;
    o.maxLevel = 2;
    std::unique_ptr<F::Table const> g(F::Create(r, o));
    int nc = r.GetLevel(0).GetNumVertices();
    ASSERT_EQ(g->GetNumStencils(), nc + r.GetLevel(2).GetNumVertices());
    for (int v = 0; v < nc; ++v) {
        ASSERT_EQ(g->GetSizes()[v], 1);
        EXPECT_EQ(g->GetControlIndices()[g->GetOffsets()[v]], v);
        EXPECT_EQ(g->GetWeights()[g->GetOffsets()[v]], 1.0);
    }
    std::vector<double> c = r.GetControlMesh().positions, out(3 * (size_t)g->GetNumStencils());
    for (int s = 0; s < g->GetNumStencils(); ++s)
        for (int k = 0; k < g->GetSizes()[s]; ++k)
            for (int d = 0; d < 3; ++d)
                out[3 * s + d] += g->GetWeights()[g->GetOffsets()[s] + k] *
                                  c[3 * g->GetControlIndices()[g->GetOffsets()[s] + k] + d];
    std::vector<double> level2(out.begin() + 3 * nc, out.end());
    EXPECT_LE(MaxAbsDiff(level2, RefinePositions(r, c, 2)), 1e-12 * 10);
}

TEST(StencilTableFactory, LastLevelOverThePreviousLevelWhenNotFactorized) {
    PolarRefiner r(ReadObj(DataPath("globe.obj")));
    r.RefineUniform(2);
    using F = StencilTableFactoryReal<double>;
    F::Options o;
    o.generateIntermediateLevels = false;
    o.factorizeIntermediateLevels = false;
    std::unique_ptr<F::Table const> t(F::Create(r, o));
    ASSERT_EQ(t->GetNumStencils(), r.GetLevel(2).GetNumVertices());
    std::vector<double> l1 = RefinePositions(r, r.GetControlMesh().positions, 1);
    std::vector<double> out(3 * (size_t)t->GetNumStencils());
    for (int s = 0; s < t->GetNumStencils(); ++s)
        for (int k = 0; k < t->GetSizes()[s]; ++k)
            for (int d = 0; d < 3; ++d)
                out[3 * s + d] += t->GetWeights()[t->GetOffsets()[s] + k] *
                                  l1[3 * t->GetControlIndices()[t->GetOffsets()[s] + k] + d];
    EXPECT_LE(MaxAbsDiff(out, RefinePositions(r, r.GetControlMesh().positions, 2)), 1e-11);
}

TEST(StencilTableFactory, MaxLevelZeroAndErrorsAsFar) {
    PolarRefiner r(ReadObj(DataPath("globe.obj")));
    r.RefineUniform(1);
    StencilTableFactory::Options o;
    o.maxLevel = 0;
    std::unique_ptr<Far::StencilTable const> t(StencilTableFactory::Create(r, o));
    EXPECT_EQ(t->GetNumStencils(), 0);
    EXPECT_EQ(t->GetNumControlVertices(), r.GetLevel(0).GetNumVertices());
    o.maxLevel = 10;
    o.interpolationMode = StencilTableFactory::INTERPOLATE_FACE_VARYING;
    EXPECT_THROW(StencilTableFactory::Create(r, o), Error);  // no UVs
    o.interpolationMode = StencilTableFactory::INTERPOLATE_VARYING;
    EXPECT_THROW(StencilTableFactory::Create(r, o), Error);  // no Options::varying
}

}  // namespace
}  // namespace test
}  // namespace far_polar
