//
// far_polar tests -- PrimvarRefinerReal: Far's PrimvarRefiner interface on a
// PolarRefiner. Level by level with client buffers (float and double, 2, 3
// and 4 components, Far-style Vertex structs and proxies), against the
// whole-array functions (RefinePositions, RefineFaceVarying, RefineVarying),
// the limit rows polar_refine --limit-positions evaluates, and Far's own
// PrimvarRefiner on meshes without poles.
//
#include "far_polar/farDescriptor.h"
#include "far_polar/primvarRefiner.h"

#include "farReference.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefinerFactory.h"
#include "testUtils.h"
#include "toolRun.h"
#include "uvMeshes.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

namespace far_polar {
namespace test {
namespace {

namespace Far = OpenSubdiv::Far;

/// A Far-tutorial-style value of W components in R, weights of type Wt.
template <typename R, int W, typename Wt = R>
struct Val {
    R c[W];
    Val() {}  // left uninitialised, as Far's tutorials' Vertex
    void Clear() { std::fill(c, c + W, R(0)); }
    void AddWithWeight(Val const& s, Wt w) {
        for (int k = 0; k < W; ++k)
            c[k] += R(w) * s.c[k];
    }
};

template <typename V, int W>
std::vector<V> toVals(std::vector<double> const& flat) {
    std::vector<V> out(flat.size() / W);
    for (size_t i = 0; i < out.size(); ++i)
        for (int k = 0; k < W; ++k)
            out[i].c[k] = (std::remove_reference_t<decltype(out[i].c[0])>)flat[W * i + k];
    return out;
}

template <int W, typename V>
std::vector<double> toFlat(std::vector<V> const& v) {
    std::vector<double> out(W * v.size());
    for (size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < W; ++k)
            out[W * i + k] = (double)v[i].c[k];
    return out;
}

/// A proxy buffer: elements are views into a double array (not default
/// constructible, returned by value), so the moments are expanded.
struct Ref {
    double* p;
    int w;
    void Clear() { std::fill(p, p + w, 0.0); }
    void AddWithWeight(Ref const& s, double x) {
        for (int k = 0; k < w; ++k)
            p[k] += x * s.p[k];
    }
};
struct RefArray {
    double* base;
    int w;
    Ref operator[](int i) const { return Ref{base + (size_t)w * i, w}; }
};
static_assert(!internal::HoldsMoments<RefArray, double>::value, "proxies expand the moments");
static_assert(internal::HoldsMoments<Val<double, 3>*, double>::value, "values hold moments");
static_assert(internal::HoldsMoments<std::vector<Val<float, 2, float>>, float>::value,
              "vectors of values hold moments");

double scaleOf(std::vector<double> const& v) {
    double s = 1.0;
    for (double x : v)
        s = std::max(s, std::fabs(x));
    return s;
}

ControlMesh globe() {
    return ReadObj(DataPath("globe.obj"));
}

/// Level-by-level Interpolate() of positions in double from level 0 to L.
std::vector<std::vector<double>> interpolateAll(PolarRefiner const& r, int L) {
    PrimvarRefinerReal<double> pr(r);
    std::vector<std::vector<double>> out{r.GetControlMesh().positions};
    auto cur = toVals<Val<double, 3>, 3>(out[0]);
    for (int l = 1; l <= L; ++l) {
        std::vector<Val<double, 3>> next(r.GetLevel(l).GetNumVertices());
        pr.Interpolate(l, cur, next);
        cur.swap(next);
        out.push_back(toFlat<3>(cur));
    }
    return out;
}

TEST(PrimvarRefinerReal, InterpolateEqualsRefinePositionsOnPolarMeshes) {
    for (char const* name : {"globe.obj", "catmark_pole64.obj", "mushroom.obj"}) {
        PolarRefiner r(ReadObj(DataPath(name)));
        ASSERT_GT(r.GetNumPoles(), 0) << name;
        r.RefineUniform(3);
        auto lv = interpolateAll(r, 3);
        double s = scaleOf(r.GetControlMesh().positions);
        for (int l = 1; l <= 3; ++l)
            EXPECT_LE(MaxAbsDiff(lv[l], RefinePositions(r, r.GetControlMesh().positions, l)),
                      1e-12 * s)
                << name << " level " << l;
    }
}

TEST(PrimvarRefinerReal, FloatRefinerWithFloatVerticesFollowsDouble) {
    PolarRefiner r(globe());
    r.RefineUniform(3);
    PrimvarRefiner pr(r);  // float weights, as Far::PrimvarRefiner
    using V = Val<float, 3, float>;
    auto cur = toVals<V, 3>(r.GetControlMesh().positions);
    double s = scaleOf(r.GetControlMesh().positions);
    for (int l = 1; l <= 3; ++l) {
        std::vector<V> next(r.GetLevel(l).GetNumVertices());
        pr.Interpolate(l, cur, next);
        cur.swap(next);
        EXPECT_LE(MaxAbsDiff(toFlat<3>(cur), RefinePositions(r, r.GetControlMesh().positions, l)),
                  1e-5 * s)
            << "level " << l;
    }
}

TEST(PrimvarRefinerReal, FourComponentColoursRefineComponentwise) {
    PolarRefiner r(globe());
    r.RefineUniform(2);
    ControlMesh const& m = r.GetControlMesh();
    // colour = (x, y, z, x - 2y): the fourth channel refined as positions (c, c, c).
    std::vector<double> colour(4 * m.numVertices), fourth(3 * m.numVertices);
    for (int v = 0; v < m.numVertices; ++v) {
        double const* p = &m.positions[3 * v];
        double c3 = p[0] - 2.0 * p[1];
        std::copy(p, p + 3, &colour[4 * v]);
        colour[4 * v + 3] = c3;
        fourth[3 * v] = fourth[3 * v + 1] = fourth[3 * v + 2] = c3;
    }
    PrimvarRefinerReal<double> pr(r);
    auto c0 = toVals<Val<double, 4>, 4>(colour);
    std::vector<Val<double, 4>> c1(r.GetLevel(1).GetNumVertices()),
        c2(r.GetLevel(2).GetNumVertices());
    pr.Interpolate(1, c0, c1);
    pr.Interpolate(2, c1, c2);
    std::vector<double> got = toFlat<4>(c2), xyz, w;
    for (size_t v = 0; v < c2.size(); ++v) {
        xyz.insert(xyz.end(), &got[4 * v], &got[4 * v + 3]);
        w.insert(w.end(), 3, got[4 * v + 3]);
    }
    double s = scaleOf(colour);
    EXPECT_LE(MaxAbsDiff(xyz, RefinePositions(r, m.positions, 2)), 1e-12 * s);
    EXPECT_LE(MaxAbsDiff(w, RefinePositions(r, fourth, 2)), 1e-12 * s);
}

TEST(PrimvarRefinerReal, ProxyBuffersExpandTheMomentsToTheSameValues) {
    PolarRefiner r(ReadObj(DataPath("catmark_pole64.obj")));
    r.RefineUniform(2);
    PrimvarRefinerReal<double> pr(r);
    std::vector<double> cur = r.GetControlMesh().positions;
    for (int l = 1; l <= 2; ++l) {
        std::vector<double> next(3 * (size_t)r.GetLevel(l).GetNumVertices());
        RefArray src{cur.data(), 3}, dst{next.data(), 3};
        pr.Interpolate(l, src, dst);
        cur.swap(next);
    }
    double s = scaleOf(r.GetControlMesh().positions);
    EXPECT_LE(MaxAbsDiff(cur, RefinePositions(r, r.GetControlMesh().positions, 2)), 1e-12 * s);
}

TEST(PrimvarRefinerReal, MeshWithoutPolesInterpolatesAsFarsPrimvarRefiner) {
    for (char const* name : {"catmark_cube_creases0.obj", "catmark_fvar_bound0.obj"}) {
        ControlMesh m = LoadShape(name);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 0) << name;
        r.RefineUniform(3);
        auto ours = interpolateAll(r, 3);
        FarResult far = FarRefine(m, 3);
        ASSERT_TRUE(far.refiner) << name;
        double s = scaleOf(m.positions);
        for (int l = 1; l <= 3; ++l) {
            ASSERT_EQ(ours[l].size(), far.positions[l].size()) << name;
            EXPECT_LE(MaxAbsDiff(ours[l], far.positions[l]), 1e-12 * s) << name << " level " << l;
        }
    }
}

TEST(PrimvarRefinerReal, FaceVaryingUVsEqualRefineFaceVaryingInFloatAndDouble) {
    std::vector<ControlMesh> meshes{UvDome(6, 5, 0.03), UvSphere(8, 6),
                                    ReadObj(DataPath("globe_uv.obj"))};
    for (ControlMesh const& m : meshes) {
        PolarRefiner r(m);
        ASSERT_GT(r.GetNumPoles(), 0) << m.name;
        r.RefineUniform(3);
        PrimvarRefinerReal<double> prd(r);
        PrimvarRefiner prf(r);
        auto d = toVals<Val<double, 2>, 2>(m.fvarChannels[0].values);
        auto f = toVals<Val<float, 2, float>, 2>(m.fvarChannels[0].values);
        for (int l = 1; l <= 3; ++l) {
            int nv = r.GetLevel(l).GetNumFVarValues(0);
            std::vector<Val<double, 2>> dn(nv);
            std::vector<Val<float, 2, float>> fn(nv);
            prd.InterpolateFaceVarying(l, d, dn);
            prf.InterpolateFaceVarying(l, f, fn, 0);
            d.swap(dn);
            f.swap(fn);
            std::vector<double> want = RefineFaceVarying(r, 0, l);
            EXPECT_LE(MaxAbsDiff(toFlat<2>(d), want), 1e-12 * scaleOf(want)) << m.name << l;
            EXPECT_LE(MaxAbsDiff(toFlat<2>(f), want), 1e-5 * scaleOf(want)) << m.name << l;
        }
    }
}

TEST(PrimvarRefinerReal, InterpolateVaryingEqualsRefineVarying) {
    PolarRefiner::Options o;
    o.varying = true;
    PolarRefiner r(globe(), o);
    r.RefineUniform(3);
    PrimvarRefinerReal<double> pr(r);
    auto cur = toVals<Val<double, 3>, 3>(r.GetControlMesh().positions);
    for (int l = 1; l <= 3; ++l) {
        std::vector<Val<double, 3>> next(r.GetLevel(l).GetNumVertices());
        pr.InterpolateVarying(l, cur, next);
        cur.swap(next);
    }
    std::vector<double> want = RefineVarying(r, r.GetControlMesh().positions, 3, 3);
    EXPECT_LE(MaxAbsDiff(toFlat<3>(cur), want), 1e-12 * scaleOf(want));
    // Varying is linear: not the vertex refinement.
    EXPECT_GT(MaxAbsDiff(want, RefinePositions(r, r.GetControlMesh().positions, 3)), 1e-3);
}

/// Rows of \p w (sparsity of rows.position) applied to extended values.
std::vector<double> applyWeights(SparseRows rows, std::vector<double> const& w,
                                 std::vector<double> const& ext) {
    rows.weights = w;
    std::vector<double> out(3 * (size_t)rows.GetNumRows());
    rows.Apply(ext.data(), out.data());
    return out;
}

TEST(PrimvarRefinerReal, LimitEqualsTheLimitRowsOfTheLastLevel) {
    for (int L : {1, 2}) {
        PolarRefiner r(globe());
        r.RefineUniform(L);
        std::vector<double> ext = RefineExtended(r, r.GetControlMesh().positions, L);
        LimitRows rows = CreateLimitRows(r, L);
        VertexLimits want = EvaluateLimits(rows, ext);  // what --limit-positions writes
        PrimvarRefinerReal<double> pr(r);
        auto last = toVals<Val<double, 3>, 3>(RefinePositions(r, r.GetControlMesh().positions, L));
        int nv = r.GetLevel(L).GetNumVertices();
        std::vector<Val<double, 3>> pos(nv), t1(nv), t2(nv), pos1(nv);
        pr.Limit(last, pos, t1, t2);
        pr.Limit(last, pos1);
        double s = scaleOf(r.GetControlMesh().positions);
        EXPECT_LE(MaxAbsDiff(toFlat<3>(pos), want.position), 1e-12 * s) << L;
        EXPECT_LE(MaxAbsDiff(toFlat<3>(pos1), want.position), 1e-12 * s) << L;
        EXPECT_LE(MaxAbsDiff(toFlat<3>(t1), applyWeights(rows.position, rows.du, ext)), 1e-12 * s);
        EXPECT_LE(MaxAbsDiff(toFlat<3>(t2), applyWeights(rows.position, rows.dv, ext)), 1e-12 * s);
        // The pole's limit is eq. (32)'s p0.
        std::vector<PoleJet> jets = ComputePoleJets(r, r.GetControlMesh().positions);
        int pole = r.GetLevelData(L).poles[0].pole;
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(pos[pole].c[c], jets[0].limit[c], 1e-12 * s);
    }
}

TEST(PrimvarRefinerReal, LimitWithoutPolesIsFarsLimit) {
    // Positions are Far's everywhere; tangents are Far's masks at Catmark
    // vertices and the bi-3 derivatives (level-(L+1) parameters) at regular
    // ones, which span Far's tangent plane.
    ControlMesh m = LoadShape("catmark_cube_creases0.obj");
    PolarRefiner r(m);
    r.RefineUniform(2);
    auto lv = interpolateAll(r, 2);
    auto last = toVals<Val<double, 3>, 3>(lv[2]);
    int nv = (int)last.size();
    std::vector<Val<double, 3>> pos(nv), t1(nv), t2(nv), fpos(nv), ft1(nv), ft2(nv);
    PrimvarRefinerReal<double>(r).Limit(last, pos, t1, t2);
    auto far = FarRefiner(m, 2);
    Far::PrimvarRefinerReal<double>(*far).Limit(last, fpos, ft1, ft2);
    EXPECT_LE(MaxAbsDiff(toFlat<3>(pos), toFlat<3>(fpos)), 1e-12);
    LimitRows rows = CreateLimitRows(r, 2);
    auto cross = [](Val<double, 3> const& a, Val<double, 3> const& b) {
        return std::array<double, 3>{a.c[1] * b.c[2] - a.c[2] * b.c[1],
                                     a.c[2] * b.c[0] - a.c[0] * b.c[2],
                                     a.c[0] * b.c[1] - a.c[1] * b.c[0]};
    };
    int catmark = 0, bicubic = 0;
    for (int v = 0; v < nv; ++v) {
        if (rows.kind[v] == LimitKind::Catmark) {
            ++catmark;
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(t1[v].c[c], ft1[v].c[c], 1e-12) << v;
                EXPECT_NEAR(t2[v].c[c], ft2[v].c[c], 1e-12) << v;
            }
        } else {
            ++bicubic;
            auto n = cross(t1[v], t2[v]), fn = cross(ft1[v], ft2[v]);
            double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            double fnn = std::sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
            for (int c = 0; c < 3; ++c)  // same unit normal up to orientation
                EXPECT_NEAR(std::fabs(n[c] / nn), std::fabs(fn[c] / fnn), 1e-9) << v;
        }
    }
    EXPECT_GT(catmark, 0);
    EXPECT_GT(bicubic, 0);
}

TEST(PrimvarRefinerReal, LimitFaceVaryingIsFarsAwayFromPolesAndEq32AtAContinuousPole) {
    ControlMesh m = UvDome(6, 5, 0.03);
    m.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_NONE);
    PolarRefiner r(m);
    ASSERT_EQ(r.GetNumPoles(), 1);
    r.RefineUniform(2);
    std::vector<double> ext = RefineFaceVaryingExtended(r, 0, 2);
    auto last = toVals<Val<double, 2>, 2>(RefineFaceVarying(r, 0, 2));
    std::vector<Val<double, 2>> lim(last.size());
    PrimvarRefinerReal<double>(r).LimitFaceVarying(last, lim);
    // Continuous pole: eq. (32) on the channel's pole value and moments.
    internal::PolarFVarLevel const& fv = r.GetLevelData(2).fvar[0];
    ASSERT_EQ(fv.configs.size(), 1u);
    FourierRow jet = PoleJet::DerivativeRow(0);
    for (int c = 0; c < 2; ++c) {
        double want = jet.pole * ext[2 * fv.configs[0].pole + c];
        for (int k = 0; k < kNumMoments; ++k)
            want += jet.moment[k] * ext[2 * fv.GetMomentIndex(0, k) + c];
        EXPECT_NEAR(lim[fv.configs[0].pole].c[c], want, 1e-12);
    }
    // Values away from the configuration: Far's limit on the level's topology,
    // which for this channel (the x, y of the points) is the x, y of the
    // vertex limit wherever Far's masks apply (interior, away from links 0-2).
    std::vector<double> vext = RefineExtended(r, m.positions, 2);
    LimitRows rows = CreateLimitRows(r, 2);
    VertexLimits vl = EvaluateLimits(rows, vext);
    internal::PolarLevel const& lev = r.GetLevelData(2);
    std::vector<int> valueVertex(fv.numValues, -1);
    for (size_t i = 0; i < lev.faceVertices.size(); ++i)
        valueVertex[fv.valueIndices[i]] = lev.faceVertices[i];
    int compared = 0;
    for (int v = 0; v < fv.numValues; ++v) {
        int x = valueVertex[v];
        if (rows.kind[x] != LimitKind::Catmark)
            continue;
        ++compared;
        for (int c = 0; c < 2; ++c)
            EXPECT_NEAR(lim[v].c[c], vl.position[3 * x + c], 1e-12) << v;
    }
    EXPECT_GT(compared, 0);
}

TEST(PrimvarRefinerReal, LimitFaceVaryingWithoutPolesIsFars) {
    ControlMesh m = LoadShape("catmark_fvar_bound0.obj");
    ASSERT_FALSE(m.fvarChannels.empty());
    PolarRefiner r(m);
    r.RefineUniform(2);
    auto last = toVals<Val<double, 2>, 2>(RefineFaceVarying(r, 0, 2));
    std::vector<Val<double, 2>> ours(last.size()), far(last.size());
    PrimvarRefinerReal<double>(r).LimitFaceVarying(last, ours, 0);
    auto fr = FarRefiner(m, 2, /*withFVar=*/true);
    ASSERT_EQ(fr->GetLevel(2).GetNumFVarValues(0), (int)last.size());
    Far::PrimvarRefinerReal<double>(*fr).LimitFaceVarying(last, far, 0);
    EXPECT_LE(MaxAbsDiff(toFlat<2>(ours), toFlat<2>(far)), 1e-12);
}

// What polar_refine writes (--out: %.17g, so exact in double; with
// --limit-positions the limit positions) is what the Far-style calls give.
TEST(PrimvarRefinerReal, InterpolateAndLimitEqualPolarRefineOutAndLimitPositions) {
    std::string in = DataPath("globe_uv.obj");
    std::string out = testing::TempDir() + "/primvar_out." + std::to_string(getpid()) + ".obj";
    int L = 3;
    PolarRefiner r(ReadObj(in));
    ASSERT_GT(r.GetNumPoles(), 0);
    r.RefineUniform(L);
    PrimvarRefinerReal<double> pr(r);
    ControlMesh const& m = r.GetControlMesh();
    auto pos = toVals<Val<double, 3>, 3>(m.positions);
    auto uv = toVals<Val<double, 2>, 2>(m.fvarChannels[0].values);
    for (int l = 1; l <= L; ++l) {
        std::vector<Val<double, 3>> p(r.GetLevel(l).GetNumVertices());
        std::vector<Val<double, 2>> t(r.GetLevel(l).GetNumFVarValues(0));
        pr.Interpolate(l, pos, p);
        pr.InterpolateFaceVarying(l, uv, t);
        pos.swap(p);
        uv.swap(t);
    }
    double s = scaleOf(m.positions);
    ToolRun run = RunTool(in + " --level 3 --out " + out);
    ASSERT_EQ(run.status, 0) << run.err;
    ControlMesh written = ReadObj(out);
    EXPECT_LE(MaxAbsDiff(written.positions, toFlat<3>(pos)), 1e-12 * s);
    ASSERT_EQ(written.fvarChannels.size(), 1u);
    EXPECT_LE(MaxAbsDiff(written.fvarChannels[0].values, toFlat<2>(uv)), 1e-12);

    run = RunTool(in + " --level 3 --limit-positions --out " + out);
    ASSERT_EQ(run.status, 0) << run.err;
    std::vector<Val<double, 3>> lim(pos.size());
    pr.Limit(pos, lim);
    EXPECT_LE(MaxAbsDiff(ReadObj(out).positions, toFlat<3>(lim)), 1e-12 * s);
    std::remove(out.c_str());
}

// A refiner built from Far's descriptor holds no points: the caller's buffers
// carry them, and the results are those of a refiner built with them.
TEST(PrimvarRefinerReal, TopologyOnlyRefinerFromADescriptorRefinesTheCallersBuffers) {
    ControlMesh m = ReadObj(DataPath("globe_uv.obj"));
    FarTopologyDescriptor d(m);
    std::unique_ptr<PolarRefiner> r = PolarRefinerFactory::Create(
        d.Get(), PolarRefinerFactory::Options(OpenSubdiv::Sdc::SCHEME_CATMARK, m.sdcOptions));
    ASSERT_GT(r->GetNumPoles(), 0);
    r->RefineUniform(2);
    PolarRefiner withPoints(m);
    withPoints.RefineUniform(2);
    PrimvarRefinerReal<double> pr(*r);
    auto pos = toVals<Val<double, 3>, 3>(m.positions);
    auto uv = toVals<Val<double, 2>, 2>(m.fvarChannels[0].values);
    for (int l = 1; l <= 2; ++l) {
        std::vector<Val<double, 3>> p(r->GetLevel(l).GetNumVertices());
        std::vector<Val<double, 2>> t(r->GetLevel(l).GetNumFVarValues(0));
        pr.Interpolate(l, pos, p);
        pr.InterpolateFaceVarying(l, uv, t);
        pos.swap(p);
        uv.swap(t);
    }
    EXPECT_LE(MaxAbsDiff(toFlat<3>(pos), RefinePositions(withPoints, m.positions, 2)),
              1e-12 * scaleOf(m.positions));
    EXPECT_LE(MaxAbsDiff(toFlat<2>(uv), RefineFaceVarying(withPoints, 0, 2)), 1e-12);
}

TEST(PrimvarRefinerReal, BadLevelsChannelsAndMissingVaryingThrow) {
    PolarRefiner r(globe());
    r.RefineUniform(1);
    PrimvarRefinerReal<double> pr(r);
    std::vector<Val<double, 3>> a(r.GetLevel(1).GetNumVertices()), b(a.size());
    EXPECT_THROW(pr.Interpolate(0, a, b), Error);
    EXPECT_THROW(pr.Interpolate(2, a, b), Error);
    EXPECT_THROW(pr.InterpolateVarying(1, a, b), Error);         // no Options::varying
    EXPECT_THROW(pr.InterpolateFaceVarying(1, a, b, 0), Error);  // globe.obj has no UVs
    EXPECT_THROW(pr.LimitFaceVarying(a, b, 0), Error);
}

}  // namespace
}  // namespace test
}  // namespace far_polar
