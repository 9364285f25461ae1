//
// far_polar tests -- the limit surface as patches (PolarPatchTable,
// PolarPatchMap): ring refinement against the full refiner, exactness at
// refined vertices against CreateLimitRows, Catmull-Clark parity with Far's
// own patch table, continuity across every shared edge, the end cap against
// deep refinement and eq. (32), Osd's CPU evaluator against the double path.
//
#include "farReference.h"
#include "far_polar/error.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/objIO.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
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

namespace Osd = OpenSubdiv::Osd;

namespace far_polar {
namespace test {
// The table's ptex regions and pole patches (internal: what PolarPatchMap reads).
std::vector<internal::PtexRegion> const& PtexRegions(PolarPatchTable const& T) {
    return internal::PolarPatchTableAccess::GetPtexRegions(T);
}
std::vector<internal::PolePatches> const& PolePatches(PolarPatchTable const& T) {
    return internal::PolarPatchTableAccess::GetPolePatches(T);
}
}  // namespace test
}  // namespace far_polar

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
    EXPECT_TRUE(internal::FindPatchST(map, face, u, v, &h, &s, &t));
    Sample S;
    T.EvaluateAtPatchCoord(h, s, t, pts, S.P.data(), S.Ds.data(), S.Dt.data());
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

// Poles whose 2-link is irregular: the bishop's pole 838 (2-link vertex 111
// has valence 5) and catmark_pole64 (its 2-link is the boundary).
std::vector<ControlMesh> IrregularPoleMeshes() {
    return {test::LoadShape("catmark_bishop.obj"), test::LoadShape("catmark_pole64.obj")};
}

// Neighbours of every vertex of a level (for walking links outwards).
std::vector<std::vector<int>> adjacency(internal::PolarLevel const& L) {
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

// Rows 1..5 of level L of RefinePolarRings against the refiner's own level L
// (rows 3..5 walked outwards from the links).
void CompareRingsWithTheFullRefiner(std::vector<ControlMesh> const& meshes, int firstLevel,
                                    int lastLevel) {
    for (bool uniformFirstStep : {true, false})
        for (ControlMesh const& mesh : meshes) {
            PolarRefiner::Options ro;
            ro.uniformFirstStep = uniformFirstStep;
            PolarRefiner refiner(mesh, ro);
            refiner.RefineUniform(lastLevel);
            for (int L = firstLevel; L <= lastLevel; ++L) {
                std::vector<double> full = RefinePositions(refiner, mesh.positions, L);
                internal::PolarLevel const& lev = refiner.GetLevelData(L);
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

TEST(PolarRings, RingRefinementEqualsTheFullRefinerLevels1To4) {
    CompareRingsWithTheFullRefiner(PolarMeshes(), 1, 4);
}

// An irregular 2-link: levels 2 and up read links 0-2 only and are exact;
// levels 0 and 1 (which read link 3) are refused.
TEST(PolarRings, IrregularTwoLinksRefineFromLevel2AndRefuseLevels0And1) {
    CompareRingsWithTheFullRefiner(IrregularPoleMeshes(), 2, 3);
    for (ControlMesh const& mesh : IrregularPoleMeshes()) {
        PolarRefiner refiner(mesh);
        int p = refiner.GetNumPoles() - 1;  // the bishop's pole 838, pole64's only pole
        for (int L : {0, 1})
            EXPECT_THROW(RefinePolarRings(refiner, mesh.positions, p, L), Error) << mesh.name;
    }
}

// Exactness: at the ptex location of every level-L vertex, the patches give
// CreateLimitRows' limit (closed form at the pole, bi-3 rule, Far's masks).
TEST(PolarPatchTable, EqualsTheVertexLimitsOfLevels1To4) {
    for (bool uniformFirstStep : {true, false})
        for (ControlMesh const& mesh : PolarMeshes()) {
            PolarRefiner::Options ro;
            ro.uniformFirstStep = uniformFirstStep;
            PolarRefiner refiner(mesh, ro);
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
                std::printf(
                    "%s%s level %d: %zu vertices, max |patch - limit| / size %.2e, normal "
                    "%.2e\n",
                    mesh.name.c_str(), uniformFirstStep ? "" : " (rule 3 in step 1)", L, loc.size(),
                    worst, worstN);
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
    int D = T.GetPolarDepth(), n = test::PolePatches(T)[p].valence;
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
    for (char const* name :
         {"globe.obj", "cap_valence20.obj", "polar_cap_convex.obj", "mushroom.obj",
          "finger_tips.obj", "saddle3.obj", "saddle4.obj", "catmark_bishop.obj",
          "catmark_pole64.obj"}) {  // the last two: irregular 2-links (rings from level 2)
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        for (int p = 0; p < refiner.GetNumPoles(); ++p) {
            double e = capError(refiner, *T, p, diagonal(mesh), 7 + p);
            std::printf("end cap, %s pole %d (valence %d), D = %d: max error / size %.3e\n", name,
                        p, test::PolePatches(*T)[p].valence, T->GetPolarDepth(), e);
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
        auto const& pp = test::PolePatches(*T)[0];
        int N = n << D;
        auto atPole = [&](double theta, Vec3* Ds, Vec3* Dss, Vec3* Dst) {
            double y = theta / (2 * M_PI) * N;
            int j = std::min(N - 1, (int)std::floor(y));
            Handle hd = T->GetPatchHandle(pp.firstPatch[D] + j);  // band 0 of level D
            Vec3 P, Dt, Dtt;
            T->EvaluateAtPatchCoord(hd, 0.0, y - j, pts, P.data(), Ds->data(), Dt.data(),
                                    Dss->data(), Dst->data(), Dtt.data());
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

// The ptex location of polar (r, tau) in ptex face F of pole p, written from
// the documented parametrization (affine regions: solve O + u A + v B; pole
// corners: r = max(u, v) / 2, tau = h + v / 2u or h + 1 - u / 2v).
PtexLocation inverseIn(PolarPatchTable const& T, int F, double r, double tau) {
    auto const& R = test::PtexRegions(T)[F];
    PtexLocation L;
    L.face = F;
    if (R.kind != 2) {  // affine: ring/cap cells (1) and Far's 1-2 quads (3)
        double X[2] = {r - R.O[0], tau - R.O[1]};
        double aa = R.A[0] * R.A[0] + R.A[1] * R.A[1];
        L.u = (X[0] * R.A[0] + X[1] * R.A[1]) / aa;
        L.v = (X[0] * R.B[0] + X[1] * R.B[1]) / aa;
    } else {
        double phi = tau - R.sector;
        if (phi <= 0.5)
            L.u = 2 * r, L.v = 4 * r * phi;
        else
            L.v = 2 * r, L.u = 4 * r * (1 - phi);
    }
    L.u = std::min(std::max(L.u, 0.0), 1.0);
    L.v = std::min(std::max(L.v, 0.0), 1.0);
    return L;
}

bool IsRegularPatch(PolarPatchTable const& T, Handle const& h) {
    return T.GetPatchArrays()[h.arrayIndex].desc.GetType() == Far::PatchDescriptor::REGULAR;
}

// The largest gaps across the shared edges of the polar ptex faces. Normal
// gaps where either side is one of Far's end caps (Gregory basis: tangent
// planes match only at the corners) are kept apart in capNrmErr.
struct Continuity {
    int edges = 0, farEdges = 0;
    int seamSamples = 0;  // ring or cap (kind 1) against Far's 1-2 quad (kind 3) at r = 1
    int seamEdges = 0;    // 3 n per irregular pole: 2n link-corner edges, n quad edges
    double posErr = 0.0, nrmErr = 0.0, capNrmErr = 0.0;
};

// Continuity: both sides of every edge of every polar ptex face (ring/ring,
// ring/end cap inside the pole corners, ring/Far patch at r = 2 -- or, where
// the 2-link is irregular, ring level 2/Far's patches of the 1-2 quads at r =
// 1 -- all n sectors around the pole) give the same position and normal.
void MeasureContinuity(ControlMesh const& mesh, Continuity* out,
                       PolarPatchTableFactory::Options opt = PolarPatchTableFactory::Options()) {
    Continuity& C = *out;
    {
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner, opt);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        double size = diagonal(mesh);
        auto const& regions = test::PtexRegions(*T);
        for (auto const& pp : test::PolePatches(*T))
            C.seamEdges += pp.farQuads ? 3 * pp.valence : 0;
        double& posErr = C.posErr;
        int& edges = C.edges;
        auto compareAt = [&](int F, double u, double v, int G, double ug, double vg, bool normal) {
            Sample a = eval(*T, map, pts, F, u, v), b = eval(*T, map, pts, G, ug, vg);
            posErr = std::max(posErr, dist(a.P.data(), b.P.data()) / size);
            C.seamSamples += (regions[F].kind == 1 && regions[G].kind == 3) ||
                             (regions[F].kind == 3 && regions[G].kind == 1);
            if (!normal)
                return;
            Handle ha, hb;
            double s, t;
            internal::FindPatchST(map, F, u, v, &ha, &s, &t);
            internal::FindPatchST(map, G, ug, vg, &hb, &s, &t);
            double& e = IsRegularPatch(*T, ha) && IsRegularPatch(*T, hb) ? C.nrmErr : C.capNrmErr;
            e = std::max(e, dist(a.N.data(), b.N.data()));
        };
        auto compare = [&](Sample const& a, Sample const& b, bool normal) {
            posErr = std::max(posErr, dist(a.P.data(), b.P.data()) / size);
            if (normal)
                C.nrmErr = std::max(C.nrmErr, dist(a.N.data(), b.N.data()));
        };
        // 1. Polar ptex faces against their polar neighbours.
        for (int F = 0; F < (int)regions.size(); ++F) {
            if (regions[F].kind == 0)
                continue;
            int p = regions[F].pole;
            for (int e = 0; e < 4; ++e) {
                int other = -1;
                for (int i = 1; i < 16; ++i) {
                    double a = i / 16.0;
                    double u = e == 0 ? a : e == 1 ? 1.0 : e == 2 ? a : 0.0;
                    double v = e == 0 ? 0.0 : e == 1 ? a : e == 2 ? 1.0 : a;
                    double ui = e == 3 ? 1e-3 : e == 1 ? 1 - 1e-3 : u;
                    double vi = e == 0 ? 1e-3 : e == 2 ? 1 - 1e-3 : v;
                    int pp;
                    double r, tau, ri, ti;
                    ASSERT_TRUE(PtexToPolar(*T, F, u, v, &pp, &r, &tau));
                    PtexToPolar(*T, F, ui, vi, &pp, &ri, &ti);
                    double ro = 2 * r - ri, to = 2 * tau - ti;
                    int n = test::PolePatches(*T)[p].valence;
                    if (ro > 2.0 || ro < 0.0)
                        continue;  // the Far side (below) or across the pole
                    to = std::fmod(to + n, (double)n);
                    int G = PolarToPtex(*T, p, ro, to).face;
                    if (G == F)
                        continue;
                    other = G;
                    double tauG = tau;
                    if (std::fabs(to - tau) > 1.0)  // across tau = 0 = n
                        tauG = tau < 1.0 ? tau + n : tau - n;
                    PtexLocation LG = inverseIn(*T, G, r, tauG);
                    compareAt(F, u, v, G, LG.u, LG.v, r > 1e-9);
                }
                edges += other >= 0;
            }
        }
        // 2. Ring levels meeting inside the pole corners (r = 4 2^-m) and the
        // end cap meeting the last ring (r = 2 2^-D), through patch handles.
        int D = T->GetPolarDepth();
        for (auto const& pp : test::PolePatches(*T))
            for (int m = std::max(3, pp.firstLevel); m <= D; ++m) {
                int N = pp.valence << m;
                for (int j = 0; j < N; j += std::max(1, N / 37))
                    for (double t : {0.0, 0.3, 1.0}) {
                        Sample a, b;
                        int inner = pp.firstPatch[m] + (3 - pp.firstBand[m]) * N + j;
                        int outer = m > 3 ? pp.firstPatch[m - 1] +
                                                (2 - pp.firstBand[m - 1]) * (N / 2) + j / 2
                                          : -1;
                        T->EvaluateAtPatchCoord(T->GetPatchHandle(inner), 1.0, t, pts, a.P.data(),
                                                a.Ds.data(), a.Dt.data());
                        a.N = unit(cross(a.Ds.data(), a.Dt.data()));
                        if (outer >= 0) {
                            T->EvaluateAtPatchCoord(T->GetPatchHandle(outer), 0.0,
                                                    ((j & 1) + t) / 2, pts, b.P.data(), b.Ds.data(),
                                                    b.Dt.data());
                            b.N = unit(cross(b.Ds.data(), b.Dt.data()));
                            compare(a, b, true);
                        }
                        if (m == D) {  // cap band 1 against ring band 2 of level D
                            Sample c, d;
                            T->EvaluateAtPatchCoord(T->GetPatchHandle(pp.firstPatch[D] + N + j),
                                                    1.0, t, pts, c.P.data(), c.Ds.data(),
                                                    c.Dt.data());
                            T->EvaluateAtPatchCoord(T->GetPatchHandle(pp.firstPatch[D] + 2 * N + j),
                                                    0.0, t, pts, d.P.data(), d.Ds.data(),
                                                    d.Dt.data());
                            c.N = unit(cross(c.Ds.data(), c.Dt.data()));
                            d.N = unit(cross(d.Ds.data(), d.Dt.data()));
                            compare(c, d, true);
                        }
                    }
            }
        // 3. The 1-2 quads against Far's patches of the 2-3 quads (r = 2).
        auto far = test::FarRefiner(mesh, 0);
        Far::PtexIndices ptex(*far);
        Far::TopologyLevel const& FL = far->GetLevel(0);
        for (int p = 0; p < refiner.GetNumPoles(); ++p) {
            PolarConfig const& cfg = refiner.GetLevelData(0).poles[p];
            int n = cfg.GetValence();
            for (int h = 0; h < n; ++h) {
                int a = cfg.link2[h], b = cfg.link2[(h + 1) % n];
                int e = FL.FindEdge(a, b);
                for (int f : FL.GetEdgeFaces(e)) {
                    int G = ptex.GetFaceId(f);
                    if (regions[G].kind != 0)
                        continue;
                    auto fv = FL.GetFaceVertices(f);
                    // Beyond an irregular 2-link (Far's patches on both sides)
                    // a non-quad may follow: the bishop's triangle at vertex 111.
                    if (fv.size() != 4 && test::PolePatches(*T)[p].farQuads)
                        continue;
                    ASSERT_EQ(fv.size(), 4);
                    static const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                    int ka = 0, kb = 0;
                    for (int k = 0; k < 4; ++k)
                        ka = fv[k] == a ? k : ka, kb = fv[k] == b ? k : kb;
                    for (int i = 0; i <= 8; ++i) {
                        double phi = i / 8.0;
                        double ug = corner[ka][0] + phi * (corner[kb][0] - corner[ka][0]);
                        double vg = corner[ka][1] + phi * (corner[kb][1] - corner[ka][1]);
                        PtexLocation L =
                            inverseIn(*T, test::PolePatches(*T)[p].quadPtex[h], 2.0, h + phi);
                        compareAt(L.face, L.u, L.v, G, ug, vg, true);
                    }
                    ++C.farEdges;
                }
            }
        }
        std::printf(
            "%s, D = %d: %d polar ptex edges with a polar neighbour (%d samples on the r = 1 seam "
            "with Far's 1-2 quads), %d 1-2 quad/Far edges at r = 2: max position gap / size "
            "%.2e, normal gap %.2e (%.2e where an end cap of Far's meets it)\n",
            mesh.name.c_str(), opt.polarDepth, edges, C.seamSamples, C.farEdges, posErr, C.nrmErr,
            C.capNrmErr);
    }
}

TEST(PolarPatchTable, ContinuousAcrossEverySharedEdge) {
    for (ControlMesh const& mesh : PolarMeshes()) {
        Continuity C;
        MeasureContinuity(mesh, &C);
        EXPECT_GT(C.edges, 0);
        EXPECT_GT(C.farEdges, 0);
        EXPECT_LT(C.posErr, 1e-9) << mesh.name;
        EXPECT_LT(std::max(C.nrmErr, C.capNrmErr), 1e-6) << mesh.name;
    }
}

TEST(TessellateLimit, TheGlobeIsWatertight) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    auto T = PolarPatchTableFactory::Create(refiner);
    std::vector<double> pts = T->ComputePoints(mesh.positions);
    LimitTessellation tess = TessellateLimit(refiner, *T, pts, 4);
    std::map<std::pair<int, int>, int> directed;
    for (size_t q = 0; q < tess.quads.size(); q += 4)
        for (int k = 0; k < 4; ++k) {
            int a = tess.quads[q + k], b = tess.quads[q + (k + 1) % 4];
            ASSERT_NE(a, b) << "degenerate quad " << q / 4;
            directed[{a, b}] += 1;
        }
    int boundary = 0, nonManifold = 0;
    for (auto const& e : directed) {
        if (e.second != 1)
            ++nonManifold;
        if (!directed.count({e.first.second, e.first.first}))
            ++boundary;
    }
    int V = (int)tess.positions.size() / 3, F = (int)tess.quads.size() / 4;
    int E = (int)directed.size() / 2;
    std::printf(
        "globe tessellated 4x4 per ptex face: %d vertices, %d quads, %d boundary "
        "edges, Euler characteristic %d\n",
        V, F, boundary, V - E + F);
    EXPECT_EQ(boundary, 0);
    EXPECT_EQ(nonManifold, 0);
    EXPECT_EQ(V - E + F, 2);  // a sphere
}

// Catmull-Clark parity: where the table uses Far's patches they are Far's
// own (an independent Far::PatchTable of the whole mesh, same options).
TEST(PolarPatchTable, FarPartEqualsFarsPatchTable) {
    std::vector<ControlMesh> meshes = {
        test::LoadShape("catmark_car.obj"), test::LoadShape("catmark_xord_interior.obj"),
        ReadObj(test::DataPath("globe.obj")), ReadObj(test::DataPath("finger_tips.obj"))};
    for (auto endCap : {PolarPatchTableFactory::Options::EndCap::GregoryBasis,
                        PolarPatchTableFactory::Options::EndCap::BSplineBasis})
        for (ControlMesh const& mesh : meshes) {
            PolarRefiner refiner(mesh);
            PolarPatchTableFactory::Options opt;
            opt.endCap = endCap;
            auto T = PolarPatchTableFactory::Create(refiner, opt);
            PolarPatchMap map(*T);
            std::vector<double> pts = T->ComputePoints(mesh.positions);
            // Far alone.
            auto far = test::FarRefiner(mesh, 0);
            Far::PatchTableFactory::Options po(opt.isolationLevel);
            po.SetEndCapType(endCap == PolarPatchTableFactory::Options::EndCap::GregoryBasis
                                 ? Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS
                                 : Far::PatchTableFactory::Options::ENDCAP_BSPLINE_BASIS);
            po.SetPatchPrecision<double>();
            far->RefineAdaptive(po.GetRefineAdaptiveOptions());
            std::unique_ptr<Far::PatchTable> FT(Far::PatchTableFactory::Create(*far, po));
            Far::StencilTableFactoryReal<double>::Options so;
            so.generateIntermediateLevels = true;
            std::unique_ptr<Far::StencilTableReal<double> const> st(
                Far::StencilTableFactoryReal<double>::Create(*far, so));
            if (auto const* lp = FT->GetLocalPointStencilTable<double>())
                st.reset(Far::StencilTableFactoryReal<double>::AppendLocalPointStencilTable(
                    *far, st.get(), lp));
            std::vector<double> farPts = mesh.positions;
            std::vector<double> refined = test::ApplyTable(*st, mesh.positions);
            farPts.insert(farPts.end(), refined.begin(), refined.end());
            Far::PatchMap FM(*FT);
            std::mt19937 rng(11);
            std::uniform_real_distribution<double> U(0.0, 1.0);
            double worst = 0.0, worstD = 0.0;
            int samples = 0;
            for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
                if (test::PtexRegions(*T)[F].kind != 0)
                    continue;
                for (int i = 0; i < 4; ++i, ++samples) {
                    double u = U(rng), v = U(rng);
                    Sample S = eval(*T, map, pts, F, u, v);
                    auto const* h = FM.FindPatch(F, u, v);
                    ASSERT_NE(h, nullptr);
                    double wP[20], wU[20], wV[20];
                    FT->EvaluateBasis<double>(*h, u, v, wP, wU, wV);
                    auto cvs = FT->GetPatchVertices(*h);
                    Vec3 P = {0, 0, 0}, Du = {0, 0, 0};
                    for (int k = 0; k < cvs.size(); ++k)
                        for (int c = 0; c < 3; ++c) {
                            P[c] += wP[k] * farPts[3 * cvs[k] + c];
                            Du[c] += wU[k] * farPts[3 * cvs[k] + c];
                        }
                    worst = std::max(worst, dist(P.data(), S.P.data()));
                    worstD = std::max(worstD, dist(Du.data(), S.Ds.data()));
                }
            }
            std::printf(
                "%s (%s end caps): %d samples on Far's faces, max |ours - Far| %.2e, "
                "du %.2e\n",
                mesh.name.c_str(),
                endCap == PolarPatchTableFactory::Options::EndCap::GregoryBasis ? "Gregory"
                                                                                : "B-spline",
                samples, worst, worstD);
            EXPECT_GT(samples, 0);
            EXPECT_LT(worst, 1e-12 * diagonal(mesh)) << mesh.name;
            EXPECT_LT(worstD, 1e-10 * diagonal(mesh)) << mesh.name;
        }
}

// Far's level 0 is read again after RefineAdaptive (which may move the
// refiner's levels: at isolation level 10 the factory used to read freed
// memory on finger_tips and crash): the ptex regions made from it equal those
// of the isolation-4 table, and every ptex face has its patches.
TEST(PolarPatchTable, IsolationLevel10GivesTheSamePtexRegions) {
    ControlMesh mesh = ReadObj(test::DataPath("finger_tips.obj"));
    PolarRefiner refiner(mesh);
    PolarPatchTableFactory::Options deep;
    deep.isolationLevel = 10;
    auto T4 = PolarPatchTableFactory::Create(refiner);
    auto T10 = PolarPatchTableFactory::Create(refiner, deep);
    ASSERT_EQ(T4->GetNumPtexFaces(), T10->GetNumPtexFaces());
    PolarPatchMap map(*T10);
    for (int F = 0; F < T10->GetNumPtexFaces(); ++F) {
        auto const &a = test::PtexRegions(*T4)[F], &b = test::PtexRegions(*T10)[F];
        EXPECT_EQ(a.kind, b.kind) << F;
        EXPECT_EQ(a.pole, b.pole) << F;
        EXPECT_EQ(a.sector, b.sector) << F;
        for (int i = 0; i < 2; ++i) {
            EXPECT_EQ(a.O[i], b.O[i]) << F;
            EXPECT_EQ(a.A[i], b.A[i]) << F;
            EXPECT_EQ(a.B[i], b.B[i]) << F;
        }
        Handle h;
        double s, t;
        EXPECT_TRUE(internal::FindPatchST(map, F, 0.5, 0.5, &h, &s, &t)) << F;
    }
}

// Osd: CpuEvaluator::EvalPatches consumes the table (its three buffers) and
// the float stencil tables fill the point buffer through EvalStencils; the
// result equals the double path to float rounding.
struct CoordBuffer {
    std::vector<Osd::PatchCoord> coords;
    Osd::PatchCoord* BindCpuBuffer() { return coords.data(); }
};

TEST(PolarPatchTable, OsdCpuEvaluatorEqualsTheDoubleEvaluation) {
    namespace OsdNS = OpenSubdiv::Osd;
    std::vector<ControlMesh> meshes = PolarMeshes();
    for (ControlMesh& m : IrregularPoleMeshes())  // with Far's Gregory arrays among the 1-2 quads
        meshes.push_back(std::move(m));
    for (ControlMesh const& mesh : meshes) {
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        int V0 = T->GetNumControlVertices(), M = T->GetNumMoments();
        std::unique_ptr<OsdNS::CpuVertexBuffer> buf(
            OsdNS::CpuVertexBuffer::Create(3, T->GetNumPoints()));
        std::vector<float> control(mesh.positions.begin(), mesh.positions.end());
        buf->UpdateData(control.data(), 0, V0);
        auto moments = T->CreateMomentStencilTable<float>();
        auto local = T->CreateLocalPointStencilTable<float>();
        OsdNS::BufferDescriptor src(0, 3, 3), dstM(3 * V0, 3, 3), dstL(3 * (V0 + M), 3, 3);
        OsdNS::CpuEvaluator::EvalStencils(buf.get(), src, buf.get(), dstM, moments.get());
        OsdNS::CpuEvaluator::EvalStencils(buf.get(), src, buf.get(), dstL, local.get());
        // Random points on every ptex face, plus the pole corners' origins.
        CoordBuffer coords;
        std::vector<PtexLocation> where;
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        for (int F = 0; F < T->GetNumPtexFaces(); ++F)
            for (int i = 0; i < 3; ++i) {
                PtexLocation L{F, U(rng), U(rng)};
                where.push_back(L);
                coords.coords.push_back(map.FindPatch(F, L.u, L.v).GetOsdPatchCoord());
            }
        int n = (int)coords.coords.size();
        std::unique_ptr<OsdNS::CpuVertexBuffer> out[6];
        for (auto& o : out)
            o.reset(OsdNS::CpuVertexBuffer::Create(3, n));
        OsdNS::BufferDescriptor d(0, 3, 3);
        ASSERT_TRUE(OsdNS::CpuEvaluator::EvalPatches(
            buf.get(), src, out[0].get(), d, out[1].get(), d, out[2].get(), d, out[3].get(), d,
            out[4].get(), d, out[5].get(), d, n, &coords, T.get()));
        // Float rounding: each output is a sum of basis weight x float point;
        // measure the difference in units of eps_float * sum |w| |P|, the
        // size of the rounding of that sum and of its points.
        double size = diagonal(mesh), worstPos = 0.0, worst[6] = {0, 0, 0, 0, 0, 0};
        double const eps = std::ldexp(1.0, -24);
        for (int i = 0; i < n; ++i) {
            Osd::PatchCoord const& c = coords.coords[i];
            Vec3 R[6];
            T->EvaluateAtPatchCoord(c.handle, c.s, c.t, pts, R[0].data(), R[1].data(), R[2].data(),
                                    R[3].data(), R[4].data(), R[5].data());
            double w[6][20];
            int nw = T->EvaluateBasisAtPatchCoord(c.handle, c.s, c.t, w[0], w[1], w[2], w[3], w[4],
                                                  w[5]);
            int cnt = 0;
            int const* cv = T->GetPatchVertices(c.handle, &cnt);
            for (int k = 0; k < 6; ++k) {
                double scale = 0.0;
                for (int q = 0; q < nw; ++q) {
                    double const* P = &pts[3 * (size_t)cv[q]];
                    scale += std::fabs(w[k][q]) *
                             std::max({std::fabs(P[0]), std::fabs(P[1]), std::fabs(P[2])});
                }
                float const* o = out[k]->BindCpuBuffer() + 3 * i;
                double od[3] = {o[0], o[1], o[2]};
                worst[k] = std::max(worst[k], dist(od, R[k].data()) / (eps * scale));
                if (k == 0)
                    worstPos = std::max(worstPos, dist(od, R[k].data()) / size);
            }
        }
        std::printf(
            "%s: %d points, Osd float vs double: position %.1e of size; in units of "
            "eps_float sum|w||P|: P %.1f, Ds %.1f, Dt %.1f, Dss %.1f, Dst %.1f, Dtt %.1f\n",
            mesh.name.c_str(), n, worstPos, worst[0], worst[1], worst[2], worst[3], worst[4],
            worst[5]);
        EXPECT_LT(worstPos, 1e-6) << mesh.name;
        for (int k = 0; k < 6; ++k)
            EXPECT_LT(worst[k], 64.0) << mesh.name << " output " << k;
    }
}

}  // namespace
}  // namespace far_polar

namespace far_polar {
namespace {

// ---- Poles whose 2-link is irregular: the bishop's pole 838 (2-link vertex
// 111 has valence 5) and catmark_pole64 (its 2-link is the boundary). Their
// 1-2 quads are Far's patches over the C^2PS level-1 points, their rings
// start at level 2.

int NumIrregularPoles(PolarPatchTable const& T) {
    int k = 0;
    for (auto const& pp : test::PolePatches(T))
        k += pp.farQuads;
    return k;
}

TEST(IrregularPoles, EveryPtexFaceIsCoveredAndTheQuadsAreFarsPatchesOnLevel0Ptex) {
    for (ControlMesh const& mesh : IrregularPoleMeshes()) {
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        auto far = test::FarRefiner(mesh, 0);
        ASSERT_EQ(T->GetNumPtexFaces(), Far::PtexIndices(*far).GetNumFaces());
        EXPECT_EQ(NumIrregularPoles(*T), 1) << mesh.name;
        int found = 0, quadSamples = 0;
        for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
            int kind = test::PtexRegions(*T)[F].kind;
            for (int i = 0; i <= 8; ++i)
                for (int l = 0; l <= 8; ++l) {
                    Handle h;
                    double s, t;
                    ASSERT_TRUE(internal::FindPatchST(map, F, l / 8.0, i / 8.0, &h, &s, &t))
                        << mesh.name << " ptex face " << F;
                    Osd::PatchParam const& pp = T->GetPatchParams()[h.patchIndex];
                    EXPECT_EQ(pp.GetFaceId(), F) << mesh.name;
                    Vec3 P;
                    T->EvaluateAtPatchCoord(h, s, t, pts, P.data());
                    EXPECT_TRUE(std::isfinite(P[0] + P[1] + P[2]));
                    ++found;
                    if (kind == 3) {  // a 1-2 quad of the irregular pole: Far's, refined
                        EXPECT_EQ(T->GetPatchKind(h.patchIndex), PolarPatchKind::Far);
                        EXPECT_GE(pp.GetDepth(), 1);
                        // its sub-square (u0, v0, depth) of the level-0 ptex face holds (u, v)
                        double un = l / 8.0, vn = i / 8.0;
                        pp.Normalize(un, vn);
                        EXPECT_GE(un, 0.0);
                        EXPECT_LE(un, 1.0);
                        EXPECT_GE(vn, 0.0);
                        EXPECT_LE(vn, 1.0);
                        ++quadSamples;
                    }
                }
        }
        int n = 0;
        for (auto const& pp : test::PolePatches(*T))
            if (pp.farQuads)
                n = pp.valence;
        std::printf("%s: %d ptex faces, %d samples found, %d on the %d Far-covered 1-2 quads\n",
                    mesh.name.c_str(), T->GetNumPtexFaces(), found, quadSamples, n);
        EXPECT_EQ(quadSamples, 81 * n);
    }
}

// The bishop without its crease tags: pole 838 keeps its valence-5 2-link
// vertex, and Far's patches are exact wherever they are regular (with the
// sharpness-6 creases beyond the isolation level 4 Far's own patches differ
// from its limit masks by up to 3e-3 of the size near them).
ControlMesh SmoothBishop() {
    ControlMesh m = test::LoadShape("catmark_bishop.obj");
    m.creaseVertexPairs.clear();
    m.creaseSharpness.clear();
    m.name += " (crease tags removed)";
    return m;
}

struct AroundThePole {
    double polar = 0, quads = 0, around = 0, normal = 0, capPos = 0, capNormal = 0;
    int nPolar = 0, nQuads = 0, nAround = 0, nCap = 0;
};

// |patch - CreateLimitRows| / size at the ptex locations of the level-L
// vertices in the polar ptex faces of the irregular poles (rings and cap:
// kinds 1, 2; Far's 1-2 quads: kind 3) and on the control faces around their
// 2-links; where the patch is one of Far's end caps, apart.
void MeasureAroundThePole(PolarRefiner const& refiner, PolarPatchTable const& T, int L,
                          AroundThePole* out) {
    ControlMesh const& mesh = refiner.GetControlMesh();
    PolarPatchMap map(T);
    std::vector<double> pts = T.ComputePoints(mesh.positions);
    double size = diagonal(mesh);
    std::vector<uint8_t> near(T.GetNumPtexFaces(), 0);
    {
        auto far = test::FarRefiner(mesh, 0);
        Far::PtexIndices ptex(*far);
        Far::TopologyLevel const& FL = far->GetLevel(0);
        for (int p = 0; p < refiner.GetNumPoles(); ++p) {
            if (!test::PolePatches(T)[p].farQuads)
                continue;
            for (int q : refiner.GetLevelData(0).poles[p].link2)
                for (int f : FL.GetVertexFaces(q)) {
                    int k = FL.GetFaceVertices(f).size() == 4 ? 1 : FL.GetFaceVertices(f).size();
                    for (int c = 0; c < k; ++c)
                        near[ptex.GetFaceId(f) + c] = 1;
                }
        }
    }
    LimitRows rows = CreateLimitRows(refiner, L);
    VertexLimits lim = EvaluateLimits(rows, RefineExtended(refiner, mesh.positions, L));
    std::vector<PtexLocation> loc = ComputeVertexLocations(refiner, T, L);
    AroundThePole& A = *out;
    for (size_t v = 0; v < loc.size(); ++v) {
        auto const& R = test::PtexRegions(T)[loc[v].face];
        bool ours = R.kind != 0 && test::PolePatches(T)[R.pole].farQuads;
        if (!ours && !near[loc[v].face])
            continue;
        Handle h;
        double s, t;
        ASSERT_TRUE(internal::FindPatchST(map, loc[v].face, loc[v].u, loc[v].v, &h, &s, &t));
        Sample S = eval(T, map, pts, loc[v].face, loc[v].u, loc[v].v);
        double e = dist(S.P.data(), &lim.position[3 * v]) / size;
        double en = dist(S.N.data(), &lim.normal[3 * v]);
        if (!IsRegularPatch(T, h)) {
            A.capPos = std::max(A.capPos, e);
            A.capNormal = std::max(A.capNormal, en);
            ++A.nCap;
            continue;
        }
        if (R.kind == 3)
            A.quads = std::max(A.quads, e), ++A.nQuads;
        else if (R.kind != 0)
            A.polar = std::max(A.polar, e), ++A.nPolar;
        else
            A.around = std::max(A.around, e), ++A.nAround;
        if (lim.kind[v] == LimitKind::Bicubic)
            A.normal = std::max(A.normal, en);
    }
    std::printf(
        "%s%s level %d: max |patch - limit| / size: rings and cap %.2e (%d vertices), Far's 1-2 "
        "quads %.2e (%d), Far's faces at the 2-link %.2e (%d); bi-3 normals %.2e; in Far's end "
        "caps (%d vertices) position %.2e, normal %.2e\n",
        mesh.name.c_str(), refiner.GetOptions().uniformFirstStep ? "" : " (rule 3 in step 1)", L,
        A.polar, A.nPolar, A.quads, A.nQuads, A.around, A.nAround, A.normal, A.nCap, A.capPos,
        A.capNormal);
}

// Exactness: the rings, the cap and Far's patches of the 1-2 quads (over the
// C^2PS level-1 points) give CreateLimitRows' limit at the ptex locations of
// the level-L vertices; so do Far's regular patches around the 2-link and --
// at their corners, which every level-L vertex in them is for L < the
// isolation level 4 -- Far's Gregory end caps at the valence-5 vertex
// (positions; their corner normals differ from Far's limit masks by up to
// 1.7e-3 here, Far's own Gregory patches of the same mesh by 3.9e-3).
TEST(IrregularPoles, PatchesEqualTheVertexLimitsOfLevels1To3) {
    for (bool uniformFirstStep : {true, false})
        for (ControlMesh const& mesh : {SmoothBishop(), test::LoadShape("catmark_pole64.obj")}) {
            PolarRefiner::Options ro;
            ro.uniformFirstStep = uniformFirstStep;
            PolarRefiner refiner(mesh, ro);
            refiner.RefineUniform(3);
            auto T = PolarPatchTableFactory::Create(refiner);
            ASSERT_EQ(NumIrregularPoles(*T), 1) << mesh.name;
            bool bishop = mesh.name.find("bishop") != std::string::npos;
            for (int L = 1; L <= 3; ++L) {
                AroundThePole A;
                MeasureAroundThePole(refiner, *T, L, &A);
                EXPECT_GT(A.nPolar, 0);
                EXPECT_GT(A.nQuads, 0);
                EXPECT_LT(A.polar, 1e-12) << mesh.name << " level " << L;
                EXPECT_LT(A.quads, 1e-12) << mesh.name << " level " << L;
                EXPECT_LT(A.normal, 1e-9) << mesh.name << " level " << L;
                if (bishop) {  // pole64's 2-link is the boundary: no faces beyond it
                    EXPECT_GT(A.nAround, 0);
                    EXPECT_GT(A.nCap, 0);
                }
                EXPECT_LT(A.around, 1e-12) << mesh.name << " level " << L;
                EXPECT_LT(A.capPos, 1e-12) << mesh.name << " level " << L;
                // Their normals are Far's: its Gregory corners' tangent planes
                // differ from its limit masks' (reported, not asserted).
            }
        }
}

// The bishop with its creases: the C^2PS part is as exact; Far's patches near
// the sharpness-6 creases differ from the limit masks as Far's own do.
TEST(IrregularPoles, TheCreasedBishopsRingsAndQuadsEqualTheVertexLimits) {
    ControlMesh mesh = test::LoadShape("catmark_bishop.obj");
    PolarRefiner refiner(mesh);
    refiner.RefineUniform(3);
    auto T = PolarPatchTableFactory::Create(refiner);
    for (int L = 1; L <= 3; ++L) {
        AroundThePole A;
        MeasureAroundThePole(refiner, *T, L, &A);
        EXPECT_LT(A.polar, 1e-12) << "level " << L;
        EXPECT_LT(A.quads, 1e-12) << "level " << L;
        EXPECT_LT(A.normal, 1e-9) << "level " << L;
    }
}

// At D = 6 the rings of level 2 meet Far's 1-2 quads at r = 1; at D = 2 the
// last ring does; at D = 1 the end cap does (no ring patches at all).
TEST(IrregularPoles, ContinuousAcrossEverySharedEdgeIncludingTheRadius1Seam) {
    for (int D : {6, 2, 1})
        for (ControlMesh const& mesh : IrregularPoleMeshes()) {
            PolarPatchTableFactory::Options opt;
            opt.polarDepth = D;
            Continuity C;
            MeasureContinuity(mesh, &C, opt);
            EXPECT_GT(C.edges, 0);
            EXPECT_GT(C.seamEdges, 0);
            EXPECT_EQ(C.seamSamples, 15 * C.seamEdges) << mesh.name;  // 15 samples per edge
            EXPECT_LT(C.posErr, 1e-9) << mesh.name << " D = " << D;
            EXPECT_LT(C.nrmErr, 1e-6) << mesh.name << " D = " << D;
        }
}

// Far's end caps at the bishop's valence-5 2-link vertex are approximate (as
// Far's are anywhere): against the same table at isolation level 10, where
// they shrink to 2^-10 of a face, the regular patches of the 1-2 quads are
// unchanged and the difference inside the level-4 end caps is reported.
TEST(IrregularPoles, OnlyFarsEndCapsChangeWithTheIsolationLevel) {
    ControlMesh mesh = SmoothBishop();
    PolarRefiner refiner(mesh);
    PolarPatchTableFactory::Options deep;
    deep.isolationLevel = 10;
    auto T = PolarPatchTableFactory::Create(refiner);
    auto T10 = PolarPatchTableFactory::Create(refiner, deep);
    PolarPatchMap map(*T), map10(*T10);
    std::vector<double> pts = T->ComputePoints(mesh.positions);
    std::vector<double> pts10 = T10->ComputePoints(mesh.positions);
    double size = diagonal(mesh);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double regular = 0.0, cap = 0.0, capN = 0.0;
    int nRegular = 0, nCap = 0;
    for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
        if (test::PtexRegions(*T)[F].kind != 3)
            continue;
        for (int i = 0; i < 400; ++i) {
            double u = U(rng), v = U(rng);
            Handle h;
            double s, t;
            ASSERT_TRUE(internal::FindPatchST(map, F, u, v, &h, &s, &t));
            Sample a = eval(*T, map, pts, F, u, v), b = eval(*T10, map10, pts10, F, u, v);
            double e = dist(a.P.data(), b.P.data()) / size;
            if (IsRegularPatch(*T, h)) {
                regular = std::max(regular, e), ++nRegular;
            } else {
                cap = std::max(cap, e), ++nCap;
                capN = std::max(capN, dist(a.N.data(), b.N.data()));
            }
        }
    }
    std::printf(
        "%s, Far's 1-2 quads, isolation 4 vs 10: regular patches %.2e (%d samples), Far's end "
        "caps %.2e of the size, normals %.2e (%d samples)\n",
        mesh.name.c_str(), regular, nRegular, cap, capN, nCap);
    EXPECT_GT(nRegular, 0);
    EXPECT_GT(nCap, 0);
    EXPECT_LT(regular, 1e-12);
}

// Watertight: the welded tessellation (4 x 4 per ptex face) has the control
// mesh's topology -- no non-manifold edge, 4 open edges per boundary edge of
// the control mesh (the bishop's open base: 24; catmark_pole64's rim: 64) and
// the control mesh's Euler characteristic (bishop 3, pole64 1).
TEST(IrregularPoles, TessellationIsWatertight) {
    for (ControlMesh const& mesh : IrregularPoleMeshes()) {
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        LimitTessellation tess = TessellateLimit(refiner, *T, T->ComputePoints(mesh.positions), 4);
        std::map<std::pair<int, int>, int> directed;
        for (size_t q = 0; q < tess.quads.size(); q += 4)
            for (int k = 0; k < 4; ++k) {
                int a = tess.quads[q + k], b = tess.quads[q + (k + 1) % 4];
                ASSERT_NE(a, b) << "degenerate quad " << q / 4;
                directed[{a, b}] += 1;
            }
        int boundary = 0, nonManifold = 0, undirected = 0;
        for (auto const& e : directed) {
            if (e.second != 1)
                ++nonManifold;
            bool twin = directed.count({e.first.second, e.first.first}) != 0;
            boundary += !twin;
            undirected += twin ? (e.first.first < e.first.second) : 1;
        }
        int V = (int)tess.positions.size() / 3, F = (int)tess.quads.size() / 4;
        std::printf(
            "%s tessellated 4x4 per ptex face: %d vertices, %d quads, %d boundary edges, "
            "Euler characteristic %d\n",
            mesh.name.c_str(), V, F, boundary, V - undirected + F);
        std::map<std::pair<int, int>, int> controlEdges;
        size_t o = 0;
        for (int s : mesh.faceSizes) {
            for (int k = 0; k < s; ++k) {
                int a = mesh.faceVertices[o + k], b = mesh.faceVertices[o + (k + 1) % s];
                controlEdges[{std::min(a, b), std::max(a, b)}] += 1;
            }
            o += s;
        }
        int controlBoundary = 0;
        for (auto const& e : controlEdges)
            controlBoundary += e.second == 1;
        int chi = mesh.numVertices - (int)controlEdges.size() + (int)mesh.faceSizes.size();
        EXPECT_EQ(nonManifold, 0) << mesh.name;
        EXPECT_GT(controlBoundary, 0) << mesh.name;
        EXPECT_EQ(boundary, 4 * controlBoundary) << mesh.name;
        EXPECT_EQ(V - undirected + F, chi) << mesh.name;
    }
}

// Far's patches of level 0 cannot carry the C^2PS level-1 points: isolation
// level 0 is refused for a mesh with an irregular 2-link, naming why.
TEST(IrregularPoles, IsolationLevel0IsRefusedNamingThePoleAndWhy) {
    ControlMesh mesh = test::LoadShape("catmark_bishop.obj");
    PolarRefiner refiner(mesh);
    PolarPatchTableFactory::Options opt;
    opt.isolationLevel = 0;
    try {
        PolarPatchTableFactory::Create(refiner, opt);
        FAIL() << "isolation level 0 accepted";
    } catch (Error const& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("pole 838 (valence 24): 2-link vertex 111 has valence 5 (4 needed); "
                            "its 1-2 quads need Far's patches at isolation level 1 or more"),
                  std::string::npos)
            << what;
    }
    // A mesh whose poles are all regular keeps isolation level 0.
    ControlMesh globe = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner g(globe);
    EXPECT_NO_THROW(PolarPatchTableFactory::Create(g, opt));
}

// Ptex derivatives: Evaluate(PolarPatchCoord) gives derivatives of every ptex
// face with respect to its ptex (u, v) in Far's convention, checked against
// central differences of its positions (h = 1e-5, all four points in the same
// patch; times 2 on sub-faces of non-quads, Far's 2^depth) in the pole
// corners (off their diagonal u = v, where the map has a kink), the link
// corners (sub-faces of the fan triangles), the 1-2 quads and Far's faces
// (quads and sub-faces), on every REGULAR patch. (In Far's Gregory end caps
// Far's own derivatives differ from differences of its positions, by up to
// 1.2e-3 of the size on the bishop: reported.)
TEST(PolarPatchMap, PatchCoordGivesPtexDerivativesAgainstFiniteDifferences) {
    for (ControlMesh const& mesh : {ReadObj(test::DataPath("globe.obj")), WavyCap(7),
                                    test::LoadShape("catmark_bishop.obj")}) {
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        double size = diagonal(mesh);
        std::vector<double> farScale;  // per ptex face: 2 on a sub-face of a non-quad
        for (int n : mesh.faceSizes)
            farScale.insert(farScale.end(), n == 4 ? 1 : n, n == 4 ? 1.0 : 2.0);
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> U(0.05, 0.95);
        double const h = 1e-5;
        double worst[4] = {0, 0, 0, 0};  // by region kind
        double gregory = 0.0;
        int nGregory = 0;
        int count[4] = {0, 0, 0, 0};
        auto position = [&](int F, double u, double v, double* P) {
            T->Evaluate(map.FindPatch(F, u, v), pts, P);
        };
        for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
            int kind = test::PtexRegions(*T)[F].kind;
            for (int i = 0; i < 8; ++i) {
                double u = U(rng), v = U(rng);
                if (kind == 2 && std::fabs(u - v) < 4 * h)
                    continue;
                PolarPatchCoord c = map.FindPatch(F, u, v);
                bool onePatch = true;
                for (auto const& d : {std::array<double, 2>{h, 0}, std::array<double, 2>{-h, 0},
                                      std::array<double, 2>{0, h}, std::array<double, 2>{0, -h}})
                    onePatch &= map.FindPatch(F, u + d[0], v + d[1]).GetPatchHandle().patchIndex ==
                                c.GetPatchHandle().patchIndex;
                if (!onePatch)
                    continue;
                EXPECT_EQ(c.IsPoleCorner(), kind == 2);
                Vec3 P, Du, Dv, a, b, cc, d;
                T->Evaluate(c, pts, P.data(), Du.data(), Dv.data());
                position(F, u + h, v, a.data()), position(F, u - h, v, b.data());
                position(F, u, v + h, cc.data()), position(F, u, v - h, d.data());
                Vec3 fu, fv;
                for (int k = 0; k < 3; ++k) {
                    fu[k] = farScale[F] * (a[k] - b[k]) / (2 * h);
                    fv[k] = farScale[F] * (cc[k] - d[k]) / (2 * h);
                }
                double e = std::max(dist(Du.data(), fu.data()), dist(Dv.data(), fv.data())) / size;
                if (!IsRegularPatch(*T, c.GetPatchHandle())) {  // Far's Gregory end caps: apart
                    gregory = std::max(gregory, e), ++nGregory;
                    continue;
                }
                worst[kind] = std::max(worst[kind], e);
                ++count[kind];
            }
        }
        std::printf(
            "%s: |ptex derivative - central difference| / size: Far's faces %.2e (%d), link "
            "corners and ring quads %.2e (%d), pole corners %.2e (%d), Far's 1-2 quads %.2e (%d); "
            "in Far's Gregory end caps %.2e (%d, Far's own derivatives)\n",
            mesh.name.c_str(), worst[0], count[0], worst[1], count[1], worst[2], count[2], worst[3],
            count[3], gregory, nGregory);
        EXPECT_GT(count[2], 0);
        for (int k = 0; k <= 3; ++k)
            EXPECT_LT(worst[k], 1e-7) << mesh.name << " region kind " << k;
    }
}

// Hole faces have no patches (as in Far) and no tessellation; the rest of
// the surface is tessellated as without them: N x N quads per ptex face of
// every other face (c8ab674 stopped with "no patch at a ptex location").
TEST(TessellateLimit, LeavesHoleFacesOut) {
    for (char const* name : {"catmark_hole_test1.obj", "catmark_hole_test2.obj"}) {
        ControlMesh mesh = test::LoadShape(name);
        ASSERT_FALSE(mesh.holeFaces.empty()) << name;
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<uint8_t> hole(mesh.faceSizes.size(), 0);
        for (int f : mesh.holeFaces)
            hole[f] = 1;
        int expected = 0, ptex = 0;
        for (size_t f = 0; f < mesh.faceSizes.size(); ++f) {
            int k = mesh.faceSizes[f] == 4 ? 1 : mesh.faceSizes[f];
            for (int c = 0; c < k; ++c, ++ptex) {
                Handle h;
                double s, t;
                EXPECT_EQ(internal::FindPatchST(map, ptex, 0.5, 0.5, &h, &s, &t), !hole[f])
                    << name << " " << f;
                if (!hole[f])
                    expected += mesh.faceSizes[f] == 4 ? 4 * 4 : 2 * 2;
            }
        }
        LimitTessellation tess = TessellateLimit(refiner, *T, T->ComputePoints(mesh.positions), 4);
        std::printf("%s: %zu hole faces, %zu quads tessellated (4 x 4 per ptex face)\n", name,
                    mesh.holeFaces.size(), tess.quads.size() / 4);
        EXPECT_EQ((int)tess.quads.size() / 4, expected) << name;
    }
}

// Vertex limits from the patches on a mesh with holes: vertices of visible
// faces are located in them (hole faces have no patches) and equal
// CreateLimitRows' limit; vertices of hole faces only get CreateLimitRows'
// limit itself (c8ab674 stopped with "no patch at a ptex location").
// (hole_test2's sharpness-7.5 crease is deeper than the isolation level, where
// Far's patches differ from its limit masks: left out.)
TEST(EvaluateVertexLimitsFromPatches, HoleMeshesTakeVisibleFacesFirst) {
    for (char const* name : {"catmark_hole_test1.obj", "catmark_hole_test3.obj"}) {
        ControlMesh mesh = test::LoadShape(name);
        PolarRefiner refiner(mesh);
        refiner.RefineUniform(2);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> P, N;
        EvaluateVertexLimitsFromPatches(refiner, *T, 2, mesh.positions, &P, &N);
        VertexLimits lim =
            EvaluateLimits(CreateLimitRows(refiner, 2), RefineExtended(refiner, mesh.positions, 2));
        std::vector<PtexLocation> loc = ComputeVertexLocations(refiner, *T, 2);
        double size = diagonal(mesh), worst = 0.0;
        int onPatches = 0, holeOnly = 0;
        for (size_t v = 0; v < loc.size(); ++v) {
            Handle h;
            double s, t;
            bool found = internal::FindPatchST(map, loc[v].face, loc[v].u, loc[v].v, &h, &s, &t);
            onPatches += found;
            holeOnly += !found;
            worst = std::max(worst, dist(&P[3 * v], &lim.position[3 * v]) / size);
        }
        // Vertices on visible faces: all of them (a vertex of a hole face that
        // a visible face shares is found on the visible face).
        internal::PolarLevel const& L = refiner.GetLevelData(2);
        std::vector<uint8_t> visible(L.numVertices, 0);
        size_t o = 0;
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            for (int k = 0; k < L.faceSizes[f]; ++k)
                if (!L.faceHole[f])
                    visible[L.faceVertices[o + k]] = 1;
            o += L.faceSizes[f];
        }
        int numVisible = (int)std::count(visible.begin(), visible.end(), 1);
        std::printf(
            "%s level 2: %d vertices on patches (%d on visible faces), %d on hole faces "
            "only; max |patches - limit| / size %.2e\n",
            name, onPatches, numVisible, holeOnly, worst);
        EXPECT_EQ(onPatches, numVisible) << name;
        EXPECT_GT(holeOnly, 0) << name;
        EXPECT_LT(worst, 1e-12) << name;
    }
}

// --- PolarPatchTableOptions::polarFacesOnly

// The largest difference of two evaluations (position, first and second
// derivatives; face-varying: value and first derivatives), and whether they
// are bitwise equal.
struct Diff {
    double max = 0.0;
    bool bitwise = true;
    void add(double const* a, double const* b, int n) {
        for (int i = 0; i < n; ++i) {
            max = std::max(max, std::fabs(a[i] - b[i]));
            bitwise = bitwise && a[i] == b[i];
        }
    }
};

Diff evalDiff(PolarPatchTable const& A, Handle const& ha, std::vector<double> const& pa,
              PolarPatchTable const& B, Handle const& hb, std::vector<double> const& pb, double s,
              double t) {
    double a[6][3], b[6][3];
    A.EvaluateAtPatchCoord(ha, s, t, pa, a[0], a[1], a[2], a[3], a[4], a[5]);
    B.EvaluateAtPatchCoord(hb, s, t, pb, b[0], b[1], b[2], b[3], b[4], b[5]);
    Diff d;
    d.add(a[0], b[0], 18);
    return d;
}

Diff fvarDiff(PolarPatchTable const& A, Handle const& ha, std::vector<double> const& pa,
              PolarPatchTable const& B, Handle const& hb, std::vector<double> const& pb, int c,
              double s, double t) {
    int w = A.GetFVarValueWidth(c);
    std::vector<double> a(3 * w), b(3 * w);
    A.EvaluateFaceVaryingAtPatchCoord(ha, s, t, pa, c, &a[0], &a[w], &a[2 * w]);
    B.EvaluateFaceVaryingAtPatchCoord(hb, s, t, pb, c, &b[0], &b[w], &b[2 * w]);
    Diff d;
    d.add(a.data(), b.data(), 3 * w);
    return d;
}

// The table with polarFacesOnly has the full table's ptex regions, no patch
// on the other ptex faces, no Far table where every 2-link is regular (fewer
// Far patches where one is not), and on every polar ptex face the same
// surface at the same ptex locations: bitwise on the C^2PS ring and cap
// patches (the same stencils), within 1e-15 of the size on Far's patches of
// the irregular poles' 1-2 quads (Far refines around them alone: measured
// bitwise too), positions with first and second derivatives, and the
// face-varying values.
TEST(PolarFacesOnly, SameSurfaceOnThePolarFacesAndNoOtherPatches) {
    std::vector<std::pair<ControlMesh, int>> cases = {{test::Globe(16, 6), 6},
                                                      {test::Globe(5, 3), 2},
                                                      {ReadObj(test::DataPath("globe_uv.obj")), 4},
                                                      {test::LoadShape("catmark_bishop.obj"), 6},
                                                      {test::LoadShape("catmark_pole64.obj"), 3}};
    for (auto const& c : cases) {
        ControlMesh const& mesh = c.first;
        PolarRefiner refiner(mesh);
        PolarPatchTableFactory::Options o;
        o.polarDepth = c.second;
        o.generateFVarTables = !mesh.fvarChannels.empty();
        auto full = PolarPatchTableFactory::Create(refiner, o);
        o.polarFacesOnly = true;
        auto lean = PolarPatchTableFactory::Create(refiner, o);
        PolarPatchMap mapF(*full), mapL(*lean);
        std::vector<double> pf = full->ComputePoints(mesh.positions);
        std::vector<double> pl = lean->ComputePoints(mesh.positions);
        std::vector<std::vector<double>> vf, vl;
        for (int ch = 0; ch < lean->GetNumFVarChannels(); ++ch) {
            vf.push_back(full->ComputeFVarPoints(mesh.fvarChannels[ch].values, ch));
            vl.push_back(lean->ComputeFVarPoints(mesh.fvarChannels[ch].values, ch));
        }
        ASSERT_EQ(lean->GetNumFVarChannels(), full->GetNumFVarChannels());
        if (NumIrregularPoles(*full) == 0)
            EXPECT_EQ(lean->GetFarPatchTable(), nullptr) << mesh.name;
        else
            EXPECT_LE(lean->GetFarPatchTable()->GetNumPatchesTotal(),
                      full->GetFarPatchTable()->GetNumPatchesTotal());
        ASSERT_EQ(lean->GetNumPtexFaces(), full->GetNumPtexFaces());
        double size = diagonal(mesh), farMax = 0.0, fvarMax = 0.0;
        bool polarBitwise = true;
        int polarSamples = 0, farSamples = 0;
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        for (int F = 0; F < full->GetNumPtexFaces(); ++F) {
            internal::PtexRegion const &RF = test::PtexRegions(*full)[F],
                                       &RL = test::PtexRegions(*lean)[F];
            ASSERT_EQ(RL.kind, RF.kind);
            Handle hf, hl;
            double s, t, sl, tl;
            if (RF.kind == 0) {
                EXPECT_FALSE(internal::FindPatchST(mapL, F, 0.5, 0.5, &hl, &sl, &tl)) << F;
                continue;
            }
            EXPECT_EQ(RL.pole, RF.pole);
            EXPECT_EQ(RL.sector, RF.sector);
            for (int i = 0; i < 36; ++i) {
                double u = i < 25 ? (i % 5) / 4.0 : U(rng), v = i < 25 ? (i / 5) / 4.0 : U(rng);
                ASSERT_TRUE(internal::FindPatchST(mapF, F, u, v, &hf, &s, &t));
                ASSERT_TRUE(internal::FindPatchST(mapL, F, u, v, &hl, &sl, &tl)) << F;
                EXPECT_EQ(full->GetPatchKind(hf.patchIndex), lean->GetPatchKind(hl.patchIndex));
                bool far = full->GetPatchKind(hf.patchIndex) == PolarPatchKind::Far;
                if (!far) {
                    EXPECT_TRUE(s == sl && t == tl);
                }
                Diff d = evalDiff(*full, hf, pf, *lean, hl, pl, sl, tl);
                for (int ch = 0; ch < lean->GetNumFVarChannels(); ++ch)
                    fvarMax = std::max(
                        fvarMax, fvarDiff(*full, hf, vf[ch], *lean, hl, vl[ch], ch, sl, tl).max);
                if (far)
                    farMax = std::max(farMax, d.max / size), ++farSamples;
                else
                    polarBitwise = polarBitwise && d.bitwise, ++polarSamples;
            }
        }
        std::printf(
            "%s depth %d: %d polar samples (bitwise %d), %d on Far's 1-2 quads (max "
            "difference %.1e of the size), %d face-varying channels (max %.1e)\n",
            mesh.name.c_str(), c.second, polarSamples, (int)polarBitwise, farSamples, farMax,
            lean->GetNumFVarChannels(), fvarMax);
        EXPECT_GT(polarSamples, 0);
        EXPECT_TRUE(polarBitwise) << mesh.name;
        EXPECT_EQ(farSamples > 0, NumIrregularPoles(*full) > 0) << mesh.name;
        EXPECT_LE(farMax, 1e-15) << mesh.name;
        EXPECT_LE(fvarMax, 1e-15) << mesh.name;
    }
}

// With polarFacesOnly, the faces of farFaces get the full table's Far patches
// and the other non-polar faces none: the faces at catmark_val2_interior's
// valence-2 interior vertices (no pole), and faces of the bishop beside its
// poles' own. The same surface: position and first derivatives within 1e-15
// of the size (measured bitwise), second derivatives within 1e-12 of their
// size (measured: bitwise but for Dss at one corner of a Gregory end cap of
// catmark_val2_interior, 1.1e-14 -- Far refines only around the chosen faces,
// and the end cap's points are composed from other refined points). A polar
// face in farFaces is refused.
TEST(PolarFacesOnly, FarFacesGetTheFullTablesFarPatches) {
    for (char const* name : {"catmark_val2_interior.obj", "catmark_bishop.obj"}) {
        ControlMesh mesh = test::LoadShape(name);
        PolarRefiner refiner(mesh);
        Far::TopologyLevel const& L = refiner.GetBaseFarRefiner().GetLevel(0);
        std::vector<int> chosen;  // valence-2 corners, else every 50th face
        for (int v = 0; v < L.GetNumVertices(); ++v)
            if (L.GetVertexEdges(v).size() == 2 && !L.IsVertexBoundary(v))
                for (int f : L.GetVertexFaces(v))
                    chosen.push_back(f);
        auto full = PolarPatchTableFactory::Create(refiner);
        std::vector<int> firstPtex(L.GetNumFaces() + 1, 0);
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            int n = L.GetFaceVertices(f).size();
            firstPtex[f + 1] = firstPtex[f] + (n == 4 ? 1 : n);
            if (chosen.empty() || refiner.GetNumPoles() > 0)
                if (f % 50 == 0 && test::PtexRegions(*full)[firstPtex[f]].kind == 0)
                    chosen.push_back(f);
        }
        std::sort(chosen.begin(), chosen.end());
        chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
        ASSERT_FALSE(chosen.empty()) << name;
        PolarPatchTableFactory::Options o;
        o.polarFacesOnly = true;
        o.farFaces = chosen;
        auto lean = PolarPatchTableFactory::Create(refiner, o);
        PolarPatchMap mapF(*full), mapL(*lean);
        std::vector<double> pf = full->ComputePoints(mesh.positions);
        std::vector<double> pl = lean->ComputePoints(mesh.positions);
        std::vector<uint8_t> isChosen(L.GetNumFaces(), 0);
        for (int f : chosen)
            isChosen[f] = 1;
        double size = diagonal(mesh), dmax[6] = {0};  // P, Ds, Dt, Dss, Dst, Dtt
        int samples = 0;
        for (int f = 0; f < L.GetNumFaces(); ++f)
            for (int F = firstPtex[f]; F < firstPtex[f + 1]; ++F) {
                if (test::PtexRegions(*full)[F].kind != 0)
                    continue;
                Handle hf, hl;
                double s, t, sl, tl;
                if (!isChosen[f]) {
                    EXPECT_FALSE(internal::FindPatchST(mapL, F, 0.5, 0.5, &hl, &sl, &tl))
                        << name << " " << F;
                    continue;
                }
                for (int i = 0; i < 25; ++i) {
                    double u = (i % 5) / 4.0, v = (i / 5) / 4.0;
                    ASSERT_TRUE(internal::FindPatchST(mapF, F, u, v, &hf, &s, &t));
                    ASSERT_TRUE(internal::FindPatchST(mapL, F, u, v, &hl, &sl, &tl))
                        << name << " " << F;
                    double a[6][3], b[6][3];
                    full->EvaluateAtPatchCoord(hf, s, t, pf, a[0], a[1], a[2], a[3], a[4], a[5]);
                    lean->EvaluateAtPatchCoord(hl, sl, tl, pl, b[0], b[1], b[2], b[3], b[4], b[5]);
                    for (int d = 0; d < 6; ++d) {
                        double scale = 0.0, e = 0.0;
                        for (int c = 0; c < 3; ++c) {
                            scale = std::max(scale, std::fabs(a[d][c]));
                            e = std::max(e, std::fabs(a[d][c] - b[d][c]));
                        }
                        dmax[d] = std::max(dmax[d], e / std::max(scale, size));
                    }
                    ++samples;
                }
            }
        std::printf(
            "%s: %zu faces in farFaces, %d samples; largest difference (of the size "
            "or the value) P %.1e, Ds %.1e, Dt %.1e, Dss %.1e, Dst %.1e, Dtt %.1e\n",
            name, chosen.size(), samples, dmax[0], dmax[1], dmax[2], dmax[3], dmax[4], dmax[5]);
        EXPECT_GT(samples, 0);
        for (int d = 0; d < 6; ++d)  // second derivatives: Far's Gregory corners (see above)
            EXPECT_LE(dmax[d], d < 3 ? 1e-15 : 1e-12) << name << " derivative " << d;
        if (refiner.GetNumPoles() > 0) {
            o.farFaces = {refiner.GetLevelData(0).poles[0].fanFaces[0]};
            EXPECT_THROW(PolarPatchTableFactory::Create(refiner, o), Error);
        }
        o.farFaces = {L.GetNumFaces()};
        EXPECT_THROW(PolarPatchTableFactory::Create(refiner, o), Error);
    }
}

}  // namespace
}  // namespace far_polar
