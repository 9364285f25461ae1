//
// Tests of TessellateSurfaces (far_polar/surfaceTessellation.h, polar_refine
// --tessellate): Bfr::Tessellation on PolarSurfaceFactory's surfaces, welded
// exactly. Checked against the surfaces themselves (every face that holds a
// point evaluates it to 1e-12), Bfr's own factory away from the poles, the
// closed-form pole limit of eq. (32), the topology of the control mesh
// (Euler characteristic, every edge in two facets), and the sample counts of
// the former TessellateLimit.
//
#include "far_polar/surfaceTessellation.h"
#include "far_polar/fvarTessellation.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/objIO.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/poleJet.h"

#include "testUtils.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/tessellation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

using namespace far_polar;

namespace {

namespace Bfr = OpenSubdiv::Bfr;

SurfaceTessellation Tessellate(PolarRefiner const& r, int N) {
    SurfaceTessellationOptions o;
    o.rate = N;
    return TessellateSurfaces(r, r.GetControlMesh().positions, o);
}

/// Edge -> number of facets using it.
std::map<std::pair<int, int>, int> EdgeUses(std::vector<int> const& sizes,
                                            std::vector<int> const& verts) {
    std::map<std::pair<int, int>, int> edges;
    size_t o = 0;
    for (int s : sizes) {
        for (int k = 0; k < s; ++k) {
            int a = verts[o + k], b = verts[o + (k + 1) % s];
            edges[{std::min(a, b), std::max(a, b)}] += 1;
        }
        o += s;
    }
    return edges;
}

long long Euler(int V, std::vector<int> const& sizes, std::vector<int> const& verts) {
    return V - (long long)EdgeUses(sizes, verts).size() + (long long)sizes.size();
}

double Dist(double const* a, double const* b, int n = 3) {
    double d = 0.0;
    for (int c = 0; c < n; ++c)
        d = std::max(d, std::fabs(a[c] - b[c]));
    return d;
}

/// Walks every facet of \p T with the (u, v) of its corners in its face's own
/// Bfr::Tessellation (rebuilt here): fn(face, surface param uv, point id, uv id).
template <class FN>
void ForEachCorner(PolarSurfaceFactory const& factory, SurfaceTessellation const& T, FN fn) {
    Surface<double> s;
    size_t q = 0, o = 0;
    for (int f = 0; f < factory.GetNumFaces(); ++f) {
        if (!factory.InitVertexSurface(f, &s))
            continue;
        Bfr::Tessellation tess(s.GetParameterization(), T.rate,
                               Bfr::Tessellation::Options().SetFacetSize(4).PreserveQuads(true));
        std::vector<double> uv(2 * (size_t)tess.GetNumCoords());
        tess.GetCoords(uv.data());
        std::vector<int> facets(4 * (size_t)tess.GetNumFacets());
        tess.GetFacets(facets.data());
        for (int k = 0; k < tess.GetNumFacets(); ++k, ++q) {
            ASSERT_LT(q, T.faceSizes.size());
            ASSERT_EQ(T.controlFace[q], f);
            int size = 0;
            for (int c = 0; c < 4; ++c)
                if (facets[4 * k + c] >= 0) {
                    int i = facets[4 * k + c];
                    fn(f, s, &uv[2 * (size_t)i], T.faceVertices[o + size],
                       T.faceUVs.empty() ? -1 : T.faceUVs[o + size]);
                    ++size;
                }
            ASSERT_EQ(size, T.faceSizes[q]);
            o += size;
        }
    }
    EXPECT_EQ(q, T.faceSizes.size());
}

/// Every point equals the evaluation of each face holding it to 1e-12 (of
/// the mesh's size), and equals Bfr's own factory on the faces away from the
/// poles; its normal is the normalized Du x Dv of one of those faces (1e-12)
/// and within 1e-6 of every other's (the surface is tangent-continuous).
void ExpectPointsAreTheSurfaces(PolarRefiner const& r, SurfaceTessellation const& T) {
    PolarSurfaceFactory factory(r);
    Bfr::RefinerSurfaceFactory<> bfr(r.GetBaseFarRefiner());
    std::vector<double> const x = PrepareControlPoints(r, r.GetControlMesh().positions);
    int V = (int)T.positions.size() / 3;
    std::vector<double> bestN((size_t)V, 1e300);
    double worstP = 0.0, worstBfr = 0.0, worstOtherN = 0.0;
    int lastFace = -1;
    Surface<double> s;
    Bfr::Surface<double> b;
    std::vector<double> patch, bpatch;
    bool bfrFace = false;
    ForEachCorner(factory, T, [&](int f, Surface<double> const& sf, double const* uv, int id, int) {
        if (f != lastFace) {
            lastFace = f;
            factory.InitVertexSurface(f, &s);
            patch.resize(3 * (size_t)s.GetNumPatchPoints());
            s.PreparePatchPoints(x.data(), 3, patch.data(), 3);
            bfrFace = !factory.IsFacePolar(f) && bfr.InitVertexSurface(f, &b);
            if (bfrFace) {
                bpatch.resize(3 * (size_t)b.GetNumPatchPoints());
                b.PreparePatchPoints(x.data(), 3, bpatch.data(), 3);
            }
        }
        (void)sf;
        double P[3], Du[3], Dv[3], N[3];
        s.Evaluate(uv, patch.data(), 3, P, Du, Dv);
        N[0] = Du[1] * Dv[2] - Du[2] * Dv[1];
        N[1] = Du[2] * Dv[0] - Du[0] * Dv[2];
        N[2] = Du[0] * Dv[1] - Du[1] * Dv[0];
        double l = std::sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
        for (double& c : N)
            c /= l;
        worstP = std::max(worstP, Dist(P, &T.positions[3 * (size_t)id]));
        double dn = Dist(N, &T.normals[3 * (size_t)id]);
        bestN[(size_t)id] = std::min(bestN[(size_t)id], dn);
        worstOtherN = std::max(worstOtherN, dn);
        if (bfrFace) {
            double Q[3];
            b.Evaluate(uv, bpatch.data(), 3, Q);
            worstBfr = std::max(worstBfr, Dist(Q, &T.positions[3 * (size_t)id]));
        }
    });
    double worstBestN = *std::max_element(bestN.begin(), bestN.end());
    std::printf("  |P - surface| %.1e, |P - Bfr| %.1e, normal: own face %.1e, any face %.1e\n",
                worstP, worstBfr, worstBestN, worstOtherN);
    double lo = *std::min_element(x.begin(), x.end()), hi = *std::max_element(x.begin(), x.end());
    EXPECT_LE(worstP, 1e-12 * (hi - lo));
    EXPECT_LE(worstBfr, 1e-12 * (hi - lo));
    EXPECT_LE(worstBestN, 1e-12);
    EXPECT_LE(worstOtherN, 1e-6);
}

}  // namespace

// N = 8 on the globe (two valence-20 poles, fan triangles): a closed surface
// (every edge in two facets, V - E + F = 2, the control mesh's), all quads,
// the sample counts of the former TessellateLimit for the same N (odd N
// rounds up: 7 gives 8's), and every point within 1e-12 of one of its.
TEST(SurfaceTessellation, GlobeIsClosedWithTheFormerSampleCounts) {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner r(m);
    auto table = PolarPatchTableFactory::Create(r);
    for (int N : {8, 7, 1}) {
        SCOPED_TRACE(N);
        SurfaceTessellation T = Tessellate(r, N);
        EXPECT_EQ(T.rate, N + (N & 1));
        int V = (int)T.positions.size() / 3;
        for (auto const& e : EdgeUses(T.faceSizes, T.faceVertices))
            ASSERT_EQ(e.second, 2);
        EXPECT_EQ(Euler(V, T.faceSizes, T.faceVertices), 2);
        EXPECT_EQ(std::count(T.faceSizes.begin(), T.faceSizes.end(), 4), (long)T.faceSizes.size());
        LimitTessellation old = TessellateLimit(r, *table, table->ComputePoints(m.positions), N);
        EXPECT_EQ((size_t)V, old.positions.size() / 3);
        EXPECT_EQ(T.faceSizes.size(), old.quads.size() / 4);
        double worst = 0.0;  // nearest former sample (a sorted sweep on x)
        std::vector<std::array<double, 3>> sorted;
        for (size_t v = 0; v < old.positions.size(); v += 3)
            sorted.push_back({old.positions[v], old.positions[v + 1], old.positions[v + 2]});
        std::sort(sorted.begin(), sorted.end());
        for (int v = 0; v < V; ++v) {
            double const* p = &T.positions[3 * (size_t)v];
            double best = 1e300;
            auto it = std::lower_bound(sorted.begin(), sorted.end(),
                                       std::array<double, 3>{p[0] - 1e-9, -1e300, -1e300});
            for (; it != sorted.end() && (*it)[0] <= p[0] + 1e-9; ++it)
                best = std::min(best, Dist(p, it->data()));
            worst = std::max(worst, best);
        }
        std::printf("globe N=%d: %d points, %zu quads, nearest former sample %.1e\n", N, V,
                    T.faceSizes.size(), worst);
        EXPECT_LE(worst, 1e-12);
    }
}

TEST(SurfaceTessellation, PointsAndNormalsAreTheSurfaceEvaluationOfEveryFaceHoldingThem) {
    for (char const* path : {"globe.obj", "catmark_bishop.obj", "catmark_pole64.obj"}) {
        SCOPED_TRACE(path);
        std::printf("%s, N = 4:\n", path);
        PolarRefiner r(ReadObj(test::DataPath(path)));
        ExpectPointsAreTheSurfaces(r, Tessellate(r, 4));
    }
    for (char const* shape : {"catmark_pyramid.obj", "catmark_toroidal_tet.obj"}) {
        SCOPED_TRACE(shape);  // triangles (sub-faces), no pole; N = 3 rounds up to 4
        std::printf("%s, N = 3:\n", shape);
        PolarRefiner r(test::LoadShape(shape));
        SurfaceTessellation T = Tessellate(r, 3);
        ExpectPointsAreTheSurfaces(r, T);
        EXPECT_EQ(Euler((int)T.positions.size() / 3, T.faceSizes, T.faceVertices),
                  Euler(r.GetControlMesh().numVertices, r.GetControlMesh().faceSizes,
                        r.GetControlMesh().faceVertices));
    }
}

// With a pole preparation (the cylinder's 32-gon caps poked into fans) the
// faces are the prepared cage's and the points its surfaces' from the
// prepared points; the surface is closed.
TEST(SurfaceTessellation, PreparedPolesTessellateThePreparedCage) {
    PolarRefiner::Options o;
    o.preparePoles = true;
    PolarRefiner r(ReadObj(test::DataPath("cylinder_default.obj")), o);
    ASSERT_NE(r.GetPreparation(), nullptr);
    ASSERT_EQ(r.GetNumPoles(), 2);
    SurfaceTessellation T = Tessellate(r, 4);
    ExpectPointsAreTheSurfaces(r, T);
    for (auto const& e : EdgeUses(T.faceSizes, T.faceVertices))
        ASSERT_EQ(e.second, 2);
    EXPECT_EQ(Euler((int)T.positions.size() / 3, T.faceSizes, T.faceVertices), 2);
}

// At each pole the point is eq. (32)'s limit and its normal the pole's normal.
TEST(SurfaceTessellation, PolePointsAreTheClosedFormLimit) {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner r(m);
    SurfaceTessellation T = Tessellate(r, 6);
    std::vector<PoleJet> jets = ComputePoleJets(r, m.positions);
    ASSERT_EQ(jets.size(), 2u);
    for (PoleJet const& j : jets) {
        int best = 0;
        for (int v = 0; v < (int)T.positions.size() / 3; ++v)
            if (Dist(&T.positions[3 * v], j.limit.data()) <
                Dist(&T.positions[3 * best], j.limit.data()))
                best = v;
        EXPECT_LE(Dist(&T.positions[3 * best], j.limit.data()), 1e-12);
        double dot = 0.0;
        for (int c = 0; c < 3; ++c)
            dot += T.normals[3 * best + c] * j.normal[c];
        EXPECT_NEAR(std::fabs(dot), 1.0, 1e-10);
    }
}

// The bishop (pole 838 with an irregular 2-link, creases, 24 open control
// edges): every edge in at most two facets, exactly N per open control edge
// in one, and the control mesh's Euler characteristic.
TEST(SurfaceTessellation, BishopIsWatertightButForItsOpenEdges) {
    ControlMesh m = ReadObj(test::DataPath("catmark_bishop.obj"));
    PolarRefiner r(m);
    SurfaceTessellation T = Tessellate(r, 4);
    auto edges = EdgeUses(T.faceSizes, T.faceVertices);
    auto control = EdgeUses(m.faceSizes, m.faceVertices);
    int open = 0, controlOpen = 0;
    for (auto const& e : edges) {
        EXPECT_LE(e.second, 2);
        open += e.second == 1;
    }
    for (auto const& e : control)
        controlOpen += e.second == 1;
    EXPECT_EQ(controlOpen, 24);
    EXPECT_EQ(open, 4 * controlOpen);
    EXPECT_EQ(Euler((int)T.positions.size() / 3, T.faceSizes, T.faceVertices),
              Euler(m.numVertices, m.faceSizes, m.faceVertices));
}

// Hole faces have no limit surface: N x N facets per visible quad, n (N/2)^2
// per visible n-gon, none for holes.
TEST(SurfaceTessellation, LeavesHoleFacesOut) {
    for (char const* name : {"catmark_hole_test1.obj", "catmark_hole_test2.obj"}) {
        ControlMesh m = test::LoadShape(name);
        ASSERT_FALSE(m.holeFaces.empty()) << name;
        std::vector<char> hole(m.faceSizes.size(), 0);
        for (int f : m.holeFaces)
            hole[f] = 1;
        size_t expected = 0;
        for (size_t f = 0; f < m.faceSizes.size(); ++f)
            if (!hole[f])
                expected += m.faceSizes[f] == 4 ? 16 : (size_t)m.faceSizes[f] * 4;
        PolarRefiner r(m);
        SurfaceTessellation T = Tessellate(r, 4);
        EXPECT_EQ(T.faceSizes.size(), expected) << name;
        for (int f : T.controlFace)
            EXPECT_FALSE(hole[f]) << name;
    }
}

/// Former pipeline's (position, uv) samples: TessellateLimit's grid and
/// TessellateLimitFaceVarying's values (ptex-grid code of its own).
struct FormerUVs {
    std::vector<std::array<double, 5>> samples;  // x, y, z, u, v sorted
    explicit FormerUVs(PolarRefiner const& r, int N) {
        PolarPatchTableOptions o;
        o.generateFVarTables = true;
        auto table = PolarPatchTableFactory::Create(r, o);
        ControlMesh const& m = r.GetControlMesh();
        LimitTessellation t = TessellateLimit(r, *table, table->ComputePoints(m.positions), N);
        LimitTessellationFVar f = TessellateLimitFaceVarying(
            r, *table, table->ComputeFVarPoints(m.fvarChannels[0].values, 0), 0, N);
        for (size_t k = 0; k < t.quads.size(); ++k) {
            double const* p = &t.positions[3 * (size_t)t.quads[k]];
            double const* q = &f.values[(size_t)f.width * f.quadValues[k]];
            samples.push_back({p[0], p[1], p[2], q[0], q[1]});
        }
        std::sort(samples.begin(), samples.end());
    }
    /// Distance in uv to the nearest former sample at position \p p (1e-9).
    double UVDistance(double const* p, double const* uv) const {
        double best = 1e300;
        auto it = std::lower_bound(samples.begin(), samples.end(),
                                   std::array<double, 5>{p[0] - 1e-9, -1e300, -1e300, 0, 0});
        for (; it != samples.end() && (*it)[0] <= p[0] + 1e-9; ++it)
            if (Dist(p, it->data()) <= 1e-9)
                best = std::min(best, Dist(uv, it->data() + 3, 2));
        return best;
    }
};

// Texture coordinates: at every facet corner the face-varying limit of its
// face. Away from the poles Bfr's surface of channel 0 (a factory of Bfr's
// own on the same Far refiner), to 1e-12; on the polar faces the former
// pipeline's values (TessellateLimit's ptex grid with TessellateLimitFaceVarying,
// welded by value to 1e-9 of the range), to 1e-9; the shared points of the
// two kinds of faces pass both. Welded where the values agree: one
// coordinate per (point, value) pair.
TEST(SurfaceTessellation, UVsAreTheFaceVaryingLimitWeldedOffTheSeams) {
    for (char const* path : {"globe_uv.obj", "cylinder_uv.obj", "dome_uv.obj"}) {
        SCOPED_TRACE(path);
        PolarRefiner r(ReadObj(test::DataPath(path)));
        ASSERT_EQ(r.GetNumFVarChannels(), 1);
        SurfaceTessellation T = Tessellate(r, 4);
        ASSERT_EQ(T.faceUVs.size(), T.faceVertices.size());
        PolarSurfaceFactory factory(r);
        Bfr::RefinerSurfaceFactory<> bfr(r.GetBaseFarRefiner());
        FVarChannel const& ch = r.GetControlMesh().fvarChannels[0];
        int polar = 0;
        for (int f = 0; f < factory.GetNumFaces(); ++f)
            polar += factory.IsFacePolar(f) && factory.FaceHasLimitSurface(f);
        EXPECT_GT(polar, 0);
        EXPECT_EQ(T.numPolarUVFaces, polar);
        FormerUVs former(r, 4);
        Bfr::Surface<double> s;
        std::vector<double> patch;
        int last = -1;
        double worstBfr = 0.0, worstPolar = 0.0;
        std::map<std::pair<int, std::pair<double, double>>, int> pairs;
        ForEachCorner(
            factory, T, [&](int f, Surface<double> const&, double const* uv, int id, int uvId) {
                double const* mine = &T.uvs[2 * (size_t)uvId];
                if (factory.IsFacePolar(f)) {
                    worstPolar =
                        std::max(worstPolar, former.UVDistance(&T.positions[3 * (size_t)id], mine));
                } else {
                    if (f != last) {
                        last = f;
                        ASSERT_TRUE(bfr.InitFaceVaryingSurface(f, &s, 0));
                        patch.resize(2 * (size_t)s.GetNumPatchPoints());
                        s.PreparePatchPoints(ch.values.data(),
                                             Bfr::Surface<double>::PointDescriptor(2, ch.width),
                                             patch.data(), 2);
                    }
                    double Q[2];
                    s.Evaluate(uv, patch.data(), 2, Q);
                    worstBfr = std::max(worstBfr, Dist(Q, mine, 2));
                }
                pairs[{id, {std::round(mine[0] * 1e9), std::round(mine[1] * 1e9)}}] = uvId;
            });
        std::printf(
            "%s: %zu uvs for %zu points, %d polar faces, |uv - Bfr fvar| %.1e, "
            "|uv - former patches| %.1e\n",
            path, T.uvs.size() / 2, T.positions.size() / 3, polar, worstBfr, worstPolar);
        EXPECT_LE(worstBfr, 1e-12);
        EXPECT_LE(worstPolar, 1e-9);
        EXPECT_EQ(pairs.size(), T.uvs.size() / 2);
    }
}

// OpenSubdiv 3.5.0's Bfr crashes making the surfaces of faces at a valence-2
// interior vertex (catmark_val2_interior crashed polar_refine --tessellate
// about one run in two): those faces go through Far's patches. The result is
// as watertight as the control mesh (open edges R x its open edges, its Euler
// characteristic), every run.
TEST(SurfaceTessellation, Valence2InteriorFacesGoThroughFarPatches) {
    ControlMesh m = test::LoadShape("catmark_val2_interior.obj");
    PolarRefiner r(m);
    auto control = EdgeUses(m.faceSizes, m.faceVertices);
    std::map<int, int> valence;
    for (auto const& e : control)
        valence[e.first.first] += 1, valence[e.first.second] += 1;
    std::vector<char> interior(m.numVertices, 1);
    for (auto const& e : control)
        if (e.second == 1)
            interior[e.first.first] = interior[e.first.second] = 0;
    int expected = 0;
    size_t o = 0;
    for (int s : m.faceSizes) {
        bool val2 = false;
        for (int k = 0; k < s; ++k)
            val2 |= valence[m.faceVertices[o + k]] == 2 && interior[m.faceVertices[o + k]];
        expected += val2;
        o += s;
    }
    ASSERT_GT(expected, 0);
    for (int run = 0; run < 3; ++run) {
        SurfaceTessellation T = Tessellate(r, 4);
        EXPECT_EQ(T.numPatchFaces, expected);
        int open = 0, controlOpen = 0;
        for (auto const& e : EdgeUses(T.faceSizes, T.faceVertices)) {
            EXPECT_LE(e.second, 2);
            open += e.second == 1;
        }
        for (auto const& e : control)
            controlOpen += e.second == 1;
        EXPECT_EQ(open, 4 * controlOpen);
        EXPECT_EQ(Euler((int)T.positions.size() / 3, T.faceSizes, T.faceVertices),
                  Euler(m.numVertices, m.faceSizes, m.faceVertices));
    }
}
