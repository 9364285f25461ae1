//
// osd_viewer tests: --prepare-poles (issue 19) on Blender's default cone: the
// C2PS side is built on the prepared cage, the Catmull-Clark side on the
// original one.
//
#include "hud.h"
#include "options.h"
#include "pngImage.h"
#include "scene.h"
#include "testUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace far_polar;
using namespace far_polar::viewer;
using namespace far_polar::viewer::test;

namespace {
// No pole as made (a 32-gon base, a fan apex without a quad ring); two poles prepared.
std::string const kCone = DataMesh("cone_default.obj");

// Pixels of the left half's square of half-size r about its centre that differ
// (any channel by more than 24) from the same pixels of the right half: the
// split view draws both halves with one camera.
int countHalvesDifferent(Image const& img, int r) {
    int const half = img.width / 2, cx = half / 2, cy = img.height / 2;
    int n = 0;
    for (int y = cy - r; y < cy + r; ++y)
        for (int x = cx - r; x < cx + r; ++x)
            for (int c = 0; c < 3; ++c) {
                int a = img.rgba[(size_t(y) * img.width + x) * 4 + c];
                int b = img.rgba[(size_t(y) * img.width + x + half) * 4 + c];
                if (std::abs(a - b) > 24) {
                    ++n;
                    break;
                }
            }
    return n;
}

std::string readAll(std::string const& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

ViewerState coneState(bool prepare, DisplayMode display = DisplayMode::Gauss) {
    ViewerState s;
    s.meshPaths = {kCone};
    s.level = 2;
    s.display = display;
    s.preparePoles = prepare;
    return s;
}

bool hasLine(std::vector<std::string> const& lines, std::string const& text) {
    for (auto const& l : lines)
        if (l.find(text) != std::string::npos)
            return true;
    return false;
}
}  // namespace

TEST(PreparePoles, FlagParses) {
    char const* argv[] = {"osd_viewer", "--prepare-poles", "x.obj"};
    AppOptions o = ParseOptions(3, const_cast<char**>(argv), "");
    EXPECT_TRUE(o.state.preparePoles);
    char const* plain[] = {"osd_viewer", "x.obj"};
    EXPECT_FALSE(ParseOptions(2, const_cast<char**>(plain), "").state.preparePoles);
}

// The cone's apex framed (pole 0 of the prepared cage, looking down its axis):
// prepared, the C2PS half differs from the Catmull-Clark half around the apex;
// unprepared (no pole: C2PS is Catmull-Clark there, and --pole 0 falls back to
// framing the whole mesh) the halves agree.
TEST(PreparePoles, ConeApexC2psDiffersFromCatmullClarkOnlyWhenPrepared) {
    std::string dir = TempDir("prepare_cone");
    std::string const args =
        " --width 480 --height 240 --level 3 --display gauss --scheme split "
        "--no-hud --pole 0 ";
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/prepared.png --prepare-poles" + args + kCone,
                        dir + "/prepared.err"),
              0);
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/plain.png" + args + kCone, dir + "/plain.err"), 0);
    Image prepared = ReadPng(dir + "/prepared.png"), plain = ReadPng(dir + "/plain.png");
    ASSERT_EQ(prepared.width, 480);
    int const r = prepared.height / 8;
    EXPECT_GT(countHalvesDifferent(prepared, r), r * r / 4)
        << "prepared: C2PS's curvature at the apex should differ from Catmull-Clark's";
    EXPECT_LT(countHalvesDifferent(plain, r), r * r / 50)
        << "unprepared: the cone has no pole, both halves are Catmull-Clark";
    // The stderr report: the apex fan and the poked base, both polar.
    EXPECT_NE(readAll(dir + "/prepared.err").find("cone_default.obj: poles prepared: 2 (of 2"),
              std::string::npos)
        << readAll(dir + "/prepared.err");
    EXPECT_EQ(readAll(dir + "/plain.err").find("poles prepared"), std::string::npos);
}

TEST(PreparePoles, SceneFramesThePreparedPolesAndTheHudCountsThem) {
    ViewerState s = coneState(true);
    Scene scene;
    scene.Update(s);
    EXPECT_EQ(scene.GetNumPreparedPoles(), 2);
    ASSERT_EQ(scene.GetPoles().size(), 2u);
    // The cone (y up): the apex at (0, 1, 0), the poked base centre on the axis at y = -1
    // (placed to match Catmull-Clark's limit, so only near the base plane).
    bool apex = false, base = false;
    for (auto const& p : scene.GetPoles()) {
        EXPECT_NEAR(p.position[0], 0.0f, 1e-6f);
        EXPECT_NEAR(p.position[2], 0.0f, 1e-6f);
        apex = apex || std::abs(p.position[1] - 1.0f) < 1e-6f;
        base = base || std::abs(p.position[1] + 1.0f) < 0.1f;
        EXPECT_GT(p.radius, 0.0f);
    }
    EXPECT_TRUE(apex && base);
    EXPECT_TRUE(hasLine(HudLines(s, scene, HudTimings{}, ""), "poles prepared: 2"));

    ViewerState plainState = coneState(false);
    Scene plain;
    plain.Update(plainState);
    EXPECT_EQ(plain.GetNumPreparedPoles(), -1);
    EXPECT_TRUE(plain.GetPoles().empty());
    EXPECT_FALSE(hasLine(HudLines(plainState, plain, HudTimings{}, ""), "poles prepared"));
}

// The limit display: the patch table is over the prepared level 0, evaluated
// from the original control points; the C2PS limit surface stays inside the
// cone's bounding box and has curvature at (nearly) every sample.
TEST(PreparePoles, LimitDisplayEvaluatesThePreparedPatchTable) {
    ViewerState s = coneState(true, DisplayMode::Limit);
    s.level = 1;
    Scene scene;
    scene.Update(s);
    ASSERT_EQ(scene.GetNumSurfaces(), 2);
    Surface const& c2ps = scene.GetSurface(0);
    ASSERT_TRUE(c2ps.IsLimit());
    ASSERT_NE(c2ps.GetRefiner().GetPreparation(), nullptr);
    EXPECT_EQ(c2ps.GetRefiner().GetNumPoles(), 2);
    SurfaceValues const& v = c2ps.GetValues();
    ASSERT_GT(v.positions.size(), 0u);
    int curved = 0;
    float top = -10;
    for (size_t i = 0; i < v.positions.size() / 3; ++i) {
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(std::isfinite(v.positions[3 * i + c]));
            EXPECT_LE(std::abs(v.positions[3 * i + c]), 1.0f + 1e-5f);
        }
        top = std::max(top, v.positions[3 * i + 1]);
        curved += v.hasCurvature[i];
    }
    EXPECT_GT(curved, int(0.95 * v.hasCurvature.size()));
    // C2PS's limit at the apex pole, below the control apex (y = 1) but close to it.
    EXPECT_LT(top, 1.0f);
    EXPECT_GT(top, 0.5f);
}
