//
// Tests of the limit evaluation (far_polar/polarLimit.h): Taylor reproduction
// at the pole (eq. 32), convergence of the curvature of the refined rings to
// the closed form, the regular-region limits against Far's limit masks.
//
#include "far_polar/polarLimit.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/primvarRefiner.h"

#include "farReference.h"
#include "shapeCatalog.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace far_polar;
using namespace far_polar::test;

namespace {

using Vec3 = std::array<double, 3>;

// A five-ring polar net sum_k p_k v_k of Table 1's right eigenvectors.
ControlMesh EigenNet(int n, std::array<Vec3, 6> const& p) {
    auto const& vhat = Table1RightEigenvectors();
    ControlMesh m = FlatCap(n, 5);
    for (int i = 0; i <= 5; ++i)
        for (int j = 0; j < (i == 0 ? 1 : n); ++j) {
            double t = double(j) / n;
            int v = i == 0 ? 0 : 1 + (i - 1) * n + j;
            for (int a = 0; a < 3; ++a) {
                double x = 0.0;
                for (int k = 0; k < 6; ++k)
                    x += p[k][a] * vhat[k][i] * Table1Op(k, t);
                m.positions[3 * v + a] = x;
            }
        }
    return m;
}

// Level-L limits from the per-level operators (double).
VertexLimits LimitsAt(PolarRefiner const& r, ControlMesh const& m, int level) {
    return EvaluateLimits(CreateLimitRows(r, level), RefineExtended(r, m.positions, level));
}

}  // namespace

TEST(PoleLimit, TaylorReproductionOfEigenNets) {
    // p0 anywhere, p1 = x, p2 = y, quadratic terms along z: eq. (32) says the
    // surface near the pole is z = p0z + p3 (x^2+y^2) + p4 (x^2-y^2) + 2 p5 xy.
    std::array<Vec3, 6> p = {Vec3{0.1, -0.2, 0.3}, Vec3{1, 0, 0},   Vec3{0, 1, 0},
                             Vec3{0, 0, 0.25},     Vec3{0, 0, 0.1}, Vec3{0, 0, -0.05}};
    for (int n : {6, 16}) {
        ControlMesh m = EigenNet(n, p);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 1);
        PoleJet jet = ComputePoleJets(r, m.positions)[0];
        for (int k = 0; k < 6; ++k)
            for (int a = 0; a < 3; ++a)
                EXPECT_NEAR(jet.p[k][a], p[k][a], 1e-12) << "n=" << n << " p" << k;
        r.RefineUniform(5);
        double prev = INFINITY;
        std::cout << "Taylor residual / r^2 near the pole, n=" << n << ":";
        for (int L = 1; L <= 5; ++L) {
            VertexLimits lim = LimitsAt(r, m, L);
            PolarConfig const& cfg = r.GetLevelData(L).poles[0];
            double worst = 0.0;
            for (auto const* link : {&cfg.link1, &cfg.link2})
                for (int v : *link) {
                    double x = lim.position[3 * v] - p[0][0], y = lim.position[3 * v + 1] - p[0][1];
                    double z = lim.position[3 * v + 2];
                    double q = p[0][2] + p[3][2] * (x * x + y * y) + p[4][2] * (x * x - y * y) +
                               2 * p[5][2] * x * y;
                    worst = std::max(worst, std::fabs(z - q) / (x * x + y * y));
                }
            std::cout << " L" << L << "=" << worst;
            // o(r^2): the residual relative to r^2 keeps shrinking, by at least a
            // third per level once past the first ring
            EXPECT_LT(worst, L == 1 ? prev : 0.67 * prev) << "n=" << n << " level " << L;
            prev = worst;
        }
        std::cout << "\n";
    }
}

TEST(PoleLimit, RingCurvatureConvergesToTheClosedForm) {
    // Gaussian and mean curvature of the bi-3 limit at the level-L 2-link
    // (a ring at distance ~2^-L from the pole) approach eq. (32)'s values.
    ControlMesh m = PolarCap(10, 4, [](double r, double t) {
        return 0.3 * r * r + 0.1 * r * r * std::cos(2 * t) + 0.05 * r * r * r * std::sin(t);
    });
    PolarRefiner r(m);
    ASSERT_EQ(r.GetNumPoles(), 1);
    PoleJet jet = ComputePoleJets(r, m.positions)[0];
    r.RefineUniform(5);
    double prevK = INFINITY, prevH = INFINITY;
    std::string rates;
    for (int L = 1; L <= 5; ++L) {
        VertexLimits lim = LimitsAt(r, m, L);
        PolarConfig const& cfg = r.GetLevelData(L).poles[0];
        // the pole row itself is the closed form
        EXPECT_NEAR(lim.gaussian[cfg.pole], jet.gaussian, 1e-9 * std::fabs(jet.gaussian));
        EXPECT_NEAR(lim.mean[cfg.pole], jet.mean, 1e-9 * std::fabs(jet.mean));
        double eK = 0.0, eH = 0.0;
        for (int v : cfg.link2) {
            ASSERT_EQ(lim.kind[v], LimitKind::Bicubic);
            eK = std::max(eK, std::fabs(lim.gaussian[v] - jet.gaussian) / std::fabs(jet.gaussian));
            eH = std::max(eH, std::fabs(lim.mean[v] - jet.mean) / std::fabs(jet.mean));
        }
        if (L > 1)
            rates += " " + std::to_string(eK / prevK);
        std::cout << "level " << L << ": relative curvature error on the 2-link K " << eK << ", H "
                  << eH << "\n";
        // Asymptotically (from level 3 on, past the rings the first step and
        // the control net shape) a C^2 surface's ring curvature error is O(r):
        // a ratio of about 1/2 per level; allow up to 0.6.
        if (L >= 3) {
            EXPECT_LT(eK, 0.6 * prevK) << "level " << L;
            EXPECT_LT(eH, 0.6 * prevH) << "level " << L;
        }
        prevK = eK;
        prevH = eH;
    }
    std::cout << "observed rate (K error ratio per level):" << rates << "\n";
    RecordProperty("gaussian_error_ratio_per_level", rates);
}

TEST(VertexLimits, RegularLimitsEqualFarsLimitMasks) {
    // Without poles every vertex limit is Catmull-Clark's: compare positions
    // (all vertices) and normals (regular vertices) with Far's PrimvarRefiner::Limit on Far's own
    // refinement.
    namespace Far = OpenSubdiv::Far;
    for (CatalogShape const& shape : ShapeCatalog::Get().MeshesWithoutPoles()) {
        SCOPED_TRACE(shape.name);
        ControlMesh const& m = shape.mesh;
        PolarRefiner r(m);
        r.RefineUniform(2);
        VertexLimits lim = LimitsAt(r, m, 2);
        int bicubic = 0;
        for (LimitKind k : lim.kind)
            bicubic += k == LimitKind::Bicubic;
        if (shape.name == "catmark_torus_creases0.obj") {
            EXPECT_GT(bicubic, 100);
        }
        EXPECT_GT(bicubic, 0);
        // Far: refine to level 2 and take limits there.
        FarResult far = FarRefine(m, 2);
        std::unique_ptr<Far::TopologyRefiner> fr = FarRefiner(m, 2);
        std::vector<Point3> src(far.positions[2].size() / 3), pos(src.size()), t1(src.size()),
            t2(src.size());
        for (size_t v = 0; v < src.size(); ++v)
            for (int a = 0; a < 3; ++a)
                src[v].p[a] = far.positions[2][3 * v + a];
        Far::PrimvarRefinerReal<double>(*fr).Limit(src, pos, t1, t2);
        std::vector<double> farLimit(3 * pos.size()), farNormal(3 * pos.size());
        for (size_t v = 0; v < pos.size(); ++v) {
            Vec3 a{t1[v].p[0], t1[v].p[1], t1[v].p[2]}, b{t2[v].p[0], t2[v].p[1], t2[v].p[2]};
            Vec3 nn{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0]};
            double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            for (int k = 0; k < 3; ++k) {
                farLimit[3 * v + k] = pos[v].p[k];
                farNormal[3 * v + k] = nn[k] / len;
            }
        }
        // Match vertices by their level-2 positions (numberings differ).
        std::vector<double> ours = RefinePositions(r, m.positions, 2);
        PointIndex index(far.positions[2], 1e-7);
        double worstPos = 0.0, worstNormal = 0.0;
        for (int v = 0; v < r.GetLevelData(2).numVertices; ++v) {
            int w = -1;
            ASSERT_LE(index.Nearest(&ours[3 * v], &w), 1e-12);
            double dn = 0.0;
            for (int k = 0; k < 3; ++k) {
                worstPos =
                    std::max(worstPos, std::fabs(lim.position[3 * v + k] - farLimit[3 * w + k]));
                dn = std::max(dn, std::fabs(lim.normal[3 * v + k] - farNormal[3 * w + k]));
            }
            // Normals at crease vertices depend on the level the masks are taken at
            // (semi-sharp creases soften per level); compare the regular ones.
            if (lim.kind[v] == LimitKind::Bicubic)
                worstNormal = std::max(worstNormal, dn);
        }
        EXPECT_LE(worstPos, 1e-12);
        EXPECT_LE(worstNormal, 1e-9);
    }
}

TEST(VertexLimits, OneLinkLimitsAreOneStepThenTheBicubicRule) {
    // Section 7, done the long way: refine once more, then the bi-3 knot rule
    // on the refined 3x3 grid (1-, 2-, 3-link at j-1, j, j+1) of the 2-link
    // point j = 2h that the 1-link vertex h became.
    ControlMesh m = PolarCap(7, 4, [](double r, double t) {
        return 0.2 * r * r + 0.1 * r * std::cos(t) + 0.03 * r * r * std::sin(2 * t);
    });
    for (bool uniform : {true, false}) {
        PolarRefiner::Options o;
        o.uniformFirstStep = uniform;
        PolarRefiner r(m, o);
        r.RefineUniform(3);
        for (int L = 0; L <= 2; ++L) {
            VertexLimits lim = LimitsAt(r, m, L);
            std::vector<double> next = RefinePositions(r, m.positions, L + 1);
            PolarConfig const& cfg = r.GetLevelData(L).poles[0];
            PolarConfig const& nc = r.GetLevelData(L + 1).poles[0];
            // the refined 3-link: radial neighbours of the refined 2-link
            internal::PolarLevel const& NL = r.GetLevelData(L + 1);
            int N = nc.GetValence();
            std::vector<int> link3(N, -1);
            for (int f = 0, base = 0; f < NL.GetNumFaces(); base += NL.faceSizes[f++]) {
                if (NL.faceSizes[f] != 4)
                    continue;
                for (int j = 0; j < N; ++j)
                    for (int k = 0; k < 4; ++k)
                        if (NL.faceVertices[base + k] == nc.link2[j]) {
                            int a = NL.faceVertices[base + (k + 1) % 4],
                                b = NL.faceVertices[base + (k + 3) % 4];
                            bool aIn =
                                std::find(nc.link1.begin(), nc.link1.end(), a) != nc.link1.end() ||
                                std::find(nc.link2.begin(), nc.link2.end(), a) != nc.link2.end();
                            bool bIn =
                                std::find(nc.link1.begin(), nc.link1.end(), b) != nc.link1.end() ||
                                std::find(nc.link2.begin(), nc.link2.end(), b) != nc.link2.end();
                            if (!aIn)
                                link3[j] = a;
                            if (!bIn)
                                link3[j] = b;
                        }
            }
            for (int h = 0; h < cfg.GetValence(); ++h) {
                int j = 2 * h;
                const double B[3] = {1 / 6.0, 4 / 6.0, 1 / 6.0}, D[3] = {-0.5, 0, 0.5};
                const double DD[3] = {1, -2, 1};
                Vec3 x{}, du{}, dv{}, duu{}, duv{}, dvv{};
                for (int i = 0; i < 3; ++i)
                    for (int k = 0; k < 3; ++k) {
                        int jj = (j + k - 1 + N) % N;
                        int v = i == 0 ? nc.link1[jj] : i == 1 ? nc.link2[jj] : link3[jj];
                        ASSERT_GE(v, 0);
                        for (int a = 0; a < 3; ++a) {
                            double p = next[3 * v + a];
                            x[a] += B[i] * B[k] * p;
                            du[a] += D[i] * B[k] * p;
                            dv[a] += B[i] * D[k] * p;
                            duu[a] += DD[i] * B[k] * p;
                            duv[a] += D[i] * D[k] * p;
                            dvv[a] += B[i] * DD[k] * p;
                        }
                    }
                double K, H;
                Vec3 n;
                ASSERT_TRUE(CurvatureFromDerivatives(du, dv, duu, duv, dvv, &K, &H, &n));
                int v = cfg.link1[h];
                EXPECT_EQ(lim.kind[v], LimitKind::Bicubic);
                for (int a = 0; a < 3; ++a) {
                    EXPECT_NEAR(lim.position[3 * v + a], x[a], 1e-12);
                    EXPECT_NEAR(lim.normal[3 * v + a], n[a], 1e-10);
                }
                EXPECT_NEAR(lim.gaussian[v], K, 1e-9 * std::max(1.0, std::fabs(K)));
                EXPECT_NEAR(lim.mean[v], H, 1e-9 * std::max(1.0, std::fabs(H)));
            }
        }
    }
}
