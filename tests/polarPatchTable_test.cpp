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

}  // namespace
}  // namespace far_polar
