//
// osd_viewer tests: the texture display (--display texture), a checker through
// face-varying channel 0, and --fvar-interpolation.
//
// The UVs the viewer draws (Surface's corners: far_polar's face-varying
// stencil chain evaluated by Osd::CpuEvaluator) are checked against OpenSubdiv
// Far's own face-varying refinement of the same mesh and options
// (Far::PrimvarRefiner::InterpolateFaceVarying) and, on the planar-projected
// dome, against the projection of the refined positions.
//
#include "hud.h"
#include "pngImage.h"
#include "scene.h"
#include "surface.h"
#include "testUtil.h"
#include "ui.h"

#include <far_polar/farDescriptor.h>
#include <far_polar/objIO.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <tuple>

using namespace far_polar;
using namespace far_polar::viewer;
using namespace far_polar::viewer::test;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

std::string const kGlobeUV = DataMesh("globe_uv.obj");  // Blender's UV sphere, y up
std::string const kDomeUV = DataMesh("dome_uv.obj");    // planar-projected UVs, z up
std::string const kGlobe = DataMesh("globe.obj");       // no UVs

// dome_uv.obj (data/tools/make_uv_dome.py): u = (x / s + 1) / 2, v = (y / s + 1) / 2.
double const kDomeRim = std::sin(70.0 * M_PI / 180.0);
double const kDomeRing2 = std::sin(2 * 70.0 / 7 * M_PI / 180.0);  // control ring 2's radius

ControlMesh withMode(std::string const& path, Sdc::Options::FVarLinearInterpolation mode) {
    ControlMesh m = ReadObj(path);
    m.sdcOptions.SetFVarLinearInterpolation(mode);
    return m;
}

struct Point {
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(Point const& s, double w) {
        for (int c = 0; c < 3; ++c)
            p[c] += w * s.p[c];
    }
};

/// One face corner of a refined level: its vertex's position and its UV.
struct Corner {
    double position[3];
    double uv[2];
};

/// Far's uniform refinement of \p m to \p level (positions and channel 0):
/// the distinct (vertex, value) corners of its faces.
std::vector<Corner> farCorners(ControlMesh const& m, int level) {
    std::unique_ptr<Far::TopologyRefiner> r = CreateFarTopologyRefiner(m);
    int numValues = m.fvarChannels[0].numValues;
    r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
    std::vector<Point> P(m.numVertices);
    for (int i = 0; i < m.numVertices; ++i)
        for (int c = 0; c < 3; ++c)
            P[i].p[c] = m.positions[3 * i + c];
    std::vector<Point> UV(numValues);
    for (int i = 0; i < numValues; ++i)
        UV[i] = {{m.fvarChannels[0].values[2 * i], m.fvarChannels[0].values[2 * i + 1], 0.0}};
    Far::PrimvarRefinerReal<double> pr(*r);
    for (int l = 1; l <= level; ++l) {
        std::vector<Point> P1(r->GetLevel(l).GetNumVertices()),
            UV1(r->GetLevel(l).GetNumFVarValues(0));
        pr.Interpolate(l, P, P1);
        pr.InterpolateFaceVarying(l, UV, UV1, 0);
        P.swap(P1);
        UV.swap(UV1);
    }
    Far::TopologyLevel const& L = r->GetLevel(level);
    std::map<std::pair<int, int>, Corner> corners;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        auto fv = L.GetFaceVertices(f);
        auto fu = L.GetFaceFVarValues(f, 0);
        for (int k = 0; k < fv.size(); ++k)
            corners[{fv[k], fu[k]}] = {{P[fv[k]].p[0], P[fv[k]].p[1], P[fv[k]].p[2]},
                                       {UV[fu[k]].p[0], UV[fu[k]].p[1]}};
    }
    std::vector<Corner> out;
    for (auto const& c : corners)
        out.push_back(c.second);
    return out;
}

/// The viewer's corners of \p s (after Evaluate): position of the corner's vertex, its UV.
std::vector<Corner> viewerCorners(Surface const& s) {
    std::vector<Corner> out;
    auto const& P = s.GetValues().positions;
    auto const& cv = s.GetCornerVertices();
    auto const& uv = s.GetCornerUVs();
    for (size_t k = 0; k < cv.size(); ++k)
        out.push_back(
            {{P[3 * cv[k]], P[3 * cv[k] + 1], P[3 * cv[k] + 2]}, {uv[2 * k], uv[2 * k + 1]}});
    return out;
}

double dist3(double const* a, double const* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

/// For every corner of \p ours that \p keep selects: the largest UV distance to
/// the nearest corner of \p far at the same position (within \p posTol); a
/// corner without a Far corner there counts as infinity.
template <typename Keep>
double maxUVDistance(std::vector<Corner> const& ours, std::vector<Corner> const& far, Keep keep,
                     double posTol, int* checked) {
    // Far's corners bucketed by position.
    double const cell = 1e-2;
    auto key = [&](double const* p) {
        return std::make_tuple(std::lround(p[0] / cell), std::lround(p[1] / cell),
                               std::lround(p[2] / cell));
    };
    std::map<std::tuple<long, long, long>, std::vector<int>> buckets;
    for (size_t i = 0; i < far.size(); ++i)
        buckets[key(far[i].position)].push_back(int(i));
    double worst = 0;
    *checked = 0;
    for (Corner const& c : ours) {
        if (!keep(c))
            continue;
        ++*checked;
        auto [x, y, z] = key(c.position);
        double best = INFINITY;
        for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dz = -1; dz <= 1; ++dz) {
                    auto it = buckets.find({x + dx, y + dy, z + dz});
                    if (it == buckets.end())
                        continue;
                    for (int i : it->second)
                        if (dist3(far[i].position, c.position) < posTol)
                            best = std::min(
                                best, std::hypot(far[i].uv[0] - c.uv[0], far[i].uv[1] - c.uv[1]));
                }
        worst = std::max(worst, best);
    }
    return worst;
}

int countCornersAt(Surface const& s, int vertex) {
    return (int)std::count(s.GetCornerVertices().begin(), s.GetCornerVertices().end(),
                           uint32_t(vertex));
}

// Horizontally adjacent pixels whose luminance differs by more than 48: the
// silhouette, and on the texture display the checker's squares and grid lines.
int countEdges(Image const& img) {
    auto lum = [&](int x, int y) {
        unsigned char const* p = &img.rgba[(size_t(y) * img.width + x) * 4];
        return 0.3 * p[0] + 0.59 * p[1] + 0.11 * p[2];
    };
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x + 1 < img.width; ++x)
            n += std::fabs(lum(x + 1, y) - lum(x, y)) > 48 ? 1 : 0;
    return n;
}

std::string readAll(std::string const& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool hasLine(std::vector<std::string> const& lines, std::string const& text) {
    for (auto const& l : lines)
        if (l.find(text) != std::string::npos)
            return true;
    return false;
}

ViewerState textureState(std::string const& path) {
    ViewerState s;
    s.meshPaths = {path};
    s.display = DisplayMode::Texture;
    s.level = 2;
    return s;
}

}  // namespace

// --- the UVs the texture display draws ------------------------------------------

TEST(TextureUVs, CatmullClarkCornersAreFarsFaceVaryingRefinementSeamsIncluded) {
    // Blender's UV sphere: a seam along every pole spoke and a u-seam. Every
    // drawn corner is one of Far's (vertex, value) corners with Far's UV, and
    // there are as many: each seam splits a vertex exactly as Far splits it.
    for (auto mode : {Sdc::Options::FVAR_LINEAR_NONE, Sdc::Options::FVAR_LINEAR_CORNERS_ONLY,
                      Sdc::Options::FVAR_LINEAR_BOUNDARIES, Sdc::Options::FVAR_LINEAR_ALL}) {
        ControlMesh m = withMode(kGlobeUV, mode);
        for (int level = 1; level <= 3; ++level) {
            SCOPED_TRACE("mode " + std::to_string(int(mode)) + " level " + std::to_string(level));
            Surface s(m, PolarRefiner::Scheme::Catmark, level, true);
            std::vector<float> control(m.positions.begin(), m.positions.end());
            s.Evaluate(control.data());
            ASSERT_TRUE(s.HasUVs());
            std::vector<Corner> far = farCorners(m, level), ours = viewerCorners(s);
            EXPECT_EQ(ours.size(), far.size());
            int checked = 0;
            double d = maxUVDistance(
                ours, far, [](Corner const&) { return true; }, 1e-5, &checked);
            EXPECT_EQ(checked, (int)ours.size());
            EXPECT_LT(d, 2e-6) << "float UVs through Osd vs Far's double refinement";
            std::printf(
                "[ info     ] catmark mode %d level %d: %zu corners (Far %zu), max |uv - "
                "Far| %.2e\n",
                int(mode), level, ours.size(), far.size(), d);
        }
    }
}

TEST(TextureUVs, C2psCornersAreFarsAwayFromTheSeamPolesAndKeepEverySeamAtThem) {
    // At the UV sphere's poles (16 UV values at the pole: a seam per spoke) the
    // channel is refined by Far's face-varying rules on the C2PS topology. Away
    // from the polar regions (|y| < 0.3: below control ring 3 of either pole)
    // the corners equal Far's; at every level the pole keeps its 16 values.
    ControlMesh m = withMode(kGlobeUV, Sdc::Options::FVAR_LINEAR_NONE);
    for (int level = 1; level <= 3; ++level) {
        SCOPED_TRACE("level " + std::to_string(level));
        Surface s(m, PolarRefiner::Scheme::C2PS, level, true);
        std::vector<float> control(m.positions.begin(), m.positions.end());
        s.Evaluate(control.data());
        ASSERT_EQ(s.GetNumPoles(), 2);
        std::vector<Corner> far = farCorners(m, level), ours = viewerCorners(s);
        int checked = 0;
        double d = maxUVDistance(
            ours, far, [](Corner const& c) { return std::fabs(c.position[1]) < 0.3; }, 1e-5,
            &checked);
        EXPECT_GT(checked, 50);
        EXPECT_LT(d, 2e-6);
        std::printf("[ info     ] c2ps level %d: %d corners with |y| < 0.3, max |uv - Far| %.2e\n",
                    level, checked, d);
        internal::PolarLevel const& L = s.GetRefiner().GetLevelData(level);
        for (PolarConfig const& pc : L.poles) {
            EXPECT_EQ(pc.GetValence(), 16 << level);
            EXPECT_EQ(countCornersAt(s, pc.pole), 16) << "one UV per control fan triangle";
        }
        for (float t : s.GetCornerUVs())
            ASSERT_TRUE(t >= -1e-6f && t <= 1 + 1e-6f) << "a UV outside the control UVs' hull";
    }
}

TEST(TextureUVs, ContinuousDomeUVsAreTheProjectedPositionsNearThePole) {
    // The dome's UVs are an affine image of the control points' (x, y): where
    // the channel is continuous, the same affine-invariant rules act on both
    // (C2PS at the pole, Catmull-Clark around it), so within two control rings
    // of the pole the refined UVs are the projection of the refined positions.
    // FVAR_LINEAR_ALL (linear UVs) is not: the check must fail there.
    for (auto scheme : {PolarRefiner::Scheme::C2PS, PolarRefiner::Scheme::Catmark}) {
        for (auto mode : {Sdc::Options::FVAR_LINEAR_NONE, Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1,
                          Sdc::Options::FVAR_LINEAR_BOUNDARIES, Sdc::Options::FVAR_LINEAR_ALL}) {
            ControlMesh m = withMode(kDomeUV, mode);
            for (int level = 1; level <= 3; ++level) {
                SCOPED_TRACE((scheme == PolarRefiner::Scheme::C2PS ? "c2ps" : "catmark") +
                             std::string(" mode ") + std::to_string(int(mode)) + " level " +
                             std::to_string(level));
                Surface s(m, scheme, level, true);
                std::vector<float> control(m.positions.begin(), m.positions.end());
                s.Evaluate(control.data());
                EXPECT_EQ(s.GetCornerVertices().size(), size_t(s.GetNumVertices()))
                    << "one island: no vertex split";
                double worst = 0;
                int near = 0;
                for (Corner const& c : viewerCorners(s)) {
                    if (std::hypot(c.position[0], c.position[1]) > kDomeRing2)
                        continue;
                    ++near;
                    worst =
                        std::max({worst, std::fabs(c.uv[0] - (c.position[0] / kDomeRim + 1) / 2),
                                  std::fabs(c.uv[1] - (c.position[1] / kDomeRim + 1) / 2)});
                }
                EXPECT_GT(near, 12);
                std::printf(
                    "[ info     ] dome %s mode %d level %d: %d corners near the pole, "
                    "max |uv - projection| %.2e\n",
                    scheme == PolarRefiner::Scheme::C2PS ? "c2ps" : "catmark", int(mode), level,
                    near, worst);
                if (mode == Sdc::Options::FVAR_LINEAR_ALL)
                    EXPECT_GT(worst, 1e-3) << "linear UVs do not follow the smoothed positions";
                else
                    EXPECT_LT(worst, 2e-6);
            }
        }
    }
}

// --- the default interpolation and the HUD ----------------------------------------

TEST(TextureDisplay, DefaultsToNoneWithoutATagAndOtherwiseToTheTagOrTheFlag) {
    {
        ViewerState s = textureState(kGlobeUV);
        Scene scene;
        scene.Update(s);
        EXPECT_EQ(scene.GetFVarInterpolation(), int(Sdc::Options::FVAR_LINEAR_NONE));
        auto lines = HudLines(s, scene, HudTimings{}, "");
        EXPECT_TRUE(hasLine(lines, "fvar interpolation none (no tag in the file)"));
        EXPECT_TRUE(hasLine(lines, "C2PS on the UVs at 0 of 2 poles"));
    }
    {
        ViewerState s = textureState(kDomeUV);
        Scene scene;
        scene.Update(s);
        EXPECT_TRUE(
            hasLine(HudLines(s, scene, HudTimings{}, ""), "C2PS on the UVs at 1 of 1 poles"));
    }
    std::string dir = TempDir("texture_tag");
    std::string tagged = dir + "/tagged.obj";
    std::ofstream(tagged) << readAll(kDomeUV) << "t facevaryinginterpolateboundary 1/0/0 2\n";
    {
        ViewerState s = textureState(tagged);
        Scene scene;
        scene.Update(s);
        EXPECT_EQ(scene.GetFVarInterpolation(), int(Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1));
        EXPECT_TRUE(hasLine(HudLines(s, scene, HudTimings{}, ""),
                            "fvar interpolation corners-plus1 (the file's tag)"));
    }
    {
        ViewerState s = textureState(tagged);
        ASSERT_TRUE(ParseFVarInterpolation("all", &s.fvarInterpolation));
        Scene scene;
        scene.Update(s);
        EXPECT_EQ(scene.GetFVarInterpolation(), int(Sdc::Options::FVAR_LINEAR_ALL));
        EXPECT_EQ(scene.GetMesh().sdcOptions.GetFVarLinearInterpolation(),
                  Sdc::Options::FVAR_LINEAR_ALL);
        EXPECT_TRUE(hasLine(HudLines(s, scene, HudTimings{}, ""),
                            "fvar interpolation all (--fvar-interpolation)"));
    }
}

TEST(TextureDisplay, AMeshWithoutUVsSaysSoInTheHud) {
    ViewerState s = textureState(kGlobe);
    Scene scene;
    scene.Update(s);
    EXPECT_FALSE(scene.HasUVs());
    for (int i = 0; i < scene.GetNumSurfaces(); ++i)
        EXPECT_FALSE(scene.GetSurface(i).HasUVs());
    EXPECT_TRUE(hasLine(HudLines(s, scene, HudTimings{}, ""), "no UVs (channel 0 missing)"));
    // Other displays say nothing about UVs.
    s.display = DisplayMode::Shaded;
    scene.Update(s);
    EXPECT_FALSE(hasLine(HudLines(s, scene, HudTimings{}, ""), "UVs"));
}

TEST(FVarInterpolationNames, AreTheSixSdcModesInOrder) {
    char const* names[] = {"none",          "corners-only", "corners-plus1",
                           "corners-plus2", "boundaries",   "all"};
    Sdc::Options::FVarLinearInterpolation modes[] = {
        Sdc::Options::FVAR_LINEAR_NONE,          Sdc::Options::FVAR_LINEAR_CORNERS_ONLY,
        Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1, Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2,
        Sdc::Options::FVAR_LINEAR_BOUNDARIES,    Sdc::Options::FVAR_LINEAR_ALL};
    for (int i = 0; i < 6; ++i) {
        int m = -7;
        EXPECT_TRUE(ParseFVarInterpolation(names[i], &m));
        EXPECT_EQ(m, int(modes[i]));
        EXPECT_STREQ(FVarInterpolationName(m), names[i]);
    }
    int m = -7;
    EXPECT_FALSE(ParseFVarInterpolation("linear", &m));
    EXPECT_FALSE(ParseFVarInterpolation("", &m));
    EXPECT_EQ(m, -7);
}

// --- offscreen renders ---------------------------------------------------------------

TEST(TextureDisplay, RendersTheCheckerOffscreen) {
    std::string dir = TempDir("texture_render");
    std::string const args = " --width 320 --height 240 --level 3 --up z --pitch 60 --no-hud ";
    for (char const* d : {"texture", "shaded"})
        ASSERT_EQ(RunViewer("--offscreen " + dir + "/" + d + ".png --scheme split --display " + d +
                            args + kDomeUV),
                  0);
    Image tex = ReadPng(dir + "/texture.png"), shaded = ReadPng(dir + "/shaded.png");
    ASSERT_EQ(tex.width, 320);
    ASSERT_EQ(tex.height, 240);
    int const edgesTex = countEdges(tex), edgesShaded = countEdges(shaded);
    std::printf("[ info     ] edge pixels: texture %d, shaded %d\n", edgesTex, edgesShaded);
    EXPECT_GT(edgesTex, 3 * edgesShaded)
        << "the checker's squares: " << edgesTex << " vs " << edgesShaded << " edge pixels";
    int differ = 0;
    for (size_t i = 0; i < tex.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(tex.rgba[i + c]) - int(shaded.rgba[i + c])) > 40) {
                ++differ;
                break;
            }
    EXPECT_GT(differ, tex.width * tex.height / 10);
}

TEST(TextureDisplay, WithoutUVsDrawsTheShadedDisplayAndSaysSoOnStderr) {
    std::string dir = TempDir("texture_none");
    std::string const args = " --width 320 --height 240 --level 2 --no-hud " + kGlobe;
    std::string err = dir + "/err.txt";
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/t.png --display texture" + args, err), 0);
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/s.png --display shaded" + args), 0);
    EXPECT_EQ(ReadPng(dir + "/t.png").rgba, ReadPng(dir + "/s.png").rgba);
    EXPECT_NE(readAll(err).find("globe.obj: no UVs (channel 0 missing)"), std::string::npos)
        << readAll(err);
}

TEST(TextureDisplay, FVarInterpolationChangesTheGlobesTextureNearThePoles) {
    std::string dir = TempDir("texture_modes");
    std::string const args =
        " --width 320 --height 240 --level 3 --pole 1 --scheme c2ps --display texture --no-hud ";
    for (char const* mode : {"none", "all"})
        ASSERT_EQ(RunViewer("--offscreen " + dir + "/" + mode + ".png --fvar-interpolation " +
                            mode + args + kGlobeUV),
                  0);
    Image a = ReadPng(dir + "/none.png"), b = ReadPng(dir + "/all.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_NE(a.rgba, b.rgba);
}

TEST(TextureDisplay, BadFVarInterpolationExitsTwoWithOneLineAndNoPng) {
    std::string dir = TempDir("texture_bad");
    std::string png = dir + "/out.png", err = dir + "/err.txt";
    for (std::string bad : {"--fvar-interpolation linear", "--fvar-interpolation 3",
                            "--fvar-interpolation", "--display textured"}) {
        SCOPED_TRACE(bad);
        EXPECT_EQ(
            RunViewer("--offscreen " + png + " --display texture " + kGlobeUV + " " + bad, err), 2);
        EXPECT_FALSE(std::filesystem::exists(png));
        std::string text = readAll(err);
        EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
        EXPECT_NE(text.find(bad.substr(0, bad.find(' '))), std::string::npos) << text;
    }
}

TEST(TextureDisplay, KeysTAndF8ShowItAndVCyclesTheInterpolationWithARebuild) {
    ViewerState s;
    Ui ui(&s);
    ui.OnChar('t');
    EXPECT_EQ(s.display, DisplayMode::Texture);
    s.display = DisplayMode::Shaded;
    ui.OnKey(GLFW_KEY_F8, 0);
    EXPECT_EQ(s.display, DisplayMode::Texture);
    ui.OnChar('d');  // the last display wraps to the first
    EXPECT_EQ(s.display, DisplayMode::Cage);
    ASSERT_EQ(s.fvarInterpolation, kFVarFromFile);
    for (int expected : {0, 1, 2, 3, 4, 5, kFVarFromFile}) {
        s.levelDirty = false;
        ui.OnChar('v');
        EXPECT_EQ(s.fvarInterpolation, expected);
        EXPECT_TRUE(s.levelDirty);
    }
}

TEST(TextureUVs, CylinderCapIslandsKeepTheirRimSeamAndStayInTheirIslands) {
    // cylinder_uv.obj (data/tools/make_uv_cylinder.py): the side unrolled into
    // [0, 1] x [0.05, 0.55], each triangle-fan cap a disk of radius 0.2 around
    // (0.25, 0.8) / (0.75, 0.8): a UV seam along each rim, the poles' 1-link.
    // At every level every rim vertex keeps one corner in its cap's island and
    // one in the side's, and every UV stays inside its own island's hull.
    ControlMesh m = withMode(DataMesh("cylinder_uv.obj"), Sdc::Options::FVAR_LINEAR_NONE);
    for (auto scheme : {PolarRefiner::Scheme::C2PS, PolarRefiner::Scheme::Catmark}) {
        for (int level = 1; level <= 3; ++level) {
            SCOPED_TRACE(std::string(scheme == PolarRefiner::Scheme::C2PS ? "c2ps" : "catmark") +
                         " level " + std::to_string(level));
            Surface s(m, scheme, level, true);
            std::vector<float> control(m.positions.begin(), m.positions.end());
            s.Evaluate(control.data());
            if (scheme == PolarRefiner::Scheme::C2PS) {
                ASSERT_EQ(s.GetNumPoles(), 2);
            }
            // Per vertex: which islands its corners lie in (bit 0 side, 1 top cap, 2 bottom cap).
            std::vector<int> islands(s.GetNumVertices(), 0);
            auto const& uv = s.GetCornerUVs();
            for (size_t k = 0; k < s.GetCornerVertices().size(); ++k) {
                double u = uv[2 * k], v = uv[2 * k + 1];
                double top = std::hypot(u - 0.25, v - 0.8), bottom = std::hypot(u - 0.75, v - 0.8);
                int bit = v <= 0.55 + 1e-6       ? 1
                          : top <= 0.2 + 1e-6    ? 2
                          : bottom <= 0.2 + 1e-6 ? 4
                                                 : 0;
                ASSERT_NE(bit, 0) << "UV (" << u << ", " << v << ") outside every island";
                if (bit == 1) {
                    ASSERT_TRUE(u >= -1e-6 && u <= 1 + 1e-6 && v >= 0.05 - 1e-6);
                }
                islands[s.GetCornerVertices()[k]] |= bit;
            }
            int topRim = (int)std::count(islands.begin(), islands.end(), 1 | 2);
            int bottomRim = (int)std::count(islands.begin(), islands.end(), 1 | 4);
            EXPECT_EQ(topRim, 12 << level) << "the top rim: a closed loop of seam vertices";
            EXPECT_EQ(bottomRim, 12 << level);
            EXPECT_EQ(std::count(islands.begin(), islands.end(), 2 | 4), 0);
        }
    }
}

// --- the texture display on the limit surface (--texture-surface limit) ------------

// The limit surface's UV corners (one per sample, channel 0's face-varying
// patches through Osd::CpuEvaluator::EvalPatchesFaceVarying) on the dome, whose
// UVs are an affine image of the control points' (x, y): within two control
// rings of the pole, the pole's own samples included, every sample's UV is the
// projection of its limit position (EvalPatches of the same PatchCoord), C2PS
// and Catmull-Clark; FVAR_LINEAR_ALL (linear UVs) is not, and must fail.
TEST(TextureLimit, DomeLimitUVsAreTheProjectedLimitPositionsUpToThePole) {
    for (auto scheme : {PolarRefiner::Scheme::C2PS, PolarRefiner::Scheme::Catmark})
        for (auto mode : {Sdc::Options::FVAR_LINEAR_NONE, Sdc::Options::FVAR_LINEAR_BOUNDARIES,
                          Sdc::Options::FVAR_LINEAR_ALL}) {
            ControlMesh m = withMode(kDomeUV, mode);
            auto s = Surface::CreateLimit(m, scheme, 8, false, true);
            ASSERT_TRUE(s->HasUVs());
            std::vector<float> control(m.positions.begin(), m.positions.end());
            s->Evaluate(control.data());
            EXPECT_EQ(s->GetCornerVertices().size(), size_t(s->GetNumVertices()));
            EXPECT_EQ(s->GetCornerTriangles(), s->GetTriangles());
            double worst = 0;
            int near = 0, pole = 0;
            for (Corner const& c : viewerCorners(*s)) {
                double r = std::hypot(c.position[0], c.position[1]);
                if (r > kDomeRing2)
                    continue;
                ++near;
                pole += r < 1e-6;
                worst = std::max({worst, std::fabs(c.uv[0] - (c.position[0] / kDomeRim + 1) / 2),
                                  std::fabs(c.uv[1] - (c.position[1] / kDomeRim + 1) / 2)});
            }
            std::printf(
                "[ info     ] limit dome %s mode %d: %d samples near the pole (%d at it), "
                "max |uv - projection| %.2e\n",
                scheme == PolarRefiner::Scheme::C2PS ? "c2ps" : "catmark", int(mode), near, pole,
                worst);
            EXPECT_GT(near, 500);
            EXPECT_GE(pole, 12);  // every pole corner's sample
            if (mode == Sdc::Options::FVAR_LINEAR_ALL)
                EXPECT_GT(worst, 1e-3);
            else
                EXPECT_LT(worst, 2e-6);
        }
}

// Blender's UV sphere (globe_uv.obj): at each pole every fan triangle's
// samples at the pole keep that triangle's own UV, u = (j + 1/2) / 16: 16
// values at each pole, a seam along every spoke; without UVs no corners.
TEST(TextureLimit, SeamPoleSamplesKeepEachFanTrianglesOwnUV) {
    ControlMesh m = withMode(kGlobeUV, Sdc::Options::FVAR_LINEAR_NONE);
    auto s = Surface::CreateLimit(m, PolarRefiner::Scheme::C2PS, 8, false, true);
    std::vector<float> control(m.positions.begin(), m.positions.end());
    s->Evaluate(control.data());
    std::map<int, std::set<long>> uAtPole;  // pole (sign of y) -> u * 32 (odd: (2j + 1) / 32)
    double worst = 0;
    for (Corner const& c : viewerCorners(*s)) {
        if (std::hypot(c.position[0], c.position[2]) > 1e-6)
            continue;
        double k = c.uv[0] * 32;
        worst = std::max(worst, std::fabs(k - std::lround(k)));
        uAtPole[c.position[1] > 0].insert(std::lround(k));
    }
    ASSERT_EQ(uAtPole.size(), 2u);
    for (auto const& [north, us] : uAtPole) {
        EXPECT_EQ(us.size(), 16u) << (north ? "north" : "south");
        for (long k : us)
            EXPECT_EQ(k % 2, 1) << "u = (j + 1/2) / 16";
    }
    EXPECT_LT(worst, 32 * 1e-6);
    EXPECT_FALSE(Surface::CreateLimit(m, PolarRefiner::Scheme::C2PS, 8)->HasUVs());
}

TEST(TextureLimit, FlagKeyAndSceneShowTheTextureOnTheLimitSurface) {
    ViewerState s = textureState(kGlobeUV);
    s.textureOnLimit = true;
    Scene scene;
    scene.Update(s);
    ASSERT_EQ(scene.GetNumSurfaces(), 2);
    for (int i = 0; i < 2; ++i)
        EXPECT_TRUE(scene.GetSurface(i).IsLimit() && scene.GetSurface(i).HasUVs());
    EXPECT_TRUE(hasLine(HudLines(s, scene, HudTimings{}, ""), "limit UVs: the face-varying"));
    Ui ui(&s);
    ui.OnChar('T');
    EXPECT_FALSE(s.textureOnLimit);
    scene.Update(s);
    EXPECT_FALSE(scene.GetSurface(0).IsLimit());
    EXPECT_TRUE(scene.GetSurface(0).HasUVs());
    s.display = DisplayMode::Shaded;
    ui.OnChar('T');
    EXPECT_EQ(s.display, DisplayMode::Texture);
    EXPECT_TRUE(s.textureOnLimit);

    std::string dir = TempDir("texture_limit");
    std::string const args =
        " --width 320 --height 240 --level 3 --pole 1 --scheme c2ps --display texture --no-hud ";
    for (char const* surf : {"refined", "limit"})
        ASSERT_EQ(RunViewer("--offscreen " + dir + "/" + surf + ".png --texture-surface " + surf +
                            args + kGlobeUV),
                  0);
    Image a = ReadPng(dir + "/refined.png"), b = ReadPng(dir + "/limit.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_NE(a.rgba, b.rgba);
    EXPECT_EQ(RunViewer("--offscreen " + dir + "/x.png --texture-surface smooth" + args + kGlobeUV,
                        dir + "/err.txt"),
              2);
    EXPECT_NE(readAll(dir + "/err.txt").find("--texture-surface expects refined or limit"),
              std::string::npos);
}
