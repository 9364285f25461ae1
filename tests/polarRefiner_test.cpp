//
// Tests of the refiner stage (far_polar/polarRefiner.h): polar detection, one
// C^2PS step against rules (1)-(3) written out independently, agreement with
// OpenSubdiv Far away from the poles, topology across levels, and the
// eigencoefficient scaling of Lemma 5.
//
#include "far_polar/polarRefiner.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"
#include "far_polar/primvarRefiner.h"

#include "farReference.h"
#include "shapeCatalog.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace far_polar;
using namespace far_polar::test;

namespace {

double cosT(double t) {
    return std::cos(2.0 * M_PI * t);
}

ControlMesh WavyCap(int n, unsigned seed, int rings = 4) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    ControlMesh m = PolarCap(n, rings, [](double r, double t) {
        return 0.2 * r * r + 0.1 * r * std::cos(2 * t) + 0.05 * std::sin(3 * t) * r;
    });
    for (double& x : m.positions)
        x += u(rng);
    return m;
}

std::array<double, 3> at(std::vector<double> const& p, int v) {
    return {p[3 * v], p[3 * v + 1], p[3 * v + 2]};
}

// Rules (1)-(3) and eq. (5) of the paper, written out densely.
struct Expected {
    std::array<double, 3> pole{};
    std::vector<std::array<double, 3>> link1, link2;
};

Expected ApplyRulesDensely(std::vector<double> const& P, PolarConfig const& cfg, bool uniform) {
    int n = cfg.GetValence();
    Expected e;
    auto q00 = at(P, cfg.pole);
    auto q1 = [&](int h) { return at(P, cfg.link1[((h % n) + n) % n]); };
    auto q2 = [&](int h) { return at(P, cfg.link2[((h % n) + n) % n]); };
    for (int c = 0; c < 3; ++c) {
        e.pole[c] = 0.75 * q00[c];
        for (int h = 0; h < n; ++h)
            e.pole[c] += q1(h)[c] / (4.0 * n);
    }
    e.link1.resize(2 * n);
    e.link2.resize(2 * n);
    for (int j = 0; j < 2 * n; ++j) {
        int h0 = j / 2;
        for (int c = 0; c < 3; ++c) {
            double b = 0.5 * q00[c], d = 0.0;
            for (int h = 0; h < n; ++h) {
                double g = h - 0.5 * j;
                b += (0.5 + cosT(g / n) + 0.5 * cosT(2 * g / n)) / n * q1(h)[c];
                d += -cosT(g / n) / (6.0 * n) * q1(h)[c];
            }
            e.link1[j][c] = b;
            // eq. (5)
            double t1 = j % 2 == 0 ? (q1(h0 - 1)[c] + 6 * q1(h0)[c] + q1(h0 + 1)[c]) / 8.0
                                   : (q1(h0)[c] + q1(h0 + 1)[c]) / 2.0;
            double t2 = j % 2 == 0 ? (q2(h0 - 1)[c] + 6 * q2(h0)[c] + q2(h0 + 1)[c]) / 8.0
                                   : (q2(h0)[c] + q2(h0 + 1)[c]) / 2.0;
            e.link2[j][c] = uniform ? q00[c] / 8.0 + 6.0 / 8.0 * t1 + t2 / 8.0
                                    : 11.0 / 12.0 * t1 + t2 / 12.0 + d;
        }
    }
    return e;
}

void ExpectNear3(std::array<double, 3> const& a, std::array<double, 3> const& b, double tol,
                 std::string const& what) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(a[c], b[c], tol) << what << " coordinate " << c;
}

// Build a ControlMesh from a refined level, to run detection/validation on it.
ControlMesh LevelMesh(PolarRefiner const& r, int m, std::vector<double> const& pos) {
    internal::PolarLevel const& L = r.GetLevelData(m);
    ControlMesh cm;
    cm.numVertices = L.numVertices;
    cm.faceSizes = L.faceSizes;
    cm.faceVertices = L.faceVertices;
    cm.positions = pos;
    cm.creaseVertexPairs = L.creaseVertexPairs;
    cm.creaseSharpness = L.creaseSharpness;
    cm.cornerVertices = L.cornerVertices;
    cm.cornerSharpness = L.cornerSharpness;
    cm.name = "level" + std::to_string(m);
    return cm;
}

}  // namespace

TEST(PolarDetection, FindsTheBishopsPolesAndRejectsItsCreasedFans) {
    // The bishop has five triangle fans: 548, 813, 838 (valence 24) are polar;
    // 844 (valence 20) and 846 (valence 16) are crossed by sharpness-6 creases
    // and each lies in the other's 1-link, so they are not polar configurations
    // and refine by Catmull-Clark.
    PolarRefiner r(Shape("catmark_bishop.obj"));
    std::vector<int> poles;
    for (PolarConfig const& c : r.GetLevelData(0).poles) {
        poles.push_back(c.pole);
        EXPECT_EQ(c.GetValence(), 24);
    }
    EXPECT_EQ(poles, (std::vector<int>{548, 813, 838}));
    int fans = 0;
    for (PoleCandidate const& c : r.GetCandidates()) {
        if (c.accepted)
            continue;
        EXPECT_FALSE(c.reason.empty());
        if (c.vertex == 844 || c.vertex == 846) {
            ++fans;
            EXPECT_EQ(c.valence, c.vertex == 844 ? 20 : 16);
            EXPECT_EQ(c.reason, "crease tag on a fan edge");
        }
    }
    EXPECT_EQ(fans, 2);
}

TEST(PolarDetection, OrdersTheLinksByTheFanWinding) {
    ControlMesh m = FlatCap(7);
    PolarRefiner r(m);
    ASSERT_EQ(r.GetNumPoles(), 1);
    PolarConfig const& c = r.GetLevelData(0).poles[0];
    EXPECT_EQ(c.pole, 0);
    // FlatCap's ring 1 is 1..7 counter-clockwise, ring 2 is 8..14 radially outside.
    int start = c.link1[0] - 1;
    for (int h = 0; h < 7; ++h) {
        EXPECT_EQ(c.link1[h], 1 + (start + h) % 7);
        EXPECT_EQ(c.link2[h], 8 + (start + h) % 7);
    }
}

TEST(PolarDetection, RejectsNonPolarFansWithReasons) {
    // Every vertex of an all-triangle mesh is a candidate; none is polar.
    PolarRefiner tris(Shape("catmark_smoothtris0.obj"));
    EXPECT_EQ(tris.GetNumPoles(), 0);
    ASSERT_FALSE(tris.GetCandidates().empty());
    for (PoleCandidate const& c : tris.GetCandidates()) {
        EXPECT_FALSE(c.accepted);
        EXPECT_NE(c.reason.find("1-link vertex"), std::string::npos) << c.reason;
    }
    // Below the minimum valence.
    PolarRefiner::Options o;
    o.minValence = 8;
    PolarRefiner low(FlatCap(5), o);
    ASSERT_EQ(low.GetCandidates().size(), 1u);
    EXPECT_EQ(low.GetCandidates()[0].reason, "valence 5 is below the minimum polar valence 8");
    // A crease on a fan edge.
    ControlMesh creased = FlatCap(6);
    creased.creaseVertexPairs = {0, 1};
    creased.creaseSharpness = {2.0f};
    PolarRefiner cr(creased);
    EXPECT_EQ(cr.GetNumPoles(), 0);
    EXPECT_EQ(cr.GetCandidates()[0].reason, "crease tag on a fan edge");
    // Only one ring: the 2-link does not exist.
    PolarRefiner one(FlatCap(6, 1));
    EXPECT_EQ(one.GetNumPoles(), 0);
    EXPECT_FALSE(one.GetCandidates()[0].accepted);
}

TEST(C2psStep, MatchesRules1To3OnAPolarCap) {
    for (CatalogShape const& cap : ShapeCatalog::Get().CapsByValence()) {
        int n = cap.valence;
        for (bool uniform : {true, false}) {
            ControlMesh m = WavyCap(n, 17u + n);
            PolarRefiner::Options o;
            o.uniformFirstStep = uniform;
            PolarRefiner r(m, o);
            ASSERT_EQ(r.GetNumPoles(), 1);
            r.RefineUniform(2);
            for (int lvl = 0; lvl < 2; ++lvl) {
                std::vector<double> P = RefinePositions(r, m.positions, lvl);
                std::vector<double> Q = RefinePositions(r, m.positions, lvl + 1);
                PolarConfig const& cfg = r.GetLevelData(lvl).poles[0];
                PolarConfig const& nc = r.GetLevelData(lvl + 1).poles[0];
                Expected e = ApplyRulesDensely(P, cfg, uniform && lvl == 0);
                std::string tag = "n=" + std::to_string(n) + " level " + std::to_string(lvl + 1);
                ExpectNear3(at(Q, nc.pole), e.pole, 1e-12, tag + " pole");
                ASSERT_EQ(nc.GetValence(), 2 * cfg.GetValence());
                for (int j = 0; j < nc.GetValence(); ++j) {
                    ExpectNear3(at(Q, nc.link1[j]), e.link1[j], 1e-12, tag + " 1-link");
                    ExpectNear3(at(Q, nc.link2[j]), e.link2[j], 1e-12, tag + " 2-link");
                }
            }
        }
    }
}

TEST(C2psStep, VerticesOutsideThe2LinksEqualFarOnMeshesWithPoles) {
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
        PolarRefiner r(m);
        ASSERT_GT(r.GetNumPoles(), 0);
        r.RefineUniform(1);
        std::vector<double> ours = RefinePositions(r, m.positions, 1);
        FarResult far = FarRefine(m, 1);
        ASSERT_EQ(ours.size(), far.positions[1].size());  // same numbering: Far refines level 0
        std::vector<uint8_t> polar(r.GetLevelData(1).numVertices, 0);
        for (PolarConfig const& c : r.GetLevelData(1).poles) {
            polar[c.pole] = 1;
            for (int v : c.link1)
                polar[v] = 1;
            for (int v : c.link2)
                polar[v] = 1;
        }
        int compared = 0;
        double worst = 0.0;
        for (int v = 0; v < r.GetLevelData(1).numVertices; ++v) {
            if (polar[v])
                continue;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::fabs(ours[3 * v + c] - far.positions[1][3 * v + c]));
            ++compared;
        }
        if (shape.name == "catmark_bishop.obj") {
            EXPECT_GT(compared, 3000);
        }
        EXPECT_GT(compared, 0);
        EXPECT_LE(worst, 1e-12);
    }
}

TEST(C2psStep, MeshesWithoutPolesRefineAsFarAtEveryLevel) {
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithoutPoles()) {
        std::string const& name = shape.name;
        ControlMesh const& m = shape.mesh;
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 0) << name;
        int levels = name == "catmark_car.obj" ? 2 : 3;
        r.RefineUniform(levels);
        FarResult far = FarRefine(m, levels);
        for (int l = 1; l <= levels; ++l) {
            std::vector<double> ours = RefinePositions(r, m.positions, l);
            ASSERT_EQ(ours.size(), far.positions[l].size()) << name << " level " << l;
            EXPECT_EQ(r.GetLevelData(l).GetNumFaces(), far.numFaces[l]) << name;
            EXPECT_LE(PointSetDistance(ours, far.positions[l]), 1e-12) << name << " level " << l;
            EXPECT_LE(PointSetDistance(far.positions[l], ours), 1e-12) << name << " level " << l;
        }
    }
}

TEST(C2psStep, CatmarkSchemeIsFarOnMeshesWithPoles) {
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
        PolarRefiner::Options o;
        o.scheme = PolarRefiner::Scheme::Catmark;
        PolarRefiner r(m, o);
        EXPECT_EQ(r.GetNumPoles(), 0);
        r.RefineUniform(2);
        FarResult far = FarRefine(m, 2);
        std::vector<double> ours = RefinePositions(r, m.positions, 2);
        EXPECT_LE(PointSetDistance(ours, far.positions[2]), 1e-12);
        EXPECT_LE(PointSetDistance(far.positions[2], ours), 1e-12);
    }
}

TEST(C2psStep, BishopNonPolarVerticesMatchFarAtLevel3) {
    // A level-3 vertex none of whose stencil history passes through a polar
    // row (pole, 1-link, 2-link, moments) must be a Far Catmull-Clark point.
    ControlMesh m = Shape("catmark_bishop.obj");
    PolarRefiner r(m);
    r.RefineUniform(3);
    std::vector<uint8_t> touched(r.GetLevelData(0).GetExtendedSize(), 0);
    for (int i = r.GetLevelData(0).numVertices; i < (int)touched.size(); ++i)
        touched[i] = 1;
    for (int l = 0; l < 3; ++l) {
        SparseRows const& op = r.GetLevelOperator(l);
        internal::PolarLevel const& next = r.GetLevelData(l + 1);
        std::vector<uint8_t> t(next.GetExtendedSize(), 0);
        for (int row = 0; row < op.GetNumRows(); ++row)
            for (int k = op.offsets[row]; k < op.offsets[row + 1]; ++k)
                t[row] |= touched[op.indices[k]];
        for (PolarConfig const& c : next.poles) {
            t[c.pole] = 1;
            for (int v : c.link1)
                t[v] = 1;
            for (int v : c.link2)
                t[v] = 1;
        }
        touched.swap(t);
    }
    std::vector<double> ours = RefinePositions(r, m.positions, 3);
    FarResult far = FarRefine(m, 3);
    PointIndex index(far.positions[3], 1e-7);
    int compared = 0, touchedCount = 0;
    double worst = 0.0;
    for (int v = 0; v < r.GetLevelData(3).numVertices; ++v) {
        if (touched[v]) {
            ++touchedCount;
            continue;
        }
        worst = std::max(worst, index.Nearest(&ours[3 * v]));
        ++compared;
    }
    EXPECT_GT(compared, 40000);
    EXPECT_GT(touchedCount, 1000);
    EXPECT_LE(worst, 1e-12);
}

TEST(C2psTopology, ValenceDoublesAndTheConfigurationStaysPolar) {
    ControlMesh m = Shape("catmark_pole8.obj");
    PolarRefiner r(m);
    ASSERT_EQ(r.GetNumPoles(), 1);
    r.RefineUniform(6);
    for (int l = 0; l <= 6; ++l) {
        internal::PolarLevel const& L = r.GetLevelData(l);
        ASSERT_EQ(L.poles.size(), 1u);
        PolarConfig const& c = L.poles[0];
        EXPECT_EQ(c.GetValence(), 8 << l);
        // counts: pole8 is an 8-fan and one ring of 8 quads
        int n = 8 << l;
        int rings = (1 << l);  // quad rings between the 1-link and the boundary
        EXPECT_EQ(L.GetNumFaces(), n + n * (2 * rings - 1)) << "level " << l;
        EXPECT_EQ(L.numVertices, 1 + n * 2 * rings) << "level " << l;
        int tris = 0;
        for (uint8_t t : L.poleTriangle)
            tris += t;
        EXPECT_EQ(tris, n);
        // orientation: fan triangle j is wound (pole, link1[j], link1[j+1])
        for (int j = 0; j < n; ++j) {
            int f = c.fanFaces[j];
            int base = 0;
            for (int k = 0; k < f; ++k)
                base += L.faceSizes[k];
            ASSERT_EQ(L.faceSizes[f], 3);
            std::vector<int> fv(L.faceVertices.begin() + base, L.faceVertices.begin() + base + 3);
            std::rotate(fv.begin(), std::find(fv.begin(), fv.end(), c.pole), fv.end());
            EXPECT_EQ(fv, (std::vector<int>{c.pole, c.link1[j], c.link1[(j + 1) % n]}));
        }
        // Re-detect on the refined mesh: manifold, consistently oriented, and polar
        // with the same links (the carried configuration is what detection finds).
        ControlMesh lm = LevelMesh(r, l, RefinePositions(r, m.positions, l));
        EXPECT_NO_THROW(ValidateControlMesh(lm));
        PolarRefiner again(lm);
        ASSERT_EQ(again.GetNumPoles(), 1) << "level " << l;
        PolarConfig const& d = again.GetLevelData(0).poles[0];
        EXPECT_EQ(d.pole, c.pole);
        auto sorted = [](std::vector<int> v) {
            std::sort(v.begin(), v.end());
            return v;
        };
        EXPECT_EQ(sorted(d.link1), sorted(c.link1));
        EXPECT_EQ(sorted(d.link2), sorted(c.link2));
    }
}

TEST(C2psStep, EigencoefficientsScaleAsInLemma5) {
    // p0 is invariant; p1, p2 halve; p3, p4, p5 quarter at every step
    // (the first step included: uniform first step only changes the 2-link).
    ControlMesh m = WavyCap(9, 3u, 5);
    PolarRefiner r(m);
    r.RefineUniform(5);
    std::vector<double> P0 = RefinePositions(r, m.positions, 0);
    auto jetAt = [&](int l) {
        std::vector<double> P = RefinePositions(r, m.positions, l);
        PolarConfig const& c = r.GetLevelData(l).poles[0];
        std::vector<double> link;
        for (int v : c.link1)
            link.insert(link.end(), {P[3 * v], P[3 * v + 1], P[3 * v + 2]});
        return PoleJet::FromLink(at(P, c.pole), link);
    };
    PoleJet j0 = jetAt(0);
    for (int l = 1; l <= 5; ++l) {
        PoleJet jl = jetAt(l);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(jl.p[0][c], j0.p[0][c], 1e-12) << "p0 level " << l;
            for (int k = 1; k <= 2; ++k)
                EXPECT_NEAR(jl.p[k][c], j0.p[k][c] / std::pow(2.0, l), 1e-12) << "p" << k;
            for (int k = 3; k <= 5; ++k)
                EXPECT_NEAR(jl.p[k][c], j0.p[k][c] / std::pow(4.0, l), 1e-12) << "p" << k;
        }
    }
}

TEST(PolarRefiner, RefusesAbsurdLevelsBeforeAllocating) {
    PolarRefiner r(Shape("catmark_bishop.obj"));
    EXPECT_THROW(r.RefineUniform(-1), Error);
    EXPECT_THROW(r.RefineUniform(13), Error);
    try {
        r.RefineUniform(11);
        FAIL() << "level 11 of the bishop should exceed 2 GiB";
    } catch (Error const& e) {
        EXPECT_NE(std::string(e.what()).find("above the limit"), std::string::npos) << e.what();
    }
    try {
        r.RefineUniform(12);  // 24 * 2^12 > 65535
        FAIL() << "level 12 of the bishop passes Far's valence limit";
    } catch (Error const& e) {
        EXPECT_NE(std::string(e.what()).find("above OpenSubdiv's valence limit of 65535"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(r.GetMaxLevel(), 0);
}

TEST(C2psStep, SdcOptionsPassThroughToFar) {
    // Boundary interpolation and the creasing method reach Far unchanged:
    // with those options, the rebuild-per-level stage matches Far's own
    // multi-level refinement (the C^2PS rows only replace the polar vertices).
    using O = OpenSubdiv::Sdc::Options;
    struct Case {
        char const* shape;
        O::VtxBoundaryInterpolation boundary;
        O::CreasingMethod creasing;
    };
    for (Case c :
         {Case{"catmark_pole8.obj", O::VTX_BOUNDARY_NONE, O::CREASE_UNIFORM},
          Case{"catmark_pole8.obj", O::VTX_BOUNDARY_EDGE_AND_CORNER, O::CREASE_UNIFORM},
          Case{"catmark_cube_creases1.obj", O::VTX_BOUNDARY_EDGE_ONLY, O::CREASE_CHAIKIN},
          Case{"catmark_torus_creases0.obj", O::VTX_BOUNDARY_EDGE_ONLY, O::CREASE_CHAIKIN}}) {
        ControlMesh m = Shape(c.shape);
        m.sdcOptions.SetVtxBoundaryInterpolation(c.boundary);
        m.sdcOptions.SetCreasingMethod(c.creasing);
        PolarRefiner::Options o;
        o.scheme = PolarRefiner::Scheme::Catmark;
        PolarRefiner r(m, o);
        r.RefineUniform(3);
        FarResult far = FarRefine(m, 3);
        std::vector<double> ours = RefinePositions(r, m.positions, 3);
        ASSERT_EQ(ours.size(), far.positions[3].size());
        EXPECT_LE(PointSetDistance(ours, far.positions[3]), 1e-12) << c.shape;
        EXPECT_LE(PointSetDistance(far.positions[3], ours), 1e-12) << c.shape;
    }
}

TEST(C2psStep, BoundaryInterpolationPassesThroughOnMeshesWithBoundaries) {
    // Every boundary rule reaches Far unchanged on every mesh with a boundary
    // (Catmark scheme: the stage is Far's refinement, level by level).
    using O = OpenSubdiv::Sdc::Options;
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithBoundaries()) {
        EXPECT_FALSE(shape.closed) << shape.name;
        for (O::VtxBoundaryInterpolation boundary :
             {O::VTX_BOUNDARY_NONE, O::VTX_BOUNDARY_EDGE_ONLY, O::VTX_BOUNDARY_EDGE_AND_CORNER}) {
            SCOPED_TRACE(shape.name + " boundary interpolation " + std::to_string(int(boundary)));
            ControlMesh m = shape.mesh;
            m.sdcOptions.SetVtxBoundaryInterpolation(boundary);
            PolarRefiner::Options o;
            o.scheme = PolarRefiner::Scheme::Catmark;
            PolarRefiner r(m, o);
            r.RefineUniform(2);
            FarResult far = FarRefine(m, 2);
            std::vector<double> ours = RefinePositions(r, m.positions, 2);
            ASSERT_EQ(ours.size(), far.positions[2].size());
            EXPECT_LE(PointSetDistance(ours, far.positions[2]), 1e-12);
            EXPECT_LE(PointSetDistance(far.positions[2], ours), 1e-12);
        }
    }
}

// Without configurations every level comes from a multi-level Far refiner:
// the control mesh's own when refined at once, a new one when a later call
// goes deeper. Both give the same levels (also where a rebuild from faces
// would differ: faces that repeat a vertex).
TEST(C2psStep, MeshesWithoutPolesRefinedLevelByLevelEqualAllAtOnce) {
    for (char const* name : {"catmark_car.obj", "catmark_nonman_edges.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh m = LoadShape(name);
        PolarRefiner once(m), steps(m);
        once.RefineUniform(3);
        for (int lv = 1; lv <= 3; ++lv)
            steps.RefineUniform(lv);
        for (int lv = 0; lv < 3; ++lv) {
            EXPECT_EQ(steps.GetLevelOperator(lv).indices, once.GetLevelOperator(lv).indices);
            EXPECT_EQ(steps.GetLevelOperator(lv).weights, once.GetLevelOperator(lv).weights);
            EXPECT_EQ(steps.GetLevelData(lv + 1).faceVertices, once.GetLevelData(lv + 1).faceVertices);
        }
    }
}
