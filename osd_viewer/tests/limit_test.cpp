//
// osd_viewer tests: the limit display (--display limit), the patch table's
// surface tessellated on the CPU through Osd::CpuEvaluator::EvalPatches.
//
#include "meshBuffers.h"
#include "pngImage.h"
#include "scene.h"
#include "surface.h"
#include "testUtil.h"

#include <far_polar/error.h>
#include <far_polar/objIO.h>
#include <far_polar/limitTessellation.h>
#include <far_polar/patchSampling.h>
#include <far_polar/polarLimit.h>
#include <far_polar/polarPatchMap.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

using namespace far_polar;
using namespace far_polar::viewer;
using namespace far_polar::viewer::test;

namespace {
std::string const kGlobe = DataMesh("globe.obj");
// Pitch 60 looks down at the globe's north pole (near the image centre).
std::string const kArgs = " --width 320 --height 240 --level 3 --pitch 60 --no-hud ";

double diagonal(ControlMesh const& m) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < m.numVertices; ++i)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], m.positions[3 * i + c]);
            hi[c] = std::max(hi[c], m.positions[3 * i + c]);
        }
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                     (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

std::vector<float> floats(ControlMesh const& m) {
    return std::vector<float>(m.positions.begin(), m.positions.end());
}
}  // namespace

TEST(LimitDisplay, RendersAtTheRequestedSizeNotBlankAndTheSameTwice) {
    std::string dir = TempDir("limit_render");
    for (char const* name : {"/a.png", "/b.png"})
        ASSERT_EQ(RunViewer("--offscreen " + dir + name +
                            " --width 320 --height 240 --scheme split --display limit --level 2 "
                            "--no-hud " +
                            kGlobe),
                  0);
    Image a = ReadPng(dir + "/a.png"), b = ReadPng(dir + "/b.png");
    EXPECT_EQ(a.width, 320);
    EXPECT_EQ(a.height, 240);
    std::set<uint32_t> colours;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        colours.insert(a.rgba[i] | a.rgba[i + 1] << 8 | a.rgba[i + 2] << 16);
    EXPECT_GT(colours.size(), 50u);
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST(LimitDisplay, CurvatureMapDiffersBetweenSchemesNearThePole) {
    std::string dir = TempDir("limit_schemes");
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/c2ps.png --scheme c2ps --display limit" + kArgs +
                        kGlobe),
              0);
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/cc.png --scheme catmark --display limit" + kArgs +
                        kGlobe),
              0);
    Image a = ReadPng(dir + "/c2ps.png"), b = ReadPng(dir + "/cc.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    int cx = a.width / 2, cy = a.height / 2, r = a.height / 8, near = 0, far = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            size_t i = (size_t(y) * a.width + x) * 4;
            int d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(a.rgba[i + c]) - b.rgba[i + c]));
            bool inside = std::abs(x - cx) < r && std::abs(y - cy) < r;
            (inside ? near : far) += d > 24;
        }
    EXPECT_GT(near, r * r / 4) << "Catmull-Clark's curvature star at the pole";
    // The limit colouring also runs with mean curvature and plain shading.
    EXPECT_EQ(RunViewer("--offscreen " + dir + "/m.png --display limit --limit-color mean" + kArgs +
                        kGlobe),
              0);
    EXPECT_EQ(RunViewer("--offscreen " + dir + "/s.png --display limit --limit-color shaded" +
                        kArgs + kGlobe),
              0);
    EXPECT_EQ(RunViewer("--offscreen " + dir + "/x.png --display limit --limit-color loop" + kArgs +
                        kGlobe),
              2);
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

// The bishop's pole 838 has an irregular 2-link (vertex 111, valence 5): its
// 1-2 quads are Far's patches over C^2PS level-1 points, so the limit display
// draws it like any other mesh.
TEST(LimitDisplay, BishopWithAnIrregular2LinkRenders) {
    std::string dir = TempDir("limit_bishop");
    std::string png = dir + "/b.png", err = dir + "/err.txt";
    EXPECT_EQ(RunViewer("--offscreen " + png + " --display limit --width 160 --height 120 " +
                            DataMesh("catmark_bishop.obj"),
                        err),
              0);
    EXPECT_TRUE(std::filesystem::exists(png));
}

// The stencil surfaces are grey (no curvature) at Catmull-Clark extraordinary,
// crease and boundary vertices; the limit surface has curvature at every sample.
TEST(LimitSurface, HasCurvatureEverywhereWhereTheStencilSurfaceHasNot) {
    for (char const* name : {"finger_tips.obj", "polar_cap_convex.obj", "saddle3.obj"}) {
        ControlMesh mesh = ReadObj(DataMesh(name));
        for (auto scheme : {PolarRefiner::Scheme::C2PS, PolarRefiner::Scheme::Catmark}) {
            Surface stencil(mesh, scheme, 2);
            stencil.Evaluate(floats(mesh).data());
            auto const& h0 = stencil.GetValues().hasCurvature;
            size_t grey = std::count(h0.begin(), h0.end(), 0);
            EXPECT_GT(grey, 0u) << name << ": the stencil surface is grey somewhere";
            auto limit = Surface::CreateLimit(mesh, scheme, 4);
            limit->Evaluate(floats(mesh).data());
            SurfaceValues const& v = limit->GetValues();
            ASSERT_EQ((int)v.hasCurvature.size(), limit->GetNumVertices());
            EXPECT_EQ(std::count(v.hasCurvature.begin(), v.hasCurvature.end(), 0), 0) << name;
            for (int i = 0; i < limit->GetNumVertices(); ++i) {
                ASSERT_TRUE(std::isfinite(v.gaussian[i]) && std::isfinite(v.mean[i])) << name;
                double l = std::hypot(v.normals[3 * i], v.normals[3 * i + 1], v.normals[3 * i + 2]);
                ASSERT_NEAR(l, 1.0, 1e-5) << name << " sample " << i;
            }
        }
    }
}

// Positions are the patch table's (double Evaluate at the same ptex points),
// the pole sample is the pole's limit point of eq. (32) and its curvature is
// eq. (32)'s K and H (taken at ptex (1e-4, 1e-4) of a pole corner).
TEST(LimitSurface, SamplesEqualTheDoublePatchEvaluationAndThePoleJet) {
    for (char const* name : {"globe.obj", "cap_valence20.obj", "finger_tips.obj"}) {
        ControlMesh mesh = ReadObj(DataMesh(name));
        int const rate = 4;
        auto limit = Surface::CreateLimit(mesh, PolarRefiner::Scheme::C2PS, rate);
        std::vector<float> control = floats(mesh);
        limit->Evaluate(control.data());
        SurfaceValues const& v = limit->GetValues();
        PolarPatchTable const& T = *limit->GetPatchTable();
        PolarPatchMap map(T);
        std::vector<double> pts = T.ComputePoints(mesh.positions);
        double const size = diagonal(mesh);
        // Walk the ptex faces in the order the surface lays out its grids.
        std::vector<int> rates;
        for (int s : limit->GetRefiner().GetLevelData(0).faceSizes)
            rates.insert(rates.end(), s == 4 ? 1 : s, s == 4 ? rate : rate / 2);
        int at = 0;
        double worst = 0;
        for (int F = 0; F < T.GetNumPtexFaces(); ++F) {
            int R = rates[F];
            for (int i = 0; i <= R; ++i)
                for (int l = 0; l <= R; ++l, ++at) {
                    double P[3], N[3];
                    SamplePositionNormal(T, map, pts, F, double(l) / R, double(i) / R, P, N);
                    for (int c = 0; c < 3; ++c)
                        worst = std::max(worst, std::abs(P[c] - v.positions[3 * at + c]));
                }
        }
        ASSERT_EQ(at, limit->GetNumVertices()) << name;
        EXPECT_LT(worst, 1e-5 * size) << name;
        std::printf("%s: float samples within %.2e of the double patch evaluation (size %.3g)\n",
                    name, worst, size);

        // The pole samples: eq. (32).
        std::vector<PoleJet> jets = ComputePoleJets(limit->GetRefiner(), mesh.positions);
        ASSERT_FALSE(jets.empty()) << name;
        double worstN = 0, worstK = 0, worstH = 0;
        for (PoleJet const& J : jets) {
            int found = 0;
            for (int k = 0; k < limit->GetNumVertices(); ++k) {
                double d = 0;
                for (int c = 0; c < 3; ++c)
                    d = std::max(d, std::abs(v.positions[3 * k + c] - J.limit[c]));
                if (d > 1e-5 * size)
                    continue;
                ++found;
                double dn = 0;
                for (int c = 0; c < 3; ++c)
                    dn = std::max(dn, std::abs(v.normals[3 * k + c] - J.normal[c]));
                EXPECT_LT(dn, 2e-3) << name << ": pole normal";
                double scaleK = std::max(std::abs(J.gaussian), 1.0 / (size * size));
                double scaleH = std::max(std::abs(J.mean), 1.0 / size);
                worstN = std::max(worstN, dn);
                worstK = std::max(worstK, std::abs(v.gaussian[k] - J.gaussian) / scaleK);
                worstH = std::max(worstH, std::abs(v.mean[k] + J.mean) / scaleH);
                EXPECT_LT(std::abs(v.gaussian[k] - J.gaussian), 0.05 * scaleK)
                    << name << ": K " << v.gaussian[k] << " vs " << J.gaussian;
                EXPECT_LT(std::abs(v.mean[k] + J.mean), 0.05 * scaleH)  // shown convex-positive
                    << name << ": H " << v.mean[k] << " vs " << -J.mean;
            }
            EXPECT_GE(found, 2) << name << ": the pole is a corner of every fan triangle's grid";
        }
        std::printf("%s: pole samples against eq. (32): normal %.1e, K %.1e, H %.1e (relative)\n",
                    name, worstN, worstK, worstH);
    }
}

// Away from the poles the C2PS table is Far's patches of the same mesh, so
// both schemes' samples agree there; near a pole they do not.
TEST(LimitSurface, C2psEqualsCatmullClarkAwayFromThePolesOnly) {
    ControlMesh mesh = ReadObj(kGlobe);
    auto a = Surface::CreateLimit(mesh, PolarRefiner::Scheme::C2PS, 4);
    auto b = Surface::CreateLimit(mesh, PolarRefiner::Scheme::Catmark, 4);
    a->Evaluate(floats(mesh).data());
    b->Evaluate(floats(mesh).data());
    ASSERT_EQ(a->GetNumVertices(), b->GetNumVertices());
    auto const &pa = a->GetValues().positions, &pb = b->GetValues().positions;
    std::vector<PoleJet> jets = ComputePoleJets(a->GetRefiner(), mesh.positions);
    ASSERT_EQ(jets.size(), 2u);
    double const size = diagonal(mesh);
    double farGap = 0, nearGap = 0;
    for (int k = 0; k < a->GetNumVertices(); ++k) {
        double toPole = 1e300, gap = 0;
        for (PoleJet const& J : jets)
            toPole = std::min(toPole, std::hypot(pa[3 * k] - J.limit[0], pa[3 * k + 1] - J.limit[1],
                                                 pa[3 * k + 2] - J.limit[2]));
        for (int c = 0; c < 3; ++c)
            gap = std::max(gap, double(std::abs(pa[3 * k + c] - pb[3 * k + c])));
        if (toPole > 0.35 * size)
            farGap = std::max(farGap, gap);
        if (toPole < 0.05 * size)
            nearGap = std::max(nearGap, gap);
    }
    std::printf("globe: C2PS - Catmull-Clark limit samples: %.2e away from the poles, %.2e near\n",
                farGap, nearGap);
    EXPECT_LT(farGap, 1e-6 * size);
    EXPECT_GT(nearGap, 1e-4 * size);
}
// Float second derivatives of the deep ring patches are rounding noise (the
// bug this catches showed K = 3.6 and 8.7 one sample from the globe's poles);
// near each pole the C2PS curvature stays close to the pole's (eq. 32).
TEST(LimitSurface, CurvatureNearThePolesIsCloseToThePoleJet) {
    ControlMesh mesh = ReadObj(kGlobe);
    auto a = Surface::CreateLimit(mesh, PolarRefiner::Scheme::C2PS, 16);
    a->Evaluate(floats(mesh).data());
    std::vector<PoleJet> jets = ComputePoleJets(a->GetRefiner(), mesh.positions);
    ASSERT_EQ(jets.size(), 2u);
    auto const& v = a->GetValues();
    double worst = 0;
    int count = 0;
    for (PoleJet const& J : jets)
        for (int k = 0; k < a->GetNumVertices(); ++k) {
            double d =
                std::hypot(v.positions[3 * k] - J.limit[0], v.positions[3 * k + 1] - J.limit[1],
                           v.positions[3 * k + 2] - J.limit[2]);
            if (d > 0.1)  // within 0.1 of a pole of the (nearly unit) globe
                continue;
            ++count;
            worst = std::max(worst, std::abs(v.gaussian[k] - J.gaussian) / J.gaussian);
        }
    std::printf("globe: %d samples within 0.1 of a pole, K within %.2e (relative) of eq. (32)\n",
                count, worst);
    EXPECT_GT(count, 100);
    EXPECT_LT(worst, 0.05);
}
// The GLSL path (tessellation shaders with Osd's patch basis, OSMesa's 4.5
// core context) draws what the CPU tessellation draws: the same patches at
// the same rates, so the shaded pictures agree but for rasterization.
TEST(LimitDisplay, GlslPatchShadersDrawWhatTheCpuTessellationDraws) {
    std::string dir = TempDir("limit_glsl");
    for (char const* name : {"globe.obj", "finger_tips.obj"}) {
        std::string const common = std::string(" --width 320 --height 240 --level 3 --no-hud ") +
                                   "--scheme split --display limit --limit-color shaded '" +
                                   DataMesh(name) + "'";
        ASSERT_EQ(RunViewer("--offscreen " + dir + "/cpu.png --limit-draw cpu" + common), 0);
        ASSERT_EQ(RunViewer("--offscreen " + dir + "/glsl.png --limit-draw glsl" + common,
                            dir + "/err.txt"),
                  0);
        std::ifstream err(dir + "/err.txt");
        std::string line;
        EXPECT_FALSE(std::getline(err, line)) << "the GLSL path should run here: " << line;
        Image a = ReadPng(dir + "/cpu.png"), b = ReadPng(dir + "/glsl.png");
        ASSERT_EQ(a.rgba.size(), b.rgba.size());
        size_t differ = 0, lit = 0, n = a.rgba.size() / 4;
        for (size_t i = 0; i < a.rgba.size(); i += 4) {
            int d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(a.rgba[i + c]) - b.rgba[i + c]));
            differ += d > 24;
            lit += a.rgba[i] > 100;  // the surface (the background is dark)
        }
        std::printf("%s: %zu of %zu pixels differ by more than 24 (%zu lit)\n", name, differ, n,
                    lit);
        EXPECT_GT(lit, n / 20) << name;
        EXPECT_LT(differ, n / 200) << name << ": GLSL and CPU tessellation should agree";
    }
    // The C2PS Gaussian curvature maps (left half of the split) agree too,
    // looking down at the globe's pole: the GLSL path sums the deep ring
    // patches' points relative to their first point from double points (high
    // + low floats); plain float sums gave a noisy spot at the pole. (The
    // Catmull-Clark half differs in the curvature star: there the CPU path is
    // Osd's float EvalPatches, less precise than those sums.)
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/gc.png --limit-draw cpu --display limit" + kArgs +
                        kGlobe),
              0);
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/gg.png --limit-draw glsl --display limit" + kArgs +
                        kGlobe),
              0);
    Image a = ReadPng(dir + "/gc.png"), b = ReadPng(dir + "/gg.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t differ = 0, n = 0, other = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            size_t i = (size_t(y) * a.width + x) * 4;
            int d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(a.rgba[i + c]) - b.rgba[i + c]));
            if (x < a.width / 2)
                ++n, differ += d > 24;
            else
                other += d > 24;
        }
    std::printf(
        "globe pole, Gaussian map: C2PS %zu of %zu pixels differ by more than 24 "
        "(Catmull-Clark half: %zu)\n",
        differ, n, other);
    EXPECT_LT(differ, n / 1000);
}

// The draws of the GLSL path: runs of at most the budget of tessellated
// vertices (Mesa wraps its 16-bit indices past 65,536 in one draw), every
// patch in exactly one run, a patch over the budget alone.
TEST(LimitDisplay, GlslDrawsSplitByTessellatedVertices) {
    EXPECT_EQ(TessellatedVertices(16.0f), 292);  // 17 x 17 domain points, rounded up to 4
    EXPECT_EQ(TessellatedVertices(1.0f), 4);
    EXPECT_EQ(TessellatedVertices(64.0f), 65 * 65 + 3);
    std::vector<float> levels;
    for (int k = 0; k < 5000; ++k)
        levels.push_back(float(1 << (k % 5)));  // 1, 2, 4, 8, 16
    levels.push_back(200.0f);                   // one patch over the budget
    int const budget = 4096;
    std::vector<int> runs = SplitByTessellatedVertices(levels, budget);
    size_t at = 0;
    for (int count : runs) {
        ASSERT_GT(count, 0);
        int vertices = 0;
        for (int k = 0; k < count; ++k)
            vertices += TessellatedVertices(levels[at + k]);
        if (count > 1) {
            EXPECT_LE(vertices, budget);
        }
        if (at + count < levels.size()) {  // a run ends where the next patch would overflow
            EXPECT_GT(vertices + TessellatedVertices(levels[at + count]), budget);
        }
        at += count;
    }
    EXPECT_EQ(at, levels.size());
    EXPECT_EQ(runs.back(), 1);
    EXPECT_LE(kMaxTessVerticesPerDraw, 65536);
}

// A mesh of a real asset's size: Blender's 64 x 32 UV sphere at level 4
// (C2PS: 50,432 patches, 16 x 16 per ptex face). In 1024-patch draws the
// GLSL path tore it apart (8130 of 19,200 pixels off the CPU tessellation's:
// a draw's 299,008 tessellated vertices wrapped Mesa's 16-bit indices); split
// by tessellated vertices both paths agree pixel by pixel.
TEST(LimitDisplay, GlslAndCpuDrawsAgreeOnA64x32UvSphereAtLevel4) {
    std::string dir = TempDir("limit_sphere64");
    std::string const obj = dir + "/uvsphere64x32.obj";
    WriteUvSphere(obj, 64, 32);
    std::string const common =
        " --width 160 --height 120 --supersample 1 --level 4 --no-hud "
        "--scheme c2ps --display limit --limit-color shaded " +
        obj;
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/cpu.png --limit-draw cpu" + common), 0);
    ASSERT_EQ(
        RunViewer("--offscreen " + dir + "/glsl.png --limit-draw glsl" + common, dir + "/err.txt"),
        0);
    // stderr has the build's progress lines only (no fallback to the CPU tessellation).
    std::ifstream err(dir + "/err.txt");
    int progress = 0;
    for (std::string line; std::getline(err, line);) {
        EXPECT_NE(line.find("osd_viewer: "), std::string::npos) << line;
        EXPECT_EQ(line.find("GLSL limit draw off"), std::string::npos) << line;
        EXPECT_EQ(line.find("no tessellation shaders"), std::string::npos) << line;
        progress += line.find("building C2PS limit surface level 4") != std::string::npos;
    }
    EXPECT_EQ(progress, 1) << "a build of this size says so on stderr";
    Image a = ReadPng(dir + "/cpu.png"), b = ReadPng(dir + "/glsl.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t differ = 0, lit = 0, n = a.rgba.size() / 4;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a.rgba[i + c]) - b.rgba[i + c]));
        differ += d > 24;
        lit += a.rgba[i] > 100;
    }
    std::printf("uvsphere64x32 level 4: %zu of %zu pixels differ by more than 24 (%zu lit)\n",
                differ, n, lit);
    EXPECT_GT(lit, n / 4);
    EXPECT_LT(differ, n / 1000) << "the GLSL limit draw should match the CPU tessellation";
}

// Switching to the bishop in a window keeps the limit display (its patch
// table is built; the gauss fallback is for a table that is refused).
TEST(LimitDisplay, InAWindowTheBishopKeepsTheLimitDisplay) {
    ViewerState state;
    state.meshPaths = {kGlobe, DataMesh("catmark_bishop.obj")};
    state.display = DisplayMode::Limit;
    state.level = 1;
    state.interactive = true;
    Scene scene;
    scene.Update(state);
    ASSERT_EQ(scene.GetNumSurfaces(), 2);
    EXPECT_TRUE(scene.GetSurface(0).IsLimit());
    state.meshIndex = 1;
    state.meshDirty = true;
    EXPECT_NO_THROW(scene.Update(state));
    EXPECT_EQ(state.display, DisplayMode::Limit);
    EXPECT_TRUE(scene.GetSurface(0).IsLimit());
}
