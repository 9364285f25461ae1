//
// far_polar tests -- properties over random polar caps (issue 6, part 5).
//
// Caps of valence 3..200 with 4 rings and random geometry (every coordinate
// jittered; fixed seeds, a portable generator), refined 3 levels:
//  - affine invariance: refine(A x + b) = A refine(x) + b, pole limits too;
//  - rotating the link indices by k rotates the level-L links by k 2^L, and
//    the refined point set is unchanged;
//  - determinism: two refiners agree bit for bit, two polar_refine runs write
//    identical bytes;
//  - per level = composed: RefinePositions, chained per-level tables, the
//    composed table and the flattened table agree; refining 1, 2, 3 levels one
//    call at a time gives the same operators as one call.
//
#include "farReference.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/primvarRefiner.h"
#include "shapeCatalog.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace far_polar;
namespace fs = std::filesystem;

namespace {

// The caps are the shape catalog's (test::ShapeCatalog::CapsByValence():
// valences 3 .. 200, kRings rings of quads, heights 0.1 r^2).
int const kRings = 4;

/// Uniform in [lo, hi) from mt19937_64 (fully specified, unlike the
/// standard distributions).
struct Random {
    explicit Random(uint64_t seed) : g(seed) {}
    double operator()(double lo, double hi) { return lo + (hi - lo) * double(g() >> 11) * 0x1p-53; }
    std::mt19937_64 g;
};

/// A cap of valence n with every coordinate of every vertex jittered.
ControlMesh RandomCap(int n, uint64_t seed) {
    ControlMesh m = test::ShapeCatalog::Get().Find("cap" + std::to_string(n)).mesh;
    Random rnd(seed);
    for (double& x : m.positions)
        x += rnd(-0.3, 0.3);
    return m;
}

int LevelsFor(int n) {
    return n > 64 ? 2 : 3;
}

double Extent(std::vector<double> const& p) {
    double e = 0.0;
    for (double x : p)
        e = std::max(e, std::fabs(x));
    return std::max(e, 1.0);
}

struct Affine {
    std::array<double, 9> A;
    std::array<double, 3> b;
    std::array<double, 3> Point(double const* x) const {
        std::array<double, 3> y;
        for (int r = 0; r < 3; ++r)
            y[r] = A[3 * r] * x[0] + A[3 * r + 1] * x[1] + A[3 * r + 2] * x[2] + b[r];
        return y;
    }
    std::vector<double> Apply(std::vector<double> const& p) const {
        std::vector<double> out(p.size());
        for (size_t i = 0; i < p.size(); i += 3) {
            std::array<double, 3> y = Point(&p[i]);
            std::copy(y.begin(), y.end(), out.begin() + i);
        }
        return out;
    }
};

Affine RandomAffine(uint64_t seed) {
    Random rnd(seed);
    Affine t;
    for (int i = 0; i < 9; ++i)
        t.A[i] = (i % 4 == 0 ? 1.0 : 0.0) + rnd(-0.5, 0.5);
    for (double& x : t.b)
        x = rnd(-10.0, 10.0);
    return t;
}

TEST(Properties, AffineInvariance) {
    for (test::CatalogShape const& cap : test::ShapeCatalog::Get().CapsByValence()) {
        int n = cap.valence;
        SCOPED_TRACE("valence " + std::to_string(n));
        ControlMesh m = RandomCap(n, 1000 + n);
        Affine T = RandomAffine(77 + n);
        ControlMesh mt = m;
        mt.positions = T.Apply(m.positions);
        int L = LevelsFor(n);
        PolarRefiner r(m), rt(mt);
        ASSERT_EQ(r.GetNumPoles(), 1);
        ASSERT_EQ(rt.GetNumPoles(), 1);
        r.RefineUniform(L);
        rt.RefineUniform(L);
        std::vector<double> p = RefinePositions(r, m.positions, L);
        std::vector<double> pt = RefinePositions(rt, mt.positions, L);
        double tol = 1e-12 * Extent(pt) * 16;
        EXPECT_LE(test::MaxAbsDiff(T.Apply(p), pt), tol);
        // The pole's limit point is affine too.
        std::vector<PoleJet> j = ComputePoleJets(r, m.positions);
        std::vector<PoleJet> jt = ComputePoleJets(rt, mt.positions);
        ASSERT_EQ(j.size(), 1u);
        ASSERT_EQ(jt.size(), 1u);
        std::array<double, 3> lim = T.Point(j[0].limit.data());
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(lim[c], jt[0].limit[c], tol);
    }
}

/// Sorted copy of a point list (lexicographic), to compare point sets.
std::vector<std::array<double, 3>> SortedPoints(std::vector<double> const& p) {
    std::vector<std::array<double, 3>> s(p.size() / 3);
    for (size_t i = 0; i < s.size(); ++i)
        s[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    std::sort(s.begin(), s.end());
    return s;
}

TEST(Properties, RotatingLinkIndicesRotatesTheResult) {
    for (test::CatalogShape const& cap : test::ShapeCatalog::Get().CapsByValence()) {
        int n = cap.valence;
        for (int k : {1, n / 2, n - 1}) {
            if (k <= 0)
                continue;
            SCOPED_TRACE("valence " + std::to_string(n) + ", rotation " + std::to_string(k));
            ControlMesh a = RandomCap(n, 2000 + n);
            // b: the same topology, the geometry moved by k along the rings
            // (vertex (i, j) of b is vertex (i, j + k) of a).
            ControlMesh b = a;
            for (int i = 1; i <= kRings; ++i)
                for (int j = 0; j < n; ++j) {
                    int vb = 1 + (i - 1) * n + j, va = 1 + (i - 1) * n + (j + k) % n;
                    for (int c = 0; c < 3; ++c)
                        b.positions[3 * vb + c] = a.positions[3 * va + c];
                }
            int L = LevelsFor(n);
            PolarRefiner ra(a), rb(b);
            ra.RefineUniform(L);
            rb.RefineUniform(L);
            std::vector<double> pa = RefinePositions(ra, a.positions, L);
            std::vector<double> pb = RefinePositions(rb, b.positions, L);
            double tol = 1e-12 * Extent(pa) * 16;
            PolarConfig const& ca = ra.GetLevelData(L).poles.at(0);
            PolarConfig const& cb = rb.GetLevelData(L).poles.at(0);
            ASSERT_EQ(ca.link1, cb.link1);  // same topology, same configuration
            int N = ca.GetValence();
            ASSERT_EQ(N, n << L);
            int shift = k << L;
            double d = 0.0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::fabs(pa[3 * ca.pole + c] - pb[3 * cb.pole + c]));
            for (int j = 0; j < N; ++j)
                for (int c = 0; c < 3; ++c) {
                    int ja = (j + shift) % N;
                    d = std::max(d, std::fabs(pb[3 * cb.link1[j] + c] - pa[3 * ca.link1[ja] + c]));
                    d = std::max(d, std::fabs(pb[3 * cb.link2[j] + c] - pa[3 * ca.link2[ja] + c]));
                }
            EXPECT_LE(d, tol) << "pole, 1-link and 2-link are not rotated by " << shift;
            // The whole refined mesh is the same point set.
            auto sa = SortedPoints(pa), sb = SortedPoints(pb);
            ASSERT_EQ(sa.size(), sb.size());
            double e = 0.0;
            for (size_t i = 0; i < sa.size(); ++i)
                for (int c = 0; c < 3; ++c)
                    e = std::max(e, std::fabs(sa[i][c] - sb[i][c]));
            EXPECT_LE(e, tol);
        }
    }
}

TEST(Properties, DeterministicInProcess) {
    for (test::CatalogShape const& cap : test::ShapeCatalog::Get().CapsByValence()) {
        int n = cap.valence;
        SCOPED_TRACE("valence " + std::to_string(n));
        ControlMesh m = RandomCap(n, 3000 + n);
        int L = LevelsFor(n);
        PolarRefiner r1(m), r2(m);
        r1.RefineUniform(L);
        r2.RefineUniform(L);
        for (int lv = 0; lv < L; ++lv) {
            SparseRows const& a = r1.GetLevelOperator(lv);
            SparseRows const& b = r2.GetLevelOperator(lv);
            EXPECT_EQ(a.offsets, b.offsets);
            EXPECT_EQ(a.indices, b.indices);
            EXPECT_EQ(a.weights, b.weights);  // bit for bit
        }
        EXPECT_EQ(RefinePositions(r1, m.positions, L), RefinePositions(r2, m.positions, L));
    }
}

std::string ReadAll(std::string const& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Properties, DeterministicAcrossRuns) {
    fs::path dir = fs::temp_directory_path() / ("far_polar_props." + std::to_string(getpid()));
    fs::create_directories(dir);
    std::string tool = std::string(FAR_POLAR_BINARY_DIR) + "/bin/polar_refine";
    for (int n : {5, 64, 200}) {
        ControlMesh m = RandomCap(n, 4000 + n);
        std::string in = (dir / ("cap" + std::to_string(n) + ".obj")).string();
        WriteObj(in, m.positions, m.faceSizes, m.faceVertices);
        std::string outs[2], reports[2];
        for (int run = 0; run < 2; ++run) {
            std::string out = (dir / ("out" + std::to_string(run) + ".obj")).string();
            std::string rep = (dir / ("rep" + std::to_string(run) + ".json")).string();
            std::string cmd = "'" + tool + "' '" + in + "' --level 3 --out '" + out +
                              "' --report > '" + rep + "'";
            ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
            outs[run] = ReadAll(out);
            reports[run] = ReadAll(rep);
        }
        EXPECT_GT(outs[0].size(), 1000u);
        EXPECT_TRUE(outs[0] == outs[1]) << "valence " << n << ": outputs differ between runs";
        EXPECT_EQ(reports[0], reports[1]);
    }
    fs::remove_all(dir);
}

TEST(Properties, PerLevelEqualsComposed) {
    using F = PolarStencilTableFactoryReal<double>;
    for (test::CatalogShape const& cap : test::ShapeCatalog::Get().CapsByValence()) {
        int n = cap.valence;
        SCOPED_TRACE("valence " + std::to_string(n));
        ControlMesh m = RandomCap(n, 5000 + n);
        int L = LevelsFor(n);
        PolarRefiner r(m);
        r.RefineUniform(L);
        std::vector<double> ref = RefinePositions(r, m.positions, L);
        double tol = 1e-12 * Extent(ref) * 16;
        // chained per-level tables (the per-level chain: Fourier table, then levels)
        F::Options o;
        o.layout = StencilLayout::PerLevel;
        F::Chain perLevel = F::Create(r, o);
        ASSERT_EQ(perLevel.stages.size(), (size_t)L + 1);
        std::vector<double> moments = test::ApplyTable(*perLevel.stages[0].table, m.positions);
        ASSERT_EQ(moments.size(), 3u * 5);
        std::vector<double> s0 = m.positions;
        s0.insert(s0.end(), moments.begin(), moments.end());
        std::vector<double> cur = s0;
        for (size_t k = 1; k < perLevel.stages.size(); ++k)
            cur = test::ApplyTable(*perLevel.stages[k].table, cur);
        cur.resize(ref.size());
        EXPECT_LE(test::MaxAbsDiff(cur, ref), tol);
        // composed over S_0, and flattened over the control points
        o.layout = StencilLayout::Composed;
        EXPECT_LE(test::MaxAbsDiff(test::ApplyTable(*F::Create(r, o).stages.back().table, s0), ref),
                  tol);
        o.layout = StencilLayout::Flattened;
        EXPECT_LE(test::MaxAbsDiff(
                      test::ApplyTable(*F::Create(r, o).stages.back().table, m.positions), ref),
                  tol);
        // the composed operator of each intermediate level too
        for (int lv = 1; lv < L; ++lv) {
            SparseRows c = ComposeLevels(r, lv);
            std::vector<double> y(3 * (size_t)c.GetNumRows());
            c.Apply(s0.data(), y.data());
            y.resize(3 * (size_t)r.GetLevelData(lv).numVertices);
            EXPECT_LE(test::MaxAbsDiff(y, RefinePositions(r, m.positions, lv)), tol) << lv;
        }
        // level by level through the API = all at once
        PolarRefiner step(m);
        for (int lv = 1; lv <= L; ++lv)
            step.RefineUniform(lv);
        for (int lv = 0; lv < L; ++lv) {
            EXPECT_EQ(step.GetLevelOperator(lv).indices, r.GetLevelOperator(lv).indices);
            EXPECT_EQ(step.GetLevelOperator(lv).weights, r.GetLevelOperator(lv).weights);
        }
    }
}

}  // namespace
