//
// osd_viewer tests: the windowed viewer under Xvfb (GLFW, GLX).
//
#include "pngImage.h"
#include "testUtil.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

using namespace far_polar::viewer;
using namespace far_polar::viewer::test;

namespace {

bool haveXvfb() {
    return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

int runUnderXvfb(std::string const& args, std::string const& errFile) {
    std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' '" + std::string(OSD_VIEWER_EXE) +
                      "' " + args + " 2> '" + errFile + "'";
    int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string readAll(std::string const& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(WindowedViewer, RunsThirtyFramesUnderXvfb) {
    if (!haveXvfb())
        GTEST_SKIP() << "xvfb-run is not installed";
    std::string dir = TempDir("window");
    EXPECT_EQ(runUnderXvfb("--frames 30 --width 480 --height 320 --level 2 --animate '" +
                               DataMesh("globe.obj") + "'",
                           dir + "/err.txt"),
              0)
        << readAll(dir + "/err.txt");
}

TEST(WindowedViewer, GLComputeEvaluatorDrawsWhatTheCpuEvaluatorDraws) {
    if (!haveXvfb())
        GTEST_SKIP() << "xvfb-run is not installed";
    std::string dir = TempDir("window_gpu");
    std::string const common =
        " --frames 3 --width 320 --height 240 --level 2 --pitch 60 "
        "--display gauss --no-hud '" +
        DataMesh("globe.obj") + "'";
    ASSERT_EQ(
        runUnderXvfb("--evaluator cpu --screenshot " + dir + "/cpu.png" + common, dir + "/cpu.txt"),
        0);
    ASSERT_EQ(runUnderXvfb("--evaluator glcompute --screenshot " + dir + "/gpu.png" + common,
                           dir + "/gpu.txt"),
              0);
    // No fallback note: Osd::GLComputeEvaluator really ran.
    EXPECT_EQ(readAll(dir + "/gpu.txt").find("CPU used"), std::string::npos)
        << readAll(dir + "/gpu.txt");
    Image a = ReadPng(dir + "/cpu.png"), b = ReadPng(dir + "/gpu.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t differ = 0, lit = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a.rgba[i + c]) - b.rgba[i + c]));
        differ += d > 16;
        lit += a.rgba[i] > 100;  // the red sphere
    }
    EXPECT_GT(lit, a.rgba.size() / 4 / 10);
    EXPECT_LT(differ, a.rgba.size() / 4 / 100) << "GPU positions should match the CPU ones";
}

TEST(WindowedViewer, LimitDisplayDrawsWithGlslPatchShaders) {
    if (!haveXvfb())
        GTEST_SKIP() << "xvfb-run is not installed";
    std::string dir = TempDir("window_limit");
    ASSERT_EQ(runUnderXvfb("--frames 3 --width 320 --height 240 --level 2 --pitch 60 --no-hud "
                           "--display limit --limit-draw glsl --screenshot " +
                               dir + "/limit.png '" + DataMesh("globe.obj") + "'",
                           dir + "/err.txt"),
              0)
        << readAll(dir + "/err.txt");
    // No fallback note: the window's context has tessellation shaders.
    EXPECT_EQ(readAll(dir + "/err.txt").find("tessellation"), std::string::npos)
        << readAll(dir + "/err.txt");
    Image a = ReadPng(dir + "/limit.png");
    size_t lit = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        lit += a.rgba[i] > 100;  // the red sphere
    EXPECT_GT(lit, a.rgba.size() / 4 / 10);
}

TEST(WindowedViewer, TextureDisplayDrawsTheCheckerWithEitherEvaluator) {
    if (!haveXvfb())
        GTEST_SKIP() << "xvfb-run is not installed";
    std::string dir = TempDir("window_texture");
    std::string const common =
        " --frames 3 --width 320 --height 240 --level 3 --up z --pitch 60 "
        "--no-hud '" +
        DataMesh("dome_uv.obj") + "'";
    struct Run {
        char const *name, *flags;
    };
    for (Run r : {Run{"cpu", "--display texture --evaluator cpu"},
                  Run{"gpu", "--display texture --evaluator glcompute"},
                  Run{"shaded", "--display shaded --evaluator cpu"}}) {
        std::string png = dir + "/" + r.name + ".png", err = dir + "/" + r.name + ".txt";
        ASSERT_EQ(runUnderXvfb(std::string(r.flags) + " --screenshot " + png + common, err), 0)
            << readAll(err);
    }
    EXPECT_EQ(readAll(dir + "/gpu.txt").find("CPU used"), std::string::npos)
        << "Osd::GLComputeEvaluator ran: " << readAll(dir + "/gpu.txt");
    Image cpu = ReadPng(dir + "/cpu.png"), gpu = ReadPng(dir + "/gpu.png"),
          shaded = ReadPng(dir + "/shaded.png");
    ASSERT_EQ(cpu.rgba.size(), gpu.rgba.size());
    ASSERT_EQ(cpu.rgba.size(), shaded.rgba.size());
    size_t differGpu = 0, differShaded = 0;
    for (size_t i = 0; i < cpu.rgba.size(); i += 4) {
        int dg = 0, ds = 0;
        for (int c = 0; c < 3; ++c) {
            dg = std::max(dg, std::abs(int(cpu.rgba[i + c]) - gpu.rgba[i + c]));
            ds = std::max(ds, std::abs(int(cpu.rgba[i + c]) - shaded.rgba[i + c]));
        }
        differGpu += dg > 16;
        differShaded += ds > 40;
    }
    EXPECT_LT(differGpu, cpu.rgba.size() / 4 / 100) << "the same checker with GL compute";
    EXPECT_GT(differShaded, cpu.rgba.size() / 4 / 10) << "the checker, not the shaded surface";
}
