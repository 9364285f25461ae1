//
// far_polar tests -- the limit surface as patches (PolarPatchTable,
// PolarPatchMap): ring refinement against the full refiner, exactness at
// refined vertices against CreateLimitRows, Catmull-Clark parity with Far's
// own patch table, continuity across every shared edge, the end cap against
// deep refinement and eq. (32), Osd's CPU evaluator against the double path.
//
#include "farReference.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "testUtils.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;
using Handle = PolarPatchTable::PatchHandle;
using Vec3 = std::array<double, 3>;

double dist(double const* a, double const* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}
Vec3 cross(double const* a, double const* b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(Vec3 v) {
    double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / l, v[1] / l, v[2] / l};
}
double diagonal(ControlMesh const& m) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int v = 0; v < m.numVertices; ++v)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], m.positions[3 * v + c]);
            hi[c] = std::max(hi[c], m.positions[3 * v + c]);
        }
    return dist(lo, hi);
}

// Position and unit normal at a ptex location through the patch map.
struct Sample {
    Vec3 P, N, Ds, Dt;
};
Sample eval(PolarPatchTable const& T, PolarPatchMap const& map, std::vector<double> const& pts,
            int face, double u, double v) {
    Handle h;
    double s, t;
    EXPECT_TRUE(map.FindPatch(face, u, v, &h, &s, &t));
    Sample S;
    T.Evaluate(h, s, t, pts, S.P.data(), S.Ds.data(), S.Dt.data());
    S.N = unit(cross(S.Ds.data(), S.Dt.data()));
    return S;
}

// An asymmetric cap (all Fourier frequencies present) of valence n.
ControlMesh WavyCap(int n) {
    return test::PolarCap(n, 4, [](double r, double t) {
        double x = r * std::cos(t), y = r * std::sin(t);
        return 1.0 - 0.08 * r * r + 0.03 * x * y + 0.01 * x * x * x - 0.02 * std::sin(3 * t) * r;
    });
}

std::vector<ControlMesh> PolarMeshes() {
    return {ReadObj(test::DataPath("globe.obj")), ReadObj(test::DataPath("cap_valence20.obj")),
            ReadObj(test::DataPath("polar_cap_convex.obj")), WavyCap(7)};
}

// Neighbours of every vertex of a level (for walking links outwards).
std::vector<std::vector<int>> adjacency(PolarLevel const& L) {
    std::vector<std::vector<int>> adj(L.numVertices);
    size_t o = 0;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        int s = L.faceSizes[f];
        for (int k = 0; k < s; ++k) {
            int a = L.faceVertices[o + k], b = L.faceVertices[o + (k + 1) % s];
            adj[a].push_back(b);
            adj[b].push_back(a);
        }
        o += s;
    }
    return adj;
}

TEST(PolarRings, RingRefinementEqualsTheFullRefinerLevels1To4) {
    for (ControlMesh const& mesh : PolarMeshes()) {
        PolarRefiner refiner(mesh);
        refiner.RefineUniform(4);
        for (int L = 1; L <= 4; ++L) {
            std::vector<double> full = RefinePositions(refiner, mesh.positions, L);
            PolarLevel const& lev = refiner.GetLevel(L);
            auto adj = adjacency(lev);
            for (int p = 0; p < refiner.GetNumPoles(); ++p) {
                std::vector<double> ring = RefinePolarRings(refiner, mesh.positions, p, L);
                PolarConfig const& cfg = lev.poles[p];
                int N = cfg.GetValence();
                ASSERT_EQ(ring.size(), 3 * (1 + 5 * (size_t)N));
                EXPECT_LT(dist(&ring[0], &full[3 * cfg.pole]), 1e-13) << mesh.name;
                // Rows 1, 2 from the configuration, rows 3..5 walked outwards.
                std::vector<std::vector<int>> rows = {std::vector<int>(N, cfg.pole), cfg.link1,
                                                      cfg.link2};
                for (int k = 3; k <= 5; ++k) {
                    std::vector<int> next(N, -1);
                    for (int j = 0; j < N; ++j) {
                        int q = rows[k - 1][j];
                        for (int x : adj[q])
                            if (x != rows[k - 2][j] && x != rows[k - 1][(j + 1) % N] &&
                                x != rows[k - 1][(j + N - 1) % N])
                                next[j] = x;
                    }
                    rows.push_back(next);
                }
                for (int k = 1; k <= 5; ++k)
                    for (int j = 0; j < N; ++j) {
                        ASSERT_GE(rows[k][j], 0);
                        EXPECT_LT(dist(&ring[3 * (1 + (k - 1) * (size_t)N + j)],
                                       &full[3 * (size_t)rows[k][j]]),
                                  1e-13)
                            << mesh.name << " level " << L << " row " << k << " col " << j;
                    }
            }
        }
    }
}

// Exactness: at the ptex location of every level-L vertex, the patches give
// CreateLimitRows' limit (closed form at the pole, bi-3 rule, Far's masks).
TEST(PolarPatchTable, EqualsTheVertexLimitsOfLevels1To4) {
    for (ControlMesh const& mesh : PolarMeshes()) {
        PolarRefiner refiner(mesh);
        refiner.RefineUniform(4);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        double size = diagonal(mesh);
        for (int L = 1; L <= 4; ++L) {
            LimitRows rows = CreateLimitRows(refiner, L);
            VertexLimits lim = EvaluateLimits(rows, RefineExtended(refiner, mesh.positions, L));
            std::vector<PtexLocation> loc = ComputeVertexLocations(refiner, *T, L);
            double worst = 0.0, worstN = 0.0;
            for (size_t v = 0; v < loc.size(); ++v) {
                Sample S = eval(*T, map, pts, loc[v].face, loc[v].u, loc[v].v);
                worst = std::max(worst, dist(S.P.data(), &lim.position[3 * v]) / size);
                if (lim.kind[v] == LimitKind::Bicubic)
                    worstN = std::max(worstN, dist(S.N.data(), &lim.normal[3 * v]));
            }
            std::printf("%s level %d: %zu vertices, max |patch - limit| / size %.2e, normal %.2e\n",
                        mesh.name.c_str(), L, loc.size(), worst, worstN);
            EXPECT_LT(worst, 1e-12) << mesh.name << " level " << L;
            EXPECT_LT(worstN, 1e-9) << mesh.name << " level " << L;
        }
    }
}

// Uniform bi-3 evaluation of the exact ring patch of level m at polar
// (r, tau) from RefinePolarRings' rows (r 2^m in [2, 4]).
Vec3 exactRing(std::vector<double> const& ring, int N, int m, double r, double tau) {
    double x = std::ldexp(r, m), y = std::ldexp(tau, m);
    int k = std::min(3, (int)std::floor(x)), j = (int)std::floor(y);
    double s = x - k, t = y - j;
    auto B = [](double u, double w[4]) {
        w[0] = (1 - u) * (1 - u) * (1 - u) / 6;
        w[1] = (3 * u * u * u - 6 * u * u + 4) / 6;
        w[2] = (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6;
        w[3] = u * u * u / 6;
    };
    double bs[4], bt[4];
    B(s, bs);
    B(t, bt);
    Vec3 P = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            int row = k - 1 + a, col = (((j - 1 + b) % N) + N) % N;
            double const* q = &ring[3 * (1 + (row - 1) * (size_t)N + col)];
            for (int c = 0; c < 3; ++c)
                P[c] += bs[a] * bt[b] * q[c];
        }
    return P;
}

// Largest distance (over the mesh size) between the end cap of pole \p p and
// the exact ring patches of levels D+1..D+6 at random points of radii
// [2, 4] 2^-m.
double capError(PolarRefiner const& refiner, PolarPatchTable const& T, int p, double size,
                unsigned seed) {
    ControlMesh const& mesh = refiner.GetControlMesh();
    PolarPatchMap map(T);
    std::vector<double> pts = T.ComputePoints(mesh.positions);
    int D = T.GetPolarDepth(), n = T.GetPolePatches()[p].valence;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double worst = 0.0;
    for (int m = D + 1; m <= D + 6; ++m) {
        std::vector<double> ring = RefinePolarRings(refiner, mesh.positions, p, m);
        int N = n << m;
        for (int i = 0; i < 200; ++i) {
            double r = std::ldexp(2.0 + 2.0 * U(rng), -m), tau = n * U(rng);
            Vec3 E = exactRing(ring, N, m, r, tau);
            PtexLocation L = PolarToPtex(T, p, r, tau);
            Sample S = eval(T, map, pts, L.face, L.u, L.v);
            worst = std::max(worst, dist(E.data(), S.P.data()) / size);
        }
    }
    return worst;
}

TEST(PolarEndCap, ErrorBelow1e6OfTheMeshSizeOnTheMeshesOfData) {
    for (char const* name : {"globe.obj", "cap_valence20.obj", "polar_cap_convex.obj",
                             "mushroom.obj", "finger_tips.obj", "saddle3.obj", "saddle4.obj"}) {
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        for (int p = 0; p < refiner.GetNumPoles(); ++p) {
            double e = capError(refiner, *T, p, diagonal(mesh), 7 + p);
            std::printf("end cap, %s pole %d (valence %d), D = %d: max error / size %.3e\n", name,
                        p, T->GetPolePatches()[p].valence, T->GetPolarDepth(), e);
            EXPECT_LT(e, 1e-6) << name << " pole " << p;
        }
    }
}

// The end cap against C^2PS refined D+6 levels (exact ring patches of levels
// D+1..D+6 cover radii [2, 4] 2^-m of the cap), and the pole against eq. (32).
TEST(PolarEndCap, ErrorAgainstDeepRefinementAndThePoleJet) {
    PolarPatchTableFactory::Options opt;
    int D = opt.polarDepth;
    for (int n : {5, 20, 200}) {
        ControlMesh mesh = WavyCap(n);
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner, opt);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        double size = diagonal(mesh);
        std::mt19937 rng(n);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        double worst = capError(refiner, *T, 0, size, n);
        // The pole. Position: every sector's corner (0, 0). Normal: the limit of
        // Ds x Dt / r at r = 0 is Ds x Dst (s radial, t angular). K and H: the
        // cap's quadratic jet at r = 0 from radial derivatives along the rays
        // theta = 0, pi/4, pi/2 (x_u, x_v from Ds, x_uu, x_uv, x_vv from Dss).
        PoleJet jet = ComputePoleJets(refiner, mesh.positions)[0];
        auto const& pp = T->GetPolePatches()[0];
        int N = n << D;
        auto atPole = [&](double theta, Vec3* Ds, Vec3* Dss, Vec3* Dst) {
            double y = theta / (2 * M_PI) * N;
            int j = std::min(N - 1, (int)std::floor(y));
            Handle hd = T->GetPatchHandle(pp.firstPatch[D] + j);  // band 0 of level D
            Vec3 P, Dt, Dtt;
            T->Evaluate(hd, 0.0, y - j, pts, P.data(), Ds->data(), Dt.data(), Dss->data(),
                        Dst->data(), Dtt.data());
            return P;
        };
        double posErr = 0.0, nrmErr = 0.0;
        for (int h = 0; h < n; ++h) {
            Sample S0 = eval(*T, map, pts, pp.cornerPtex[h], 0.0, 0.0);
            posErr = std::max(posErr, dist(S0.P.data(), jet.limit.data()) / size);
        }
        for (int i = 0; i < 64; ++i) {
            Vec3 Ds, Dss, Dst;
            Vec3 P = atPole(2 * M_PI * U(rng), &Ds, &Dss, &Dst);
            posErr = std::max(posErr, dist(P.data(), jet.limit.data()) / size);
            nrmErr = std::max(nrmErr,
                              dist(unit(cross(Ds.data(), Dst.data())).data(), jet.normal.data()));
        }
        Vec3 Du, Dv, Duu, Dvv, Dww, tmp;
        atPole(0.0, &Du, &Duu, &tmp);
        atPole(M_PI / 2, &Dv, &Dvv, &tmp);
        atPole(M_PI / 4, &tmp, &Dww, &tmp);
        Vec3 Duv;
        for (int c = 0; c < 3; ++c)  // Dww = (Duu + 2 Duv + Dvv) / 2 along (1, 1)/sqrt 2
            Duv[c] = Dww[c] - 0.5 * (Duu[c] + Dvv[c]);
        double K, H;
        ASSERT_TRUE(CurvatureFromDerivatives(Du, Dv, Duu, Duv, Dvv, &K, &H));
        double kErr = std::fabs(K - jet.gaussian) / std::fabs(jet.gaussian);
        double hErr = std::fabs(H - jet.mean) / std::fabs(jet.mean);
        std::printf(
            "end cap, valence %d, D = %d: max error / size %.3e over radii [2^-5, 2] 2^-D "
            "(vs D+6 levels); pole position %.1e, normal %.1e; K %.6f vs eq. 32 %.6f (rel. "
            "%.1e), H %.6f vs %.6f (rel. %.1e)\n",
            n, D, worst, posErr, nrmErr, K, jet.gaussian, kErr, H, jet.mean, hErr);
        EXPECT_LT(worst, 1e-6) << "valence " << n;
        EXPECT_LT(posErr, 1e-14) << "valence " << n;
        EXPECT_LT(nrmErr, 1e-9) << "valence " << n;
        // The cap's jet is eq. (32)'s up to the B-spline of the rings' cos and
        // sin terms over N = n 2^D columns, which scales frequency k by
        // (4 + 2 cos(k d)) / 6 = 1 - k^2 d^2 / 6 + ..., d = 2 pi / N: K and H
        // (products of two first and one second derivative) within 4 d^2.
        double spline = 4.0 * std::pow(2 * M_PI / N, 2);
        EXPECT_LT(kErr, spline) << "valence " << n;
        EXPECT_LT(hErr, spline) << "valence " << n;
    }
}

}  // namespace
}  // namespace far_polar
