//
// osd_viewer tests: the orbit camera.
//
#include "camera.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace far_polar::viewer;

TEST(Camera, FrameKeepsTheBoxInView) {
    float pts[] = {-1, -2, -3, 3, 2, 1};
    Bounds b = ComputeBounds(pts, 2);
    Camera cam;
    FrameBounds(&cam, b, 1.0f);
    EXPECT_FLOAT_EQ(cam.target[0], 1.0f);
    EXPECT_FLOAT_EQ(cam.target[2], -1.0f);
    EXPECT_GT(cam.distance, b.Radius());
    // The eye lies at that distance, and the view maps the target onto -z.
    Vec3f e = EyePosition(cam);
    float d = std::sqrt((e[0] - 1) * (e[0] - 1) + e[1] * e[1] + (e[2] + 1) * (e[2] + 1));
    EXPECT_NEAR(d, cam.distance, 1e-4f);
    Mat4 v = ViewMatrix(cam);
    float z = v[2] * 1 + v[6] * 0 + v[10] * -1 + v[14];
    EXPECT_NEAR(z, -cam.distance, 1e-4f);
}

TEST(Camera, OrbitClampsPitch) {
    Camera cam;
    Orbit(&cam, 0, 1e6f);
    EXPECT_LE(cam.pitch, 89.0f);
    Zoom(&cam, 0.5f);
    EXPECT_FLOAT_EQ(cam.distance, 1.5f);
}
