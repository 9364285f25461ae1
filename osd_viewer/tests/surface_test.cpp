//
// osd_viewer tests: the stencil surfaces' curvature (--display gauss, mean,
// lines) at the poles, against far_polar's double-precision limits.
//
#include "surface.h"
#include "scene.h"
#include "testUtil.h"

#include <far_polar/polarLimit.h>
#include <far_polar/polarStencilTableFactory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace far_polar;
using namespace far_polar::viewer;
using namespace far_polar::viewer::test;

namespace {

// far_polar's limits of the level-L vertices in double end to end: the
// per-level chain in double (PolarStencilTableFactoryReal<double>), its
// extended level-L space S_L, the limit rows (EvaluateLimits).
VertexLimits doubleLimits(PolarRefiner const& refiner, ControlMesh const& mesh, int level) {
    PolarStencilTableFactoryReal<double>::Options o;
    o.layout = StencilLayout::PerLevel;
    o.level = level;
    auto chain = PolarStencilTableFactoryReal<double>::Create(refiner, o);
    std::vector<double> buffer = chain.Evaluate(mesh.positions);
    PolarBufferLayout layout(refiner, level);
    int const size = layout.numVertices[level] + layout.numMoments[level];
    auto first = buffer.begin() + 3 * size_t(layout.levelOffset[level]);
    std::vector<double> extended(first, first + 3 * size_t(size));
    return EvaluateLimits(CreateLimitRows(refiner, level), extended);
}

}  // namespace

// A 16 x 8 UV sphere (Blender's layout, two poles of valence 16): at levels
// 4-6 the level-L rings next to a pole are 2^-L of the control rings, and
// their second derivatives from float positions of size 1 were rounding
// noise (K between -34 and 24 next to the pole at level 6, against 1.07 to
// 1.20). Now the curvature in the pole's disc (within the 1-link's radius)
// is as close to the double-precision limit as in the ring around it (1-2
// link radii) and on the equator, for K and H alike.
TEST(PoleCurvature, PoleRegionAsEvenAsTheRingAroundItAtLevels4To6) {
    ControlMesh mesh = UvSphere(16, 8);
    std::vector<float> control(mesh.positions.begin(), mesh.positions.end());
    double const r1 = std::sin(M_PI / 8);  // the 1-link's radius
    for (int level = 4; level <= 6; ++level) {
        Surface s(mesh, PolarRefiner::Scheme::C2PS, level);
        s.Evaluate(control.data());
        VertexLimits ref = doubleLimits(s.GetRefiner(), mesh, level);
        SurfaceValues const& v = s.GetValues();
        // Largest |K - Kref|, |H - Href| in the pole discs, the rings around
        // them, on the equator.
        double errK[3] = {0, 0, 0}, errH[3] = {0, 0, 0};
        int count[3] = {0, 0, 0};
        for (int i = 0; i < s.GetNumVertices(); ++i) {
            if (ref.kind[i] == LimitKind::Catmark)
                continue;
            ASSERT_TRUE(v.hasCurvature[i]) << "level " << level << " vertex " << i;
            double const* p = &ref.position[3 * i];
            double const rho = std::hypot(p[0], p[1]);
            int const zone = std::abs(p[2]) < 0.3 ? 2
                             : p[2] < 0           ? -1
                             : rho < r1           ? 0
                             : rho < 2 * r1       ? 1
                                                  : -1;
            if (zone < 0)
                continue;
            ++count[zone];
            errK[zone] = std::max(errK[zone], std::abs(v.gaussian[i] - ref.gaussian[i]));
            errH[zone] = std::max(errH[zone], std::abs(v.mean[i] + ref.mean[i]));  // convex > 0
        }
        std::printf(
            "level %d: |K - Kref| pole disc %.2e (%d), ring %.2e (%d), equator %.2e (%d);"
            " |H - Href| %.2e, %.2e, %.2e\n",
            level, errK[0], count[0], errK[1], count[1], errK[2], count[2], errH[0], errH[1],
            errH[2]);
        ASSERT_GT(count[0], 100);
        ASSERT_GT(count[1], 100);
        EXPECT_LE(errK[0], 1.5 * std::max(errK[1], errK[2]) + 1e-4) << "level " << level;
        EXPECT_LE(errH[0], 1.5 * std::max(errH[1], errH[2]) + 1e-4) << "level " << level;
        EXPECT_LT(errK[0], 0.03) << "level " << level << ": K ~ 1.1 here";
        EXPECT_LT(errH[0], 0.03) << "level " << level << ": H ~ 1.05 here";
    }
}

// The window's "building ..." frame: a rebuild of the current mesh that makes
// at least Scene::kReportBuildFaces faces (or limit grid quads) is named
// before it starts; small ones and frames without a rebuild are not.
TEST(BuildProgress, PendingBuildNamesBigRebuildsOnly) {
    ViewerState state;
    state.meshPaths = {DataMesh("globe.obj")};
    state.level = 1;
    Scene scene;
    scene.Update(state);
    EXPECT_EQ(scene.PendingBuild(state), "") << "nothing to rebuild";
    long long const faces6 = Scene::EstimateFaces(scene.GetMesh(), 6);
    ASSERT_GE(faces6, Scene::kReportBuildFaces) << "globe.obj at level 6 is big";
    EXPECT_EQ(Scene::EstimateFaces(scene.GetMesh(), 0),
              (long long)scene.GetMesh().faceSizes.size());
    state.level = 2;
    state.levelDirty = true;
    EXPECT_EQ(scene.PendingBuild(state), "") << "level 2 is small";
    state.level = 6;
    std::string const line = scene.PendingBuild(state);
    EXPECT_NE(line.find("building the surfaces level 6 (~" + std::to_string(faces6) + " faces"),
              std::string::npos)
        << line;
    state.level = 1;
    state.display = DisplayMode::Limit;  // into the limit display: a rebuild, 4 x 4 grids
    EXPECT_EQ(scene.PendingBuild(state), "");
}
