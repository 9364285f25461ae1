//
// far_polar osd_viewer -- orbit camera math (no GL).
//
#ifndef FAR_POLAR_VIEWER_CAMERA_H
#define FAR_POLAR_VIEWER_CAMERA_H

#include "state.h"

#include <array>

namespace far_polar {
namespace viewer {

using Mat4 = std::array<float, 16>;  ///< column-major, as GL takes it
using Vec3f = std::array<float, 3>;

/// \brief An axis-aligned box.
struct Bounds {
    Vec3f min{0, 0, 0}, max{0, 0, 0};
    float radius = 1e-6f;  ///< largest distance of a point from Center() (set by ComputeBounds)
    Vec3f Center() const;
    float Radius() const { return radius; }
};

Bounds ComputeBounds(float const* xyz, int count);

Mat4 Multiply(Mat4 const& a, Mat4 const& b);
Mat4 Perspective(float fovYDegrees, float aspect, float zNear, float zFar);

/// \brief The eye position of \p cam (world space).
Vec3f EyePosition(Camera const& cam);
/// \brief Mesh coordinates -> the camera's world, where y is up (Camera::upAxis).
Vec3f ToViewWorld(Camera const& cam, Vec3f p);
/// \brief Mesh -> eye transform of \p cam (the up-axis rotation included).
Mat4 ViewMatrix(Camera const& cam);
/// \brief View and projection for a viewport of \p aspect (width / height).
Mat4 ProjectionMatrix(Camera const& cam, float aspect, float sceneRadius);

/// \brief Puts the target at the box centre and backs off until the box fits.
void FrameBounds(Camera* cam, Bounds const& b, float aspect);

/// \brief Mouse drags in pixels of a window \p height tall.
void Orbit(Camera* cam, float dxPixels, float dyPixels);
void Pan(Camera* cam, float dxPixels, float dyPixels, float viewportHeight);
void Zoom(Camera* cam, float factor);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_CAMERA_H
