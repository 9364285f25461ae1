//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_CURVATURE_H
#define FAR_POLAR_CURVATURE_H

#include <array>

namespace far_polar {

/// \brief Gaussian and mean curvature from first and second derivatives
/// (mean curvature sign w.r.t. the normal du x dv). Returns false, leaving
/// K = H = 0, where du x dv vanishes.
bool CurvatureFromDerivatives(std::array<double, 3> const& du, std::array<double, 3> const& dv,
                              std::array<double, 3> const& duu, std::array<double, 3> const& duv,
                              std::array<double, 3> const& dvv, double* gaussian, double* mean,
                              std::array<double, 3>* normal = nullptr);

}  // namespace far_polar

#endif  // FAR_POLAR_CURVATURE_H
