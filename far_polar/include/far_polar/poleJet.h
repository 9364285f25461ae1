//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLE_JET_H
#define FAR_POLAR_POLE_JET_H

#include "far_polar/polarRefiner.h"
#include "far_polar/polarScheme.h"

#include <array>
#include <vector>

namespace far_polar {

/// \brief Eigencoefficients p0..p5 of a pole and the quadratic Taylor expansion
/// of eq. (32): x(u,v) = p0 + p1 u + p2 v + p3 (u^2+v^2) + p4 (u^2-v^2) + p5 2uv.
///
/// p0, p1, p2 are as printed in eq. (27). p3, p4, p5 use the forms consistent
/// with Table 1's left eigenvectors and with eq. (34): p3 = -q00 + a0,
/// p4 = 3 a2, p5 = 3 b2 (eq. 27 as printed has p3 scaled by 2/3 and p4, p5 by 1/3).
struct PoleJet {
    using Vec3 = std::array<double, 3>;  ///< a point or vector (x, y, z)
    std::array<Vec3, 6> p{};             ///< p0 .. p5
    Vec3 limit{};                        ///< p0, the pole's limit point
    Vec3 du{};                           ///< x_u = p1
    Vec3 dv{};                           ///< x_v = p2
    Vec3 duu{};                          ///< x_uu = 2(p3+p4)
    Vec3 duv{};                          ///< x_uv = 2 p5
    Vec3 dvv{};                          ///< x_vv = 2(p3-p4)
    Vec3 normal{};                       ///< unit (p1 x p2); orientation follows the fan winding
    double gaussian = 0.0;               ///< Gaussian curvature at the pole
    double mean = 0.0;  ///< mean curvature, sign w.r.t. normal (sphere with outward normal: < 0)

    /// \brief The jet from the pole position and its 1-link (3n doubles, winding order).
    /// @param q00 the pole's position
    /// @param link1 the 1-link's positions, 3 doubles per vertex in winding order
    static PoleJet FromLink(Vec3 const& q00, std::vector<double> const& link1);

    /// \brief The jet from the pole position and the five moments (see Moment).
    /// @param q00 the pole's position
    /// @param m the moments a0, a1, b1, a2, b2 of the 1-link
    static PoleJet FromMoments(Vec3 const& q00, std::array<Vec3, kNumMoments> const& m);

    /// \brief The jet's weights: p_k = pole weight * q00 + sum moment weights.
    /// @param k 0..5, the eigencoefficient p_k
    /// \note Throws far_polar::Error when k is outside 0..5.
    static FourierRow EigenRow(int k);

    /// \brief Weights of derivative \p d of eq. (32) at the pole on q00 and the
    /// moments: d = 0 position p0, 1 du = p1, 2 dv = p2, 3 duu = 2(p3+p4),
    /// 4 duv = 2 p5, 5 dvv = 2(p3-p4).
    /// @param d 0..5, as listed
    /// \note Throws far_polar::Error when d is outside 0..5.
    static FourierRow DerivativeRow(int d);
};

/// \brief The jets of all poles from control positions (uses the Fourier operator).
/// @param refiner the refiner whose poles are evaluated
/// @param controlPositions 3 doubles per control vertex
/// \return one jet per pole, in PolarRefiner::GetNumPoles() order
/// \note Throws far_polar::Error when controlPositions has another size.
std::vector<PoleJet> ComputePoleJets(PolarRefiner const& refiner,
                                     std::vector<double> const& controlPositions);

}  // namespace far_polar

#endif  // FAR_POLAR_POLE_JET_H
