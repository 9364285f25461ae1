//
// osd_viewer tests: offscreen renders through OSMesa (the real executable).
//
#include "pngImage.h"
#include "testUtil.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

using namespace far_polar::viewer;
using namespace far_polar::viewer::test;

namespace {
// The globe: two valence-16 poles on the y axis; pitch 60 looks at the north pole.
std::string const kGlobe = DataMesh("globe.obj");
std::string const kArgs = " --width 320 --height 240 --level 3 --pitch 60 --no-hud ";

int countDifferent(Image const& a, Image const& b, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.rgba[(size_t(y) * a.width + x) * 4 + c]) -
                             int(b.rgba[(size_t(y) * b.width + x) * 4 + c])) > 24) {
                    ++n;
                    break;
                }
    return n;
}
}  // namespace

TEST(OffscreenRender, HasTheRequestedSizeAndIsNotBlank) {
    std::string dir = TempDir("size");
    ASSERT_EQ(RunViewer("--offscreen " + dir +
                        "/g.png --width 320 --height 240 --scheme split "
                        "--display gauss --level 2 " +
                        kGlobe),
              0);
    Image img = ReadPng(dir + "/g.png");
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    std::set<uint32_t> colours;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
        colours.insert(img.rgba[i] | img.rgba[i + 1] << 8 | img.rgba[i + 2] << 16);
    EXPECT_GT(colours.size(), 50u);
}

TEST(OffscreenRender, IsTheSameOnTwoRuns) {
    std::string dir = TempDir("repeat");
    for (char const* name : {"/a.png", "/b.png"})
        ASSERT_EQ(RunViewer("--offscreen " + dir + name + kArgs + "--display mean " + kGlobe), 0);
    Image a = ReadPng(dir + "/a.png"), b = ReadPng(dir + "/b.png");
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST(OffscreenRender, DiffersBetweenSchemesNearPole) {
    std::string dir = TempDir("schemes");
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/c2ps.png --scheme c2ps --display gauss" + kArgs +
                        kGlobe),
              0);
    ASSERT_EQ(RunViewer("--offscreen " + dir + "/cc.png --scheme catmark --display gauss" + kArgs +
                        kGlobe),
              0);
    Image a = ReadPng(dir + "/c2ps.png"), b = ReadPng(dir + "/cc.png");
    ASSERT_EQ(a.width, b.width);
    // Looking down at the north pole: it projects near the image centre.
    int cx = a.width / 2, cy = a.height / 2, r = a.height / 8;
    int near = countDifferent(a, b, cx - r, cy - r, cx + r, cy + r);
    EXPECT_GT(near, r * r / 4) << "the curvature maps should differ around the pole";
}

TEST(OffscreenRender, BadInputExitsTwoWithoutPng) {
    std::string dir = TempDir("bad");
    std::string bad = dir + "/bad.obj";
    std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nf 1 2 x\n";
    std::string png = dir + "/out.png", err = dir + "/err.txt";
    EXPECT_EQ(RunViewer("--offscreen " + png + " " + bad, err), 2);
    EXPECT_FALSE(std::filesystem::exists(png));
    std::ifstream in(err);
    std::string line, rest;
    std::getline(in, line);
    EXPECT_NE(line.find("bad.obj:3"), std::string::npos) << line;
    EXPECT_FALSE(std::getline(in, rest)) << "one line only";
    EXPECT_EQ(RunViewer("--offscreen " + png + " " + dir + "/missing.obj"), 2);
    EXPECT_EQ(RunViewer("--offscreen " + png + " --level 7 " + kGlobe), 2);
    EXPECT_EQ(RunViewer("--offscreen " + png + " --scheme loop " + kGlobe), 2);
    EXPECT_EQ(RunViewer("--offscreen " + png + " --width -3 " + kGlobe), 2);
    EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(OffscreenRender, HelpListsKeysAndFlags) {
    std::string dir = TempDir("help");
    std::string out = dir + "/help.txt";
    ASSERT_EQ(std::system(("'" + std::string(OSD_VIEWER_EXE) + "' --help > " + out).c_str()), 0);
    std::ifstream in(out);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char const* s : {"--offscreen", "--scheme", "--display", "--frames", "--level",
                          "keys:", "screenshot", "GLComputeEvaluator", "frame the mesh",
                          "--fvar-interpolation", "corners-plus2", "texture display"})
        EXPECT_NE(text.find(s), std::string::npos) << s;
}
