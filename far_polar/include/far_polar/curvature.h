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
/// @param du, dv the first derivatives
/// @param duu, duv, dvv the second derivatives
/// @param[out] gaussian the Gaussian curvature K
/// @param[out] mean the mean curvature H
/// @param[out] normal if not null, the unit normal (du x dv normalized)
/// \return whether du x dv is nonzero (the curvatures are defined)
bool CurvatureFromDerivatives(std::array<double, 3> const& du, std::array<double, 3> const& dv,
                              std::array<double, 3> const& duu, std::array<double, 3> const& duv,
                              std::array<double, 3> const& dvv, double* gaussian, double* mean,
                              std::array<double, 3>* normal = nullptr);

}  // namespace far_polar

#endif  // FAR_POLAR_CURVATURE_H
