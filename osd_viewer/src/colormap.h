//
// far_polar osd_viewer -- the diverging curvature colour map and its scale (no GL).
//
// Blue negative, green near zero, red positive, on a symmetric scale [-s, s]
// shared by both schemes of a mesh. shaders/colormap.glsl is the GPU twin of
// CurvatureColor(); keep them in step.
//
#ifndef FAR_POLAR_VIEWER_COLORMAP_H
#define FAR_POLAR_VIEWER_COLORMAP_H

#include <array>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

/// \brief RGB in [0,1] for \p t = value / scale (clamped to [-1, 1]), through a
/// signed square root: t = 0.25 sits half-way along the ramp.
std::array<float, 3> CurvatureColor(float t);

/// \brief The shared scale s: the 95th percentile of |value| over all valid
/// values of all sets, rounded up to 1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power of ten
/// (within 0.1%, so a unit sphere keeps scale 1)
/// (1 when there is nothing valid).
/// @param[in] sets   one vector per scheme
/// @param[in] valid  one flag vector per set (same sizes); 0 = no curvature there
float ChooseScale(std::vector<std::vector<float> const*> const& sets,
                  std::vector<std::vector<unsigned char> const*> const& valid);

/// \brief The value shown at ramp position \p u in [-1, 1] (the inverse of the
/// signed square root CurvatureColor applies): sign(u) u^2 scale.
float RampValue(float u, float scale);

/// \brief A short label for a tick value ("-2.5", "0", "1e+03").
std::string FormatTick(float value);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_COLORMAP_H
