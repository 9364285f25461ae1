//
// far_polar tests -- PolarSurfaceFactory and Surface<REAL> (Bfr's interface):
// identical to Bfr on the faces away from the poles, the C^2PS limit in Bfr's
// parameterization on the polar faces (against the vertex limits of
// CreateLimitRows, finite differences of its own positions and derivatives,
// the pole's closed form, continuity with Bfr's neighbours), stencils against
// evaluation, and Bfr::Tessellation on the surfaces.
//
#include "farReference.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/ptexLimitEvaluator.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/tessellation.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTableFactory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <vector>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;
using Vec = std::array<double, 3>;

using test::MeshSize;

double Norm(double const* a) {
    return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

double Dist(double const* a, double const* b) {
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return Norm(d);
}

// A face's surface with its patch points, evaluated in double.
struct Evaluated {
    Surface<double> s;
    std::vector<double> pp;
    void Prepare(std::vector<double> const& mesh) {
        pp.resize(3 * (size_t)s.GetNumPatchPoints());
        s.PreparePatchPoints(mesh.data(), 3, pp.data(), 3);
    }
    void Eval(double u, double v, double* P, double* D = nullptr) const {
        double uv[2] = {u, v};
        if (!D)
            s.Evaluate(uv, pp.data(), 3, P);
        else
            s.Evaluate(uv, pp.data(), 3, P, D, D + 3, D + 6, D + 9, D + 12);
    }
};

// A random point of a face in its parameterization: (sub-face, normalized
// coordinates) kept inside [lo, 1 - lo]^2, off the pole corner's diagonal.
struct Sample {
    double uv[2];
    int sub;
};

Sample RandomSample(Bfr::Parameterization const& param, std::mt19937& rng, double lo) {
    std::uniform_real_distribution<double> U(lo, 1.0 - lo);
    Sample S;
    double st[2];
    do {
        st[0] = U(rng), st[1] = U(rng);
    } while (std::fabs(st[0] - st[1]) < 0.02);
    S.sub = 0;
    if (param.HasSubFaces()) {
        S.sub = std::uniform_int_distribution<int>(0, param.GetFaceSize() - 1)(rng);
        param.ConvertNormalizedSubFaceToCoord(S.sub, st, S.uv);
    } else {
        S.uv[0] = st[0], S.uv[1] = st[1];
    }
    return S;
}

TEST(PolarSurface, FacesAwayFromPolesEqualBfrExactly) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj", "finger_tips.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        auto far = test::FarRefiner(mesh, 0);
        Bfr::RefinerSurfaceFactory<> bfr(*far);
        std::mt19937 rng(7);
        int faces = 0;
        double worst = 0.0;
        for (int f = 0; f < factory.GetNumFaces(); ++f) {
            if (factory.IsFacePolar(f))
                continue;
            Evaluated a;
            Bfr::Surface<double> b;
            ASSERT_EQ(factory.InitVertexSurface(f, &a.s), bfr.InitVertexSurface(f, &b));
            if (!b.IsValid())
                continue;
            ++faces;
            a.Prepare(mesh.positions);
            std::vector<double> bp(3 * (size_t)b.GetNumPatchPoints());
            b.PreparePatchPoints(mesh.positions.data(), 3, bp.data(), 3);
            ASSERT_EQ(a.s.GetNumControlPoints(), b.GetNumControlPoints());
            for (int i = 0; i < 4; ++i) {
                Sample S = RandomSample(b.GetParameterization(), rng, 0.0);
                double D[15], E[15], P[3], Q[3];
                a.Eval(S.uv[0], S.uv[1], P, D);
                b.Evaluate(S.uv, bp.data(), 3, Q, E, E + 3, E + 6, E + 9, E + 12);
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::fabs(P[c] - Q[c]));
                for (int c = 0; c < 15; ++c)
                    worst = std::max(worst, std::fabs(D[c] - E[c]));
            }
        }
        EXPECT_GT(faces, 0);
        EXPECT_EQ(worst, 0.0);
    }
}

// Ptex (face, u, v) -> (control face, Bfr uv).
struct PtexToBfr {
    std::vector<int> face, sub;
    explicit PtexToBfr(PolarSurfaceFactory const& f) {
        for (int i = 0; i < f.GetNumFaces(); ++i) {
            int n = f.GetFaceParameterization(i).GetFaceSize();
            for (int k = 0; k < (n == 4 ? 1 : n); ++k)
                face.push_back(i), sub.push_back(n == 4 ? -1 : k);
        }
    }
    void Convert(PolarSurfaceFactory const& f, PtexLocation const& L, int* fc, double uv[2]) const {
        *fc = face[L.face];
        double st[2] = {L.u, L.v};
        if (sub[L.face] < 0)
            uv[0] = st[0], uv[1] = st[1];
        else
            f.GetFaceParameterization(*fc).ConvertNormalizedSubFaceToCoord(sub[L.face], st, uv);
    }
};

TEST(PolarSurface, PolarFacesEqualVertexLimitsAtLevel3) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj", "catmark_pole64.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        int L = 3;
        refiner.RefineUniform(L);
        // Far's patches on the 1-2 quads of a pole with an irregular 2-link
        // (the bishop) isolate to level 4: the level-3 vertices then lie on
        // regular patches, off the Gregory end caps at the irregular vertex.
        PolarSurfaceFactory factory(refiner,
                                    PolarSurfaceFactory::Options().SetApproxLevelSmooth(4));
        auto table = PolarPatchTableFactory::Create(refiner);
        std::vector<PtexLocation> loc = ComputeVertexLocations(refiner, *table, L);
        VertexLimits lim =
            EvaluateLimits(CreateLimitRows(refiner, L), RefineExtended(refiner, mesh.positions, L));
        PtexToBfr conv(factory);
        std::vector<Evaluated> surf(factory.GetNumFaces());
        std::vector<char> ready(surf.size(), 0);
        double worst = 0.0;
        int count = 0;
        for (size_t v = 0; v < loc.size(); ++v) {
            int f;
            double uv[2];
            conv.Convert(factory, loc[v], &f, uv);
            if (!factory.IsFacePolar(f) || lim.kind[v] == LimitKind::Catmark)
                continue;  // Catmull-Clark limit masks: Bfr's, tested above
            if (!ready[f]) {
                ASSERT_TRUE(factory.InitVertexSurface(f, &surf[f].s));
                surf[f].Prepare(mesh.positions);
                ready[f] = 1;
            }
            double P[3];
            surf[f].Eval(uv[0], uv[1], P);
            worst = std::max(worst, Dist(P, &lim.position[3 * v]));
            ++count;
        }
        EXPECT_GT(count, 100);
        EXPECT_LE(worst, 1e-12 * MeshSize(mesh));
        std::printf("%s: %d level-%d vertices on polar faces, max |P - limit| = %.2e of the size\n",
                    name, count, L, worst / MeshSize(mesh));
    }
}

// Central differences of P -> (Du, Dv) and of (Du, Dv) -> (Duu, Duv, Dvv) at
// random points of every polar face, pole corners included.
TEST(PolarSurface, DerivativesMatchFiniteDifferencesOnEveryPolarFace) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj", "catmark_pole64.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        auto table = PolarPatchTableFactory::Create(refiner);
        Far::PtexIndices ptex(*test::FarRefiner(mesh, 0));
        std::vector<int> ptexOf(factory.GetNumFaces());
        for (int f = 0; f < factory.GetNumFaces(); ++f)
            ptexOf[f] = ptex.GetFaceId(f);
        std::mt19937 rng(11);
        double worst1 = 0.0, worst2 = 0.0;
        int faces = 0;
        for (int f = 0; f < factory.GetNumFaces(); ++f) {
            // Polar faces but for the 1-2 quads of a pole with an irregular
            // 2-link: those are Far's patches over C^2PS level-1 points, with
            // Far's end caps at the irregular vertex (not C^2 there; Bfr's own
            // faces of the bishop differ from their finite differences by 1e-2).
            if (!factory.IsFacePolar(f) ||
                far_polar::internal::PolarPatchTableAccess::GetPtexRegions(*table)[ptexOf[f]]
                        .kind == 3)
                continue;
            ++faces;
            Evaluated a;
            ASSERT_TRUE(factory.InitVertexSurface(f, &a.s));
            ASSERT_TRUE(a.s.IsPolar());
            a.Prepare(mesh.positions);
            for (int i = 0; i < 6; ++i) {
                // Some points close to the face's corners (the pole's among them).
                Sample S = RandomSample(a.s.GetParameterization(), rng, i < 2 ? 0.01 : 0.03);
                // Five-point central differences (error O(h^4)); h well inside
                // the sub-face, away from its edges and the corner's diagonal.
                double h = 1e-4;
                double P[3], D[15];
                a.Eval(S.uv[0], S.uv[1], P, D);
                for (int dir = 0; dir < 2; ++dir) {
                    double fd[3] = {0, 0, 0}, fdd[6] = {0, 0, 0, 0, 0, 0};
                    double const c5[4] = {1.0, -8.0, 8.0, -1.0}, o5[4] = {-2, -1, 1, 2};
                    for (int q = 0; q < 4; ++q) {
                        double Pq[3], Dq[15];
                        a.Eval(S.uv[0] + (dir == 0 ? o5[q] * h : 0.0),
                               S.uv[1] + (dir == 1 ? o5[q] * h : 0.0), Pq, Dq);
                        for (int c = 0; c < 3; ++c) {
                            fd[c] += c5[q] * Pq[c] / (12 * h);
                            // d/du of (Du, Dv) = (Duu, Duv); d/dv of it = (Duv, Dvv)
                            fdd[c] += c5[q] * Dq[c] / (12 * h);
                            fdd[3 + c] += c5[q] * Dq[3 + c] / (12 * h);
                        }
                    }
                    double const* d1 = D + 3 * dir;
                    double const* d2a = D + (dir == 0 ? 6 : 9);
                    double const* d2b = D + (dir == 0 ? 9 : 12);
                    double s1 = Norm(D) + Norm(D + 3);
                    double s2 = Norm(D + 6) + Norm(D + 9) + Norm(D + 12) + s1;
                    worst1 = std::max(worst1, Dist(fd, d1) / s1);
                    worst2 = std::max(worst2, std::max(Dist(fdd, d2a), Dist(fdd + 3, d2b)) / s2);
                }
            }
        }
        EXPECT_GT(faces, 0);
        EXPECT_LE(worst1, 1e-6);
        EXPECT_LE(worst2, 1e-6);
        std::printf("%s: %d polar faces, finite differences: first %.2e, second %.2e (relative)\n",
                    name, faces, worst1, worst2);
    }
}

TEST(PolarSurface, PoleIsClosedFormLimitPointAndNormal) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj", "catmark_pole64.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        std::vector<PoleJet> jets = ComputePoleJets(refiner, mesh.positions);
        auto const& L0 = refiner.GetLevelData(0);
        double worstP = 0.0, worstN = 0.0;
        int corners = 0;
        size_t o = 0;
        for (int f = 0; f < L0.GetNumFaces(); o += L0.faceSizes[f], ++f) {
            for (int p = 0; p < (int)L0.poles.size(); ++p)
                for (int k = 0; k < L0.faceSizes[f]; ++k) {
                    if (L0.faceVertices[o + k] != L0.poles[p].pole)
                        continue;
                    Evaluated a;
                    ASSERT_TRUE(factory.InitVertexSurface(f, &a.s));
                    ASSERT_TRUE(a.s.IsPolar());
                    a.Prepare(mesh.positions);
                    double uv[2], P[3], D[15];
                    a.s.GetParameterization().GetVertexCoord(k, uv);
                    a.Eval(uv[0], uv[1], P, D);
                    double n[3] = {D[1] * D[5] - D[2] * D[4], D[2] * D[3] - D[0] * D[5],
                                   D[0] * D[4] - D[1] * D[3]};
                    double len = Norm(n);
                    ASSERT_GT(len, 0.0);
                    double dot = 0.0;
                    for (int c = 0; c < 3; ++c)
                        dot += n[c] / len * jets[p].normal[c];
                    worstP = std::max(worstP, Dist(P, jets[p].limit.data()));
                    worstN = std::max(worstN, 1.0 - dot);
                    ++corners;
                }
        }
        EXPECT_GT(corners, 0);
        EXPECT_LE(worstP, 1e-14 * MeshSize(mesh));
        EXPECT_LE(worstN, 1e-10);
        std::printf("%s: %d pole corners, |P - eq. 32| %.2e of the size, 1 - n.normal %.2e\n", name,
                    corners, worstP / MeshSize(mesh), worstN);
    }
}

// Duv at the pole (where the corner's parameterization is singular) is its
// one-sided limit along the corner's edge v = 0: it equals the slope at u = 0
// of Dv(u, 0) evaluated off the pole, and eq. (32)'s closed form in the
// face's Bfr coordinates, 4 pi / (2n) (p5 cos 2 theta_h - p4 sin 2 theta_h),
// up to the end cap's O((2 pi / N)^2). The globe is bent (x += 0.3 y^2,
// y += 0.3 x^2) so that its poles are not rotationally symmetric (p4, p5 != 0);
// the bishop's poles are (Duv = 0 there), catmark_pole64's nearly.
TEST(PolarSurface, PoleDuvIsTheOneSidedLimitAlongTheFirstEdge) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj", "catmark_pole64.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        if (std::string(name) == "globe.obj")
            for (int v = 0; v < mesh.numVertices; ++v) {
                double* x = &mesh.positions[3 * v];
                double x0 = x[0];
                x[0] += 0.3 * x[1] * x[1];
                x[1] += 0.3 * x0 * x0;
            }
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        std::vector<PoleJet> jets = ComputePoleJets(refiner, mesh.positions);
        auto const& L0 = refiner.GetLevelData(0);
        double worstLimit = 0.0, worstJet = 0.0, largest = 0.0;
        int corners = 0;
        for (int p = 0; p < (int)L0.poles.size(); ++p) {
            PolarConfig const& cfg = L0.poles[p];
            int n = cfg.GetValence();
            for (int hs = 0; hs < n; ++hs) {
                int f = cfg.fanFaces[hs];
                Evaluated a;
                ASSERT_TRUE(factory.InitVertexSurface(f, &a.s));
                a.Prepare(mesh.positions);
                Bfr::Parameterization param = a.s.GetParameterization();
                int k = 0;
                while (refiner.GetLevel(0).GetFaceVertices(f)[k] != cfg.pole)
                    ++k;
                // Dv(u, 0) = P_t c / u is a quadratic in u on the patch at the
                // pole (P_t cubic in s = c u, zero at s = 0): its slope at 0 from
                // three points of normalized u = d, 2d, 3d (inside that patch).
                double uv[2], P[3], D0[15], Dq[3][15], d = 5e-3;
                double st0[2] = {0.0, 0.0};
                param.ConvertNormalizedSubFaceToCoord(k, st0, uv);
                a.Eval(uv[0], uv[1], P, D0);
                for (int i = 0; i < 3; ++i) {
                    double st[2] = {(i + 1) * d, 0.0};
                    param.ConvertNormalizedSubFaceToCoord(k, st, uv);
                    a.Eval(uv[0], uv[1], P, Dq[i]);
                }
                double theta = 2.0 * M_PI * hs / n;
                double scale = 0.0;
                for (int c = 0; c < 3; ++c)
                    scale = std::max({scale, std::fabs(D0[c]), std::fabs(D0[3 + c])});
                for (int c = 0; c < 3; ++c) {
                    // d/du of Bfr's coordinate = 2 d/du of the normalized one
                    double limit = 2.0 *
                                   (-5.0 * Dq[0][3 + c] + 8.0 * Dq[1][3 + c] - 3.0 * Dq[2][3 + c]) /
                                   (2.0 * d);
                    double jet = 4.0 * M_PI / (2.0 * n) *
                                 (jets[p].p[5][c] * std::cos(2.0 * theta) -
                                  jets[p].p[4][c] * std::sin(2.0 * theta));
                    worstLimit = std::max(worstLimit, std::fabs(D0[9 + c] - limit) / scale);
                    worstJet = std::max(worstJet, std::fabs(D0[9 + c] - jet) / scale);
                    largest = std::max(largest, std::fabs(D0[9 + c]) / scale);
                }
                ++corners;
            }
        }
        EXPECT_GT(corners, 0);
        if (std::string(name) == "globe.obj") {
            EXPECT_GT(largest, 1e-2);  // a Duv that is not zero
        }
        EXPECT_LE(worstLimit, 1e-6);
        EXPECT_LE(worstJet, 1e-4);
        std::printf(
            "%s: %d pole corners, Duv vs limit along v = 0 %.2e, vs eq. 32 %.2e "
            "(of max |Du|, |Dv|; largest |Duv| %.2e)\n",
            name, corners, worstLimit, worstJet, largest);
    }
}

// The factory finds its polar faces from the topology (its patch table is
// built by the first polar Init): they are the table's ptex regions of kind != 0.
TEST(PolarSurface, PolarFacesFromTopologyAreTheTablesPolarRegions) {
    for (char const* name :
         {"globe.obj", "catmark_bishop.obj", "catmark_pole64.obj", "finger_tips.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        auto table = PolarPatchTableFactory::Create(refiner);
        Far::PtexIndices ptex(refiner.GetBaseFarRefiner());
        int polar = 0;
        for (int f = 0; f < factory.GetNumFaces(); ++f) {
            bool kind =
                internal::PolarPatchTableAccess::GetPtexRegions(*table)[ptex.GetFaceId(f)].kind !=
                0;
            EXPECT_EQ(factory.IsFacePolar(f), kind) << "face " << f;
            polar += kind;
        }
        EXPECT_GT(polar, 0);
    }
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    EXPECT_THROW(PolarSurfaceFactory(refiner, PolarSurfaceFactory::Options().SetPolarDepth(0)),
                 Error);
}

// Along every edge between a polar face and a face of Bfr's, both sides agree.
TEST(PolarSurface, PolarFacesJoinBfrFacesAcrossTheirEdges) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        auto const& L0 = refiner.GetLevelData(0);
        std::vector<size_t> first(L0.GetNumFaces() + 1, 0);
        for (int f = 0; f < L0.GetNumFaces(); ++f)
            first[f + 1] = first[f] + L0.faceSizes[f];
        // edge (a, b) -> (face, edge index)
        std::map<std::pair<int, int>, std::pair<int, int>> edges;
        for (int f = 0; f < L0.GetNumFaces(); ++f)
            for (int k = 0; k < L0.faceSizes[f]; ++k)
                edges[{L0.faceVertices[first[f] + k],
                       L0.faceVertices[first[f] + (k + 1) % L0.faceSizes[f]]}] = {f, k};
        double worst = 0.0;
        int shared = 0;
        for (auto const& e : edges) {
            auto it = edges.find({e.first.second, e.first.first});
            if (it == edges.end())
                continue;
            int f = e.second.first, g = it->second.first;
            if (!factory.IsFacePolar(f) || factory.IsFacePolar(g))
                continue;
            Evaluated a, b;
            ASSERT_TRUE(factory.InitVertexSurface(f, &a.s));
            ASSERT_TRUE(factory.InitVertexSurface(g, &b.s));
            a.Prepare(mesh.positions);
            b.Prepare(mesh.positions);
            for (double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
                double ua[2], ub[2], P[3], Q[3];
                a.s.GetParameterization().GetEdgeCoord(e.second.second, t, ua);
                b.s.GetParameterization().GetEdgeCoord(it->second.second, 1.0 - t, ub);
                a.Eval(ua[0], ua[1], P);
                b.Eval(ub[0], ub[1], Q);
                worst = std::max(worst, Dist(P, Q));
            }
            ++shared;
        }
        EXPECT_GT(shared, 0);
        EXPECT_LE(worst, 1e-13 * MeshSize(mesh));
        std::printf("%s: %d polar/Bfr edges, max gap %.2e of the size\n", name, shared,
                    worst / MeshSize(mesh));
    }
}

TEST(PolarSurface, StencilsReproduceEvaluation) {
    ControlMesh mesh = ReadObj(test::DataPath("catmark_bishop.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner);
    std::mt19937 rng(3);
    double worst = 0.0;
    for (int f = 0; f < factory.GetNumFaces(); f += 3) {
        Evaluated a;
        if (!factory.InitVertexSurface(f, &a.s))
            continue;
        a.Prepare(mesh.positions);
        int n = a.s.GetNumControlPoints();
        std::vector<double> w(6 * (size_t)n);
        Sample S = RandomSample(a.s.GetParameterization(), rng, 0.02);
        double D[18];
        a.Eval(S.uv[0], S.uv[1], D, D + 3);
        ASSERT_EQ(
            a.s.EvaluateStencil(S.uv, &w[0], &w[n], &w[2 * n], &w[3 * n], &w[4 * n], &w[5 * n]), n);
        for (int d = 0; d < 6; ++d) {
            double X[3];
            a.s.ApplyStencilFromMesh(&w[d * (size_t)n], mesh.positions.data(), 3, X);
            worst = std::max(worst, Dist(X, D + 3 * d) / (Norm(D + 3 * d) + MeshSize(mesh)));
        }
    }
    EXPECT_LE(worst, 1e-11);
    std::printf("stencils vs evaluation: %.2e (relative)\n", worst);
}

TEST(PolarSurface, FloatSurfacesFollowDouble) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner);
    std::vector<float> pf(mesh.positions.begin(), mesh.positions.end());
    double worst = 0.0;
    for (int f = 0; f < factory.GetNumFaces(); ++f) {
        std::unique_ptr<Surface<float>> s(factory.CreateVertexSurface<float>(f));
        ASSERT_TRUE(s);
        Evaluated a;
        factory.InitVertexSurface(f, &a.s);
        a.Prepare(mesh.positions);
        std::vector<float> pp(3 * (size_t)s->GetNumPatchPoints());
        s->PreparePatchPoints(pf.data(), 3, pp.data(), 3);
        float uv[2] = {0.3f, 0.2f}, P[3];
        s->Evaluate(uv, pp.data(), 3, P);
        double Q[3], Pd[3] = {P[0], P[1], P[2]};
        a.Eval(0.3f, 0.2f, Q);
        worst = std::max(worst, Dist(Pd, Q));
    }
    EXPECT_LE(worst, 1e-5 * MeshSize(mesh));
}

TEST(PolarSurface, BfrTessellationOfEveryFaceIsWatertight) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner);
    // Every face tessellated at rate 4 (Bfr::Tessellation on our
    // parameterizations); shared boundary points of neighbouring faces must
    // coincide, so welding by position leaves a closed surface: V - E + F = 2.
    std::map<std::array<long long, 3>, int> weld;
    std::set<std::pair<int, int>> edgeSet;
    long long numFacets = 0;
    double cell = 1e-9 * MeshSize(mesh);
    for (int f = 0; f < factory.GetNumFaces(); ++f) {
        Evaluated a;
        ASSERT_TRUE(factory.InitVertexSurface(f, &a.s));
        a.Prepare(mesh.positions);
        Bfr::Tessellation tess(a.s.GetParameterization(), 4);
        std::vector<double> uv(2 * (size_t)tess.GetNumCoords());
        tess.GetCoords(uv.data());
        std::vector<int> ids(tess.GetNumCoords());
        for (int i = 0; i < tess.GetNumCoords(); ++i) {
            double P[3];
            a.Eval(uv[2 * i], uv[2 * i + 1], P);
            std::array<long long, 3> key;
            for (int c = 0; c < 3; ++c)
                key[c] = std::llround(P[c] / cell);
            auto it = weld.emplace(key, (int)weld.size()).first;
            ids[i] = it->second;
        }
        int fs = tess.GetFacetSize();
        std::vector<int> facets((size_t)fs * tess.GetNumFacets());
        tess.GetFacets(facets.data());
        for (int q = 0; q < tess.GetNumFacets(); ++q) {
            int const* fv = &facets[(size_t)q * fs];
            int m = (fs == 4 && fv[3] < 0) ? 3 : fs;
            ++numFacets;
            for (int k = 0; k < m; ++k) {
                int x = ids[fv[k]], y = ids[fv[(k + 1) % m]];
                edgeSet.insert({std::min(x, y), std::max(x, y)});
            }
        }
    }
    long long chi = (long long)weld.size() - (long long)edgeSet.size() + numFacets;
    EXPECT_EQ(chi, 2);
}

// Far's own adaptive patches of a mesh (Gregory end caps, double) with its
// refined and local points: Far::PatchMap + EvaluateBasis at ptex (u, v).
struct FarAdaptive {
    std::unique_ptr<Far::TopologyRefiner> far;
    std::unique_ptr<Far::PatchTable> patches;
    std::unique_ptr<Far::PatchMap> map;
    std::vector<double> pts;  // control, refined and local points

    FarAdaptive(ControlMesh const& mesh, int isolation) : far(test::FarRefiner(mesh, 0)) {
        Far::PatchTableFactory::Options po(isolation);
        po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
        po.SetPatchPrecision<double>();
        far->RefineAdaptive(po.GetRefineAdaptiveOptions());
        patches.reset(Far::PatchTableFactory::Create(*far, po));
        using STF = Far::StencilTableFactoryReal<double>;
        STF::Options so;
        so.generateIntermediateLevels = true;
        std::unique_ptr<Far::StencilTableReal<double> const> st(STF::Create(*far, so));
        if (auto const* lp = patches->GetLocalPointStencilTable<double>())
            st.reset(STF::AppendLocalPointStencilTable(*far, st.get(), lp));
        pts = mesh.positions;
        pts.resize(3 * ((size_t)mesh.numVertices + st->GetNumStencils()));
        for (int i = 0; i < st->GetNumStencils(); ++i) {
            auto s = st->GetStencil(i);
            for (int k = 0; k < s.GetSize(); ++k)
                for (int c = 0; c < 3; ++c)
                    pts[3 * ((size_t)mesh.numVertices + i) + c] +=
                        s.GetWeights()[k] * mesh.positions[3 * (size_t)s.GetVertexIndices()[k] + c];
        }
        map.reset(new Far::PatchMap(*patches));
    }
    // P, Du, Dv (9 doubles) at ptex (u, v) of ptex face p.
    void Eval(int p, double u, double v, double Q[9]) const {
        auto const* h = map->FindPatch(p, u, v);
        ASSERT_TRUE(h);
        double w[3][20];
        patches->EvaluateBasis<double>(*h, u, v, w[0], w[1], w[2]);
        auto cvs = patches->GetPatchVertices(*h);
        std::fill(Q, Q + 9, 0.0);
        for (int k = 0; k < cvs.size(); ++k)
            for (int d = 0; d < 3; ++d)
                for (int c = 0; c < 3; ++c)
                    Q[3 * d + c] += w[d][k] * pts[3 * (size_t)cvs[k] + c];
    }
};

// Far's idiom (far_tutorial_5_1): Far::PatchMap::FindPatch at ptex (face, u,
// v), EvaluateBasis at the same (u, v), weights on Far's refined and local
// points. On the faces away from the poles whose surface is one regular patch
// the evaluator gives the same numbers; on the sub-faces of the non-polar
// triangles (irregular: Bfr's and Far's approximations differ) the tangents
// agree in size on the whole (a factor-2 convention error would not).
TEST(PtexLimitEvaluator, EqualsFarPatchTableIdiomAwayFromPoles) {
    ControlMesh mesh = ReadObj(test::DataPath("catmark_bishop.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner);
    PtexLimitEvaluator eval(factory, mesh.positions);
    FarAdaptive farPatches(mesh, 6);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double worstRegular = 0.0, ours = 0.0, theirs = 0.0;
    int regular = 0, sub = 0;
    for (int p = 0; p < eval.GetNumPtexFaces(); ++p) {
        PtexLocation L{p, U(rng), U(rng)};
        double uv[2];
        int f = eval.PtexToFaceCoord(L, uv);
        if (factory.IsFacePolar(f))
            continue;
        Surface<double> s;
        ASSERT_TRUE(factory.InitVertexSurface(f, &s));
        double P[3], Du[3], Dv[3], Q[9] = {};
        ASSERT_TRUE(eval.Evaluate(L, P, Du, Dv));
        farPatches.Eval(p, L.u, L.v, Q);
        if (s.IsRegular()) {
            ++regular;
            double D[9] = {P[0], P[1], P[2], Du[0], Du[1], Du[2], Dv[0], Dv[1], Dv[2]};
            for (int d = 0; d < 3; ++d)
                worstRegular =
                    std::max(worstRegular, Dist(D + 3 * d, Q + 3 * d) / (Norm(Q + 3 * d) + 1e-300));
        } else if (mesh.faceSizes[f] != 4) {
            ++sub;
            ours += Norm(Du) + Norm(Dv);
            theirs += Norm(Q + 3) + Norm(Q + 6);
        }
    }
    EXPECT_GT(regular, 100);
    EXPECT_GT(sub, 10);
    EXPECT_LE(worstRegular, 1e-12);
    EXPECT_NEAR(ours / theirs, 1.0, 0.05);  // 2 or 0.5 with the wrong sub-face scale
    std::printf("regular: %d, max rel. diff %.2e; sub-faces: %d, sum |D| ours / Far's = %.4f\n",
                regular, worstRegular, sub, ours / theirs);
}

// The unit globe of the issue: at every polar ptex face, pole corners
// included, the derivatives are the ptex ones by central differences (times 2
// on the sub-faces of the triangles, Far's convention).
TEST(PtexLimitEvaluator, PoleCornersGivePtexDerivatives) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner);
    PtexLimitEvaluator eval(factory, mesh.positions);
    auto table = PolarPatchTableFactory::Create(refiner);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> U(0.01, 0.99);
    double worst = 0.0, h = 1e-6;
    int corners = 0;
    for (int p = 0; p < eval.GetNumPtexFaces(); ++p) {
        double uv[2];
        int f = eval.PtexToFaceCoord(PtexLocation{p, 0, 0}, uv);
        if (!factory.IsFacePolar(f))
            continue;
        corners += far_polar::internal::PolarPatchTableAccess::GetPtexRegions(*table)[p].kind == 2;
        double factor = mesh.faceSizes[f] == 4 ? 1.0 : 2.0;
        for (int i = 0; i < 8; ++i) {
            double u, v;
            do {
                u = U(rng), v = U(rng);
            } while (std::fabs(u - v) < 0.01);
            double P[3], Du[3], Dv[3], A[3], B[3];
            ASSERT_TRUE(eval.Evaluate({p, u, v}, P, Du, Dv));
            for (int dir = 0; dir < 2; ++dir) {
                eval.Evaluate({p, u + (dir ? 0 : h), v + (dir ? h : 0)}, A);
                eval.Evaluate({p, u - (dir ? 0 : h), v - (dir ? h : 0)}, B);
                double fd[3];
                for (int c = 0; c < 3; ++c)
                    fd[c] = factor * (A[c] - B[c]) / (2 * h);
                double const* D = dir ? Dv : Du;
                worst = std::max(worst, Dist(fd, D) / Norm(D));
            }
        }
    }
    EXPECT_EQ(corners, 40);
    EXPECT_LE(worst, 1e-6);
    std::printf("globe: ptex derivatives vs central differences %.2e (relative)\n", worst);
}

// Surfaces are values: they outlive their factory, and the same with the
// face cache off.
TEST(PolarSurface, SurfacesOutliveTheFactoryAndIgnoreTheCache) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    std::vector<Evaluated> kept(8);
    std::vector<double> before;
    {
        PolarSurfaceFactory factory(refiner);
        PolarSurfaceFactory uncached(refiner, PolarSurfaceFactory::Options().EnableCaching(false));
        EXPECT_FALSE(uncached.GetOptions().IsCachingEnabled());
        for (int i = 0; i < 8; ++i) {
            int f = i * 25;
            ASSERT_TRUE(factory.InitVertexSurface(f, &kept[i].s));
            Evaluated u;
            ASSERT_TRUE(uncached.InitVertexSurface(f, &u.s));
            kept[i].Prepare(mesh.positions);
            u.Prepare(mesh.positions);
            double P[3], D[15], Q[3], E[15];
            kept[i].Eval(0.3, 0.1, P, D);
            u.Eval(0.3, 0.1, Q, E);
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(P[c], Q[c]);
            before.insert(before.end(), P, P + 3);
        }
    }
    for (int i = 0; i < 8; ++i) {
        double P[3];
        kept[i].Eval(0.3, 0.1, P);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(P[c], before[3 * i + c]);
    }
}

// InitSurfaces on a mesh with UVs: vertex, varying and face-varying surfaces
// on every face; varying = Bfr's linear rule, face-varying = Bfr's away from
// the poles (identical), the table's face-varying patches on the polar faces.
TEST(PolarSurface, VaryingAndFaceVaryingSurfaces) {
    ControlMesh mesh = ReadObj(test::DataPath("globe_uv.obj"));
    ASSERT_FALSE(mesh.fvarChannels.empty());
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner, PolarSurfaceFactory::Options().SetDefaultFVarID(0));
    auto far = test::FarRefiner(mesh, 0, true);
    Bfr::RefinerSurfaceFactory<> bfr(*far, Bfr::SurfaceFactory::Options().SetDefaultFVarID(0));
    std::vector<double> const& uvs = mesh.fvarChannels[0].values;
    int polar = 0, other = 0;
    for (int f = 0; f < factory.GetNumFaces(); ++f) {
        Surface<double> vtx, fvar, var;
        EXPECT_TRUE(factory.InitSurfaces(f, &vtx, &fvar, nullptr, 0, &var));
        EXPECT_TRUE(vtx.IsValid() && var.IsValid() && fvar.IsValid());
        Bfr::Surface<double> bvar, bfvar;
        ASSERT_TRUE(bfr.InitVaryingSurface(f, &bvar));
        EXPECT_EQ(var.GetNumControlPoints(), bvar.GetNumControlPoints());
        std::vector<double> a(2 * (size_t)fvar.GetNumPatchPoints());
        fvar.PreparePatchPoints(uvs.data(), 2, a.data(), 2);
        double uv[2] = {0.4, 0.7}, x[2], y[2];
        fvar.Evaluate(uv, a.data(), 2, x);
        EXPECT_EQ(fvar.IsPolar(), factory.IsFacePolar(f));
        if (factory.IsFacePolar(f)) {
            ++polar;
            EXPECT_TRUE(std::isfinite(x[0]) && std::isfinite(x[1]));
            continue;
        }
        ++other;
        ASSERT_TRUE(bfr.InitFaceVaryingSurface(f, &bfvar));
        std::vector<double> b(2 * (size_t)bfvar.GetNumPatchPoints());
        bfvar.PreparePatchPoints(uvs.data(), 2, b.data(), 2);
        bfvar.Evaluate(uv, b.data(), 2, y);
        EXPECT_EQ(x[0], y[0]);
        EXPECT_EQ(x[1], y[1]);
    }
    EXPECT_GT(polar, 0);
    EXPECT_GT(other, 0);
    // No such channel: false, as Bfr.
    Surface<double> s;
    for (int f : {0, factory.GetNumFaces() - 1})
        for (int id : {-1, 1}) {
            EXPECT_FALSE(factory.InitFaceVaryingSurface(f, &s, id));
            EXPECT_FALSE(s.IsValid());
        }
}

// OpenSubdiv 3.5.0's Bfr crashes making the surface of a face with a corner
// at a valence-2 interior vertex (catmark_val2_interior; fixed upstream after
// 3.5.0): the factory makes those from Far's patches at Bfr's sharp
// approximation level (isolation 6, Gregory end caps). They equal
// Far::PatchTable's own evaluation there; the other faces stay Bfr's. Caching
// on and off. Far's patches there are off the limit by about 2^-6 of a face
// (measured against Far's vertex limit masks at the faces' other corners; at
// the valence-2 vertex itself Far's patches and masks differ by 0.36 of the
// face, which of them is right there is not checked).
TEST(PolarSurface, Valence2InteriorFacesAreFarsPatchesNotBfrs) {
    ControlMesh mesh = test::LoadShape("catmark_val2_interior.obj");
    PolarRefiner refiner(mesh);
    FarAdaptive farPatches(mesh, 6);
    std::vector<double> limit(3 * (size_t)mesh.numVertices);
    {
        auto farU = test::FarRefiner(mesh, 0);
        test::Point3 const* src = reinterpret_cast<test::Point3 const*>(mesh.positions.data());
        test::Point3* dst = reinterpret_cast<test::Point3*>(limit.data());
        Far::PrimvarRefinerReal<double>(*farU).Limit(src, dst);
    }
    Far::PtexIndices ptex(*farPatches.far);
    for (bool caching : {true, false}) {
        PolarSurfaceFactory factory(refiner, PolarSurfaceFactory::Options().EnableCaching(caching));
        std::mt19937 rng(4);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        int guarded = 0;
        double worst = 0.0, offLimit = 0.0;
        for (int f = 0, first = 0; f < factory.GetNumFaces(); first += mesh.faceSizes[f++]) {
            if (mesh.faceSizes[f] != 4)
                continue;
            Evaluated a;
            ASSERT_TRUE(factory.InitVertexSurface(f, &a.s));
            EXPECT_FALSE(a.s.IsPolar());
            EXPECT_FALSE(factory.IsFacePolar(f));
            if (a.s.GetBfrSurface().IsValid())
                continue;  // Bfr's own
            ++guarded;
            a.Prepare(mesh.positions);
            for (int k = 0; k < 4; ++k) {
                double P[3], uv[2] = {double(k == 1 || k == 2), double(k >= 2)};
                a.Eval(uv[0], uv[1], P);
                int v = mesh.faceVertices[(size_t)first + k];
                if (farPatches.far->GetLevel(0).GetVertexEdges(v).size() != 2)  // see above
                    offLimit = std::max(offLimit, Dist(P, &limit[3 * (size_t)v]));
            }
            for (int i = 0; i < 10; ++i) {
                double u = U(rng), v = U(rng), P[3], D[15], Q[9];
                a.Eval(u, v, P, D);
                farPatches.Eval(ptex.GetFaceId(f), u, v, Q);
                worst = std::max({worst, Dist(P, Q), Dist(D, Q + 3), Dist(D + 3, Q + 6)});
            }
        }
        EXPECT_GT(guarded, 0);
        EXPECT_LE(worst, 1e-12 * MeshSize(mesh));
        EXPECT_LE(offLimit, 1e-3 * MeshSize(mesh));
        std::printf(
            "caching %d: %d quads from Far's patches, max |P, Du, Dv - Far's| %.2e, "
            "corners off the limit %.2e of the size\n",
            (int)caching, guarded, worst, offLimit / MeshSize(mesh));
    }
}

// Bfr client code, written once against Bfr's interface and instantiated
// with Bfr's types and with ours: every call of Bfr::SurfaceFactory and
// Bfr::Surface a client makes (Init*, Create*, control and patch points,
// bounds, Evaluate with 0-2 derivatives, stencils applied both ways,
// Bfr::Tessellation). Returns everything it computed, flattened.
template <class Factory, class SurfaceT>
std::vector<double> BfrClient(Factory const& factory, std::vector<double> const& pos,
                              std::vector<double> const& uvs) {
    using PointDescriptor = typename SurfaceT::PointDescriptor;
    std::vector<double> out;
    out.push_back(factory.GetNumFVarChannels());
    out.push_back(factory.GetMesh().GetLevel(0).GetNumVertices());
    out.push_back((double)factory.GetSchemeType());
    SurfaceT vtx, uv[1];
    for (int f = 0; f < factory.GetNumFaces(); ++f) {
        if (!factory.FaceHasLimitSurface(f))
            continue;
        typename Factory::FVarID const fvarIDs[1] = {0};
        factory.InitSurfaces(f, &vtx, uv, fvarIDs, 1);
        if (!vtx.IsValid() || !uv[0].IsValid())
            continue;
        out.push_back(vtx.GetFaceSize() + 10 * vtx.IsRegular() +
                      100 * factory.GetFaceParameterization(f).GetFaceSize());
        std::vector<int> cvs(vtx.GetNumControlPoints());
        vtx.GetControlPointIndices(cvs.data());
        std::vector<double> cp(3 * cvs.size()), pp(3 * (size_t)vtx.GetNumPatchPoints());
        vtx.GatherControlPoints(pos.data(), PointDescriptor(3), cp.data(), PointDescriptor(3));
        double lo[3], hi[3];
        vtx.BoundControlPoints(cp.data(), PointDescriptor(3), lo, hi);
        out.insert(out.end(), {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]});
        vtx.BoundControlPointsFromMesh(pos.data(), PointDescriptor(3), lo, hi);
        out.insert(out.end(), {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]});
        std::copy(cp.begin(), cp.end(), pp.begin());
        vtx.ComputePatchPoints(pp.data(), PointDescriptor(3));
        std::vector<double> uvp(2 * (size_t)uv[0].GetNumPatchPoints());
        uv[0].PreparePatchPoints(uvs.data(), PointDescriptor(2), uvp.data(), PointDescriptor(2));
        OpenSubdiv::Bfr::Tessellation tess(vtx.GetParameterization(), 3);
        std::vector<double> coords(2 * (size_t)tess.GetNumCoords());
        tess.GetCoords(coords.data());
        std::vector<double> st(6 * cvs.size());
        for (int i = 0; i < tess.GetNumCoords(); ++i) {
            double const* c = &coords[2 * (size_t)i];
            double P[3], D[15], T[2];
            vtx.Evaluate(c, pp.data(), PointDescriptor(3), P);
            out.insert(out.end(), P, P + 3);
            vtx.Evaluate(c, pp.data(), PointDescriptor(3), P, D, D + 3);
            vtx.Evaluate(c, pp.data(), PointDescriptor(3), P, D, D + 3, D + 6, D + 9, D + 12);
            out.insert(out.end(), D, D + 15);
            uv[0].Evaluate(c, uvp.data(), PointDescriptor(2), T);
            out.insert(out.end(), T, T + 2);
            size_t n = cvs.size();
            vtx.EvaluateStencil(c, st.data(), st.data() + n, st.data() + 2 * n, st.data() + 3 * n,
                                st.data() + 4 * n, st.data() + 5 * n);
            vtx.ApplyStencil(st.data() + n, cp.data(), PointDescriptor(3), P);
            out.insert(out.end(), P, P + 3);
            vtx.ApplyStencilFromMesh(st.data(), pos.data(), PointDescriptor(3), P);
            out.insert(out.end(), P, P + 3);
        }
    }
    std::unique_ptr<SurfaceT> made(factory.template CreateVertexSurface<double>(0));
    std::unique_ptr<SurfaceT> madeUV(factory.template CreateFaceVaryingSurface<double>(0, 0));
    out.push_back(made && made->IsValid() && madeUV && madeUV->IsValid());
    return out;
}

// That client gives bit-identical results with our types on a mesh without
// poles (OpenSubdiv's catmark_fvar_bound1) and runs on one with poles, where
// the numbers differ only on the polar faces.
TEST(PolarSurface, BfrClientCodeRunsWithOurTypesAndEqualsBfrWithoutPoles) {
    for (char const* name : {"catmark_fvar_bound1.obj", "globe_uv"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = std::string(name) == "globe_uv" ? ReadObj(test::DataPath("globe_uv.obj"))
                                                           : test::LoadShape(name);
        ASSERT_FALSE(mesh.fvarChannels.empty());
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory ours(refiner);
        auto far = test::FarRefiner(mesh, 0, true);
        Bfr::RefinerSurfaceFactory<> bfr(*far);
        std::vector<double> a = BfrClient<PolarSurfaceFactory, Surface<double>>(
            ours, mesh.positions, mesh.fvarChannels[0].values);
        std::vector<double> b = BfrClient<Bfr::RefinerSurfaceFactory<>, Bfr::Surface<double>>(
            bfr, mesh.positions, mesh.fvarChannels[0].values);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(a.back(), 1.0);
        size_t differ = 0;
        for (size_t i = 0; i < a.size(); ++i)
            differ += a[i] != b[i];
        if (refiner.GetNumPoles() == 0)
            EXPECT_EQ(differ, 0u);
        else
            EXPECT_GT(differ, 0u);
        std::printf("%s: %zu numbers, %zu differ from Bfr's (%d poles)\n", name, a.size(), differ,
                    refiner.GetNumPoles());
    }
}

// A face's face-varying surface (2 components) with its patch points.
struct EvaluatedUV {
    Surface<double> s;
    std::vector<double> pp;
    void Prepare(std::vector<double> const& values) {
        pp.resize(2 * (size_t)s.GetNumPatchPoints());
        s.PreparePatchPoints(values.data(), 2, pp.data(), 2);
    }
    void Eval(double const uv[2], double* P, double* D) const {
        s.Evaluate(uv, pp.data(), 2, P, D, D + 2, D + 4, D + 6, D + 8);
    }
};

// A channel continuous at the pole whose values are the (x, y) of the control
// points (a wobbly dome): in every mode but FVAR_LINEAR_ALL the channel is
// refined as the positions there, so on every polar face its limit and its
// first and second derivatives are the (x, y) of the vertex surface's, pole
// corners and the pole itself included.
TEST(PolarSurface, ContinuousChannelIsTheVertexSurfacesXY) {
    for (auto mode : {Sdc::Options::FVAR_LINEAR_NONE, Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1,
                      Sdc::Options::FVAR_LINEAR_BOUNDARIES}) {
        ControlMesh mesh = test::UvDome(7, 6, 0.15);
        mesh.sdcOptions.SetFVarLinearInterpolation(mode);
        PolarRefiner refiner(mesh);
        PolarSurfaceFactory factory(refiner);
        std::mt19937 rng(5);
        double worst = 0.0;
        int faces = 0;
        for (int f = 0; f < factory.GetNumFaces(); ++f) {
            if (!factory.IsFacePolar(f))
                continue;
            ++faces;
            Evaluated p;
            EvaluatedUV q;
            ASSERT_TRUE(factory.InitVertexSurface(f, &p.s));
            ASSERT_TRUE(factory.InitFaceVaryingSurface(f, &q.s, 0));
            ASSERT_TRUE(q.s.IsPolar());
            p.Prepare(mesh.positions);
            q.Prepare(mesh.fvarChannels[0].values);
            for (int i = 0; i < 8; ++i) {
                Sample S = RandomSample(q.s.GetParameterization(), rng, 0.01);
                if (i == 0)  // the face's first corner (the pole on a fan triangle)
                    S.uv[0] = S.uv[1] = 0.0;
                double P[3], D[15], X[2], E[10];
                p.Eval(S.uv[0], S.uv[1], P, D);
                q.Eval(S.uv, X, E);
                double scale = 1.0 + Norm(D) + Norm(D + 3);
                worst = std::max(worst, std::hypot(X[0] - P[0], X[1] - P[1]));
                for (int d = 0; d < 5; ++d)
                    worst = std::max(
                        worst,
                        std::hypot(E[2 * d] - D[3 * d], E[2 * d + 1] - D[3 * d + 1]) / scale);
            }
        }
        EXPECT_EQ(faces, 14);
        EXPECT_LE(worst, 1e-11) << "mode " << mode;
        std::printf("mode %d: %d polar faces, face-varying vs (x, y) of the vertex surface: %.2e\n",
                    (int)mode, faces, worst);
    }
}

// A continuous channel: along every edge between a polar face and one of
// Bfr's, the two face-varying surfaces agree (the polar faces' UVs join Bfr's).
TEST(PolarSurface, ContinuousChannelJoinsBfrFacesAcrossTheirEdges) {
    ControlMesh mesh = test::UvDome(9, 6, 0.15);
    mesh.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory factory(refiner);
    auto const& L0 = refiner.GetLevelData(0);
    std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (a, b) -> (face, edge)
    for (int f = 0, first = 0; f < L0.GetNumFaces(); first += L0.faceSizes[f++])
        for (int k = 0; k < L0.faceSizes[f]; ++k)
            edges[{L0.faceVertices[first + k],
                   L0.faceVertices[first + (k + 1) % L0.faceSizes[f]]}] = {f, k};
    double worst = 0.0;
    int shared = 0;
    for (auto const& e : edges) {
        auto it = edges.find({e.first.second, e.first.first});
        if (it == edges.end() || !factory.IsFacePolar(e.second.first) ||
            factory.IsFacePolar(it->second.first))
            continue;
        EvaluatedUV a, b;
        ASSERT_TRUE(factory.InitFaceVaryingSurface(e.second.first, &a.s, 0));
        ASSERT_TRUE(factory.InitFaceVaryingSurface(it->second.first, &b.s, 0));
        EXPECT_TRUE(a.s.IsPolar() && !b.s.IsPolar());
        a.Prepare(mesh.fvarChannels[0].values);
        b.Prepare(mesh.fvarChannels[0].values);
        for (double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
            double ua[2], ub[2], X[2], Y[2], D[10];
            a.s.GetParameterization().GetEdgeCoord(e.second.second, t, ua);
            b.s.GetParameterization().GetEdgeCoord(it->second.second, 1.0 - t, ub);
            a.Eval(ua, X, D);
            b.Eval(ub, Y, D);
            worst = std::max(worst, std::hypot(X[0] - Y[0], X[1] - Y[1]));
        }
        ++shared;
    }
    EXPECT_EQ(shared, 9);
    EXPECT_LE(worst, 1e-13);
    std::printf("continuous channel: %d polar/Bfr edges, max UV gap %.2e\n", shared, worst);
}

// At a seam pole (Blender's UV sphere: each fan triangle its own value P at
// the pole) the face-varying surface is the limit of the linear fan rule:
// on fan triangle (P, A, B), at polar (r, tau) of the table's map,
// P + r ((1 - a) A + a B - P), a = tau - h its angular fraction. Checked at
// random points of every sub-face of every fan triangle, the pole included,
// in a smooth mode; its derivatives against central differences.
TEST(PolarSurface, SeamPoleChannelIsTheLinearFanRulesLimit) {
    ControlMesh mesh = test::UvSphere(8, 6);
    mesh.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1);
    std::mt19937 jitter(3);
    std::uniform_real_distribution<double> J(-0.01, 0.01);
    for (double& x : mesh.fvarChannels[0].values)
        x += J(jitter);
    PolarRefiner refiner(mesh);
    ASSERT_EQ(refiner.GetNumPoles(), 2);
    PolarSurfaceFactory factory(refiner);
    auto table = PolarPatchTableFactory::Create(refiner);
    Far::PtexIndices ptex(*test::FarRefiner(mesh, 0));
    FVarChannel const& ch = mesh.fvarChannels[0];
    std::mt19937 rng(9);
    double worst = 0.0, worstFD = 0.0;
    int triangles = 0;
    for (int f = 0, first = 0; f < factory.GetNumFaces(); first += mesh.faceSizes[f++]) {
        if (mesh.faceSizes[f] != 3)
            continue;
        ++triangles;
        EvaluatedUV q;
        ASSERT_TRUE(factory.InitFaceVaryingSurface(f, &q.s, 0));
        q.Prepare(ch.values);
        int const* t = ch.valueIndices.data() + first;  // corner 0 is the pole
        for (int i = 0; i < 12; ++i) {
            Sample S = RandomSample(q.s.GetParameterization(), rng, 0.02);
            if (i == 0)
                S = {{0.0, 0.0}, 0};
            double st[2];
            int sub = q.s.GetParameterization().ConvertCoordToNormalizedSubFace(S.uv, st);
            int pole;
            double r, tau;
            ASSERT_TRUE(
                PtexToPolar(*table, ptex.GetFaceId(f) + sub, st[0], st[1], &pole, &r, &tau));
            double a = tau - std::floor(tau + 1e-12);
            if (i == 0)
                a = 0.0;
            double X[2], E[10];
            q.Eval(S.uv, X, E);
            for (int c = 0; c < 2; ++c) {
                double P = ch.values[2 * t[0] + c], A = ch.values[2 * t[1] + c],
                       B = ch.values[2 * t[2] + c];
                worst = std::max(worst, std::fabs(X[c] - (P + r * ((1 - a) * A + a * B - P))));
            }
            if (i == 0)
                continue;
            double h = 1e-5;
            for (int dir = 0; dir < 2; ++dir) {
                double lo[2] = {S.uv[0], S.uv[1]}, hi[2] = {S.uv[0], S.uv[1]}, Xl[2], Xh[2];
                lo[dir] -= h, hi[dir] += h;
                q.Eval(lo, Xl, E + 0), q.Eval(hi, Xh, E + 0);
                double D[10];
                q.Eval(S.uv, X, D);
                for (int c = 0; c < 2; ++c)
                    worstFD =
                        std::max(worstFD, std::fabs((Xh[c] - Xl[c]) / (2 * h) - D[2 * dir + c]));
            }
        }
    }
    EXPECT_EQ(triangles, 16);
    EXPECT_LE(worst, 1e-12);
    EXPECT_LE(worstFD, 1e-7);
    std::printf("seam poles: %d fan triangles, linear fan rule %.2e, finite differences %.2e\n",
                triangles, worst, worstFD);
}

}  // namespace
}  // namespace far_polar
