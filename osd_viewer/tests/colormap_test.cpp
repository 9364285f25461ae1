//
// osd_viewer tests: the curvature colour map and its shared scale.
//
#include "colormap.h"

#include <gtest/gtest.h>

using namespace far_polar::viewer;

TEST(Colormap, BlueNegativeGreenZeroRedPositive) {
    auto neg = CurvatureColor(-1.0f), zero = CurvatureColor(0.0f), pos = CurvatureColor(1.0f);
    EXPECT_GT(neg[2], neg[0]);
    EXPECT_GT(neg[2], neg[1]);
    EXPECT_GT(zero[1], zero[0]);
    EXPECT_GT(zero[1], zero[2]);
    EXPECT_GT(pos[0], pos[1]);
    EXPECT_GT(pos[0], pos[2]);
    EXPECT_EQ(CurvatureColor(5.0f), pos);  // clamped
}

TEST(Colormap, ScaleIsSharedAndNice) {
    std::vector<float> a{0.1f, 0.2f, 3.0f}, b{-0.5f, 7.0f, 100.0f};
    std::vector<unsigned char> va{1, 1, 1}, vb{1, 1, 0};  // b's 100 has no curvature
    float s = ChooseScale({&a, &b}, {&va, &vb});
    EXPECT_GE(s, 7.0f);
    EXPECT_FLOAT_EQ(s, 8.0f);
    std::vector<float> none{1.0f};
    std::vector<unsigned char> vnone{0};
    EXPECT_FLOAT_EQ(ChooseScale({&none}, {&vnone}), 1.0f);
}

TEST(Colormap, RampIsSignedSquareRoot) {
    EXPECT_FLOAT_EQ(RampValue(0.5f, 2.0f), 0.5f);
    EXPECT_FLOAT_EQ(RampValue(-1.0f, 2.0f), -2.0f);
    auto mid = CurvatureColor(0.25f);  // half-way: the yellow between green and red
    EXPECT_GT(mid[1], 0.7f);
    EXPECT_GT(mid[0], 0.7f);
}

TEST(Colormap, TickLabels) {
    EXPECT_EQ(FormatTick(0.0f), "0");
    EXPECT_EQ(FormatTick(-2.5f), "-2.5");
    EXPECT_EQ(FormatTick(0.25f), "0.25");
}
