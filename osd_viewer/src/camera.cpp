//
// far_polar osd_viewer -- orbit camera math (no GL).
//
#include "camera.h"

#include <algorithm>
#include <cmath>

namespace far_polar {
namespace viewer {

namespace {
constexpr float kPi = 3.14159265358979f;
float radians(float d) {
    return d * kPi / 180.0f;
}
Vec3f cross(Vec3f a, Vec3f b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3f normalize(Vec3f a) {
    float l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return l > 0 ? Vec3f{a[0] / l, a[1] / l, a[2] / l} : a;
}
float dot(Vec3f a, Vec3f b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// Unit vector from the target towards the eye.
Vec3f backward(Camera const& c) {
    float y = radians(c.yaw), p = radians(c.pitch);
    return {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)};
}
}  // namespace

Vec3f Bounds::Center() const {
    return {0.5f * (min[0] + max[0]), 0.5f * (min[1] + max[1]), 0.5f * (min[2] + max[2])};
}

Bounds ComputeBounds(float const* xyz, int count) {
    Bounds b;
    if (count <= 0)
        return b;
    b.min = b.max = {xyz[0], xyz[1], xyz[2]};
    for (int i = 1; i < count; ++i)
        for (int k = 0; k < 3; ++k) {
            b.min[k] = std::min(b.min[k], xyz[3 * i + k]);
            b.max[k] = std::max(b.max[k], xyz[3 * i + k]);
        }
    Vec3f c = b.Center();
    for (int i = 0; i < count; ++i) {
        Vec3f d{xyz[3 * i] - c[0], xyz[3 * i + 1] - c[1], xyz[3 * i + 2] - c[2]};
        b.radius = std::max(b.radius, std::sqrt(dot(d, d)));
    }
    return b;
}

Mat4 Multiply(Mat4 const& a, Mat4 const& b) {
    Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int rr = 0; rr < 4; ++rr) {
            float s = 0;
            for (int k = 0; k < 4; ++k)
                s += a[k * 4 + rr] * b[c * 4 + k];
            r[c * 4 + rr] = s;
        }
    return r;
}

Mat4 Perspective(float fovYDegrees, float aspect, float zNear, float zFar) {
    float f = 1.0f / std::tan(radians(fovYDegrees) * 0.5f);
    Mat4 m{};
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zFar + zNear) / (zNear - zFar);
    m[11] = -1.0f;
    m[14] = 2.0f * zFar * zNear / (zNear - zFar);
    return m;
}

Vec3f EyePosition(Camera const& cam) {
    Vec3f b = backward(cam);
    return {cam.target[0] + cam.distance * b[0], cam.target[1] + cam.distance * b[1],
            cam.target[2] + cam.distance * b[2]};
}

Vec3f ToViewWorld(Camera const& cam, Vec3f p) {
    // z up: (x, y, z) -> (x, z, -y), a rotation by -90 degrees about x.
    return cam.upAxis == 2 ? Vec3f{p[0], p[2], -p[1]} : p;
}

Mat4 ViewMatrix(Camera const& cam) {
    Vec3f eye = EyePosition(cam);
    Vec3f f = normalize({cam.target[0] - eye[0], cam.target[1] - eye[1], cam.target[2] - eye[2]});
    Vec3f s = normalize(cross(f, {0, 1, 0}));
    Vec3f u = cross(s, f);
    Mat4 m{};
    m[0] = s[0], m[4] = s[1], m[8] = s[2];
    m[1] = u[0], m[5] = u[1], m[9] = u[2];
    m[2] = -f[0], m[6] = -f[1], m[10] = -f[2];
    m[12] = -dot(s, eye), m[13] = -dot(u, eye), m[14] = dot(f, eye);
    m[15] = 1.0f;
    if (cam.upAxis != 2)
        return m;
    Mat4 r{};  // columns: images of x, y, z under ToViewWorld()
    r[0] = 1, r[6] = -1, r[9] = 1, r[15] = 1;
    return Multiply(m, r);
}

Mat4 ProjectionMatrix(Camera const& cam, float aspect, float sceneRadius) {
    float zNear = std::max(cam.distance - 2.0f * sceneRadius, cam.distance * 0.01f);
    float zFar = cam.distance + 2.0f * sceneRadius;
    return Perspective(cam.fovY, aspect, zNear, zFar);
}

void FrameBounds(Camera* cam, Bounds const& b, float aspect) {
    cam->target = ToViewWorld(*cam, b.Center());
    float half = radians(cam->fovY) * 0.5f;
    // Fit the bounding sphere both vertically and horizontally.
    float fit = std::min(std::sin(half), std::sin(std::atan(std::tan(half) * aspect)));
    cam->distance = 1.05f * b.Radius() / fit;
}

void Orbit(Camera* cam, float dx, float dy) {
    cam->yaw -= 0.4f * dx;
    cam->pitch = std::clamp(cam->pitch + 0.4f * dy, -89.0f, 89.0f);
}

void Pan(Camera* cam, float dx, float dy, float viewportHeight) {
    Vec3f b = backward(*cam);
    Vec3f s = normalize(cross({-b[0], -b[1], -b[2]}, {0, 1, 0}));
    Vec3f u = cross(s, {-b[0], -b[1], -b[2]});
    float scale =
        2.0f * cam->distance * std::tan(radians(cam->fovY) * 0.5f) / std::max(viewportHeight, 1.0f);
    for (int k = 0; k < 3; ++k)
        cam->target[k] += scale * (-dx * s[k] + dy * u[k]);
}

void Zoom(Camera* cam, float factor) {
    cam->distance = std::max(cam->distance * factor, 1e-4f);
}

}  // namespace viewer
}  // namespace far_polar
