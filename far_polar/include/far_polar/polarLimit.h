//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_LIMIT_H
#define FAR_POLAR_POLAR_LIMIT_H

#include "far_polar/polarRefiner.h"
#include "far_polar/polarScheme.h"
#include "far_polar/sparseRows.h"

#include <array>
#include <cstdint>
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
    static PoleJet FromLink(Vec3 const& q00, std::vector<double> const& link1);

    /// \brief The jet from the pole position and the five moments (see Moment).
    static PoleJet FromMoments(Vec3 const& q00, std::array<Vec3, kNumMoments> const& m);

    /// \brief The jet's weights: p_k = pole weight * q00 + sum moment weights.
    static FourierRow EigenRow(int k);

    /// \brief Weights of derivative \p d of eq. (32) at the pole on q00 and the
    /// moments: d = 0 position p0, 1 du = p1, 2 dv = p2, 3 duu = 2(p3+p4),
    /// 4 duv = 2 p5, 5 dvv = 2(p3-p4).
    static FourierRow DerivativeRow(int d);
};

/// \brief Gaussian and mean curvature from first and second derivatives
/// (mean curvature sign w.r.t. the normal du x dv). Returns false, leaving
/// K = H = 0, where du x dv vanishes.
bool CurvatureFromDerivatives(std::array<double, 3> const& du, std::array<double, 3> const& dv,
                              std::array<double, 3> const& duu, std::array<double, 3> const& duv,
                              std::array<double, 3> const& dvv, double* gaussian, double* mean,
                              std::array<double, 3>* normal = nullptr);

/// \brief How the limit of a level-L vertex was obtained.
enum class LimitKind : uint8_t {
    Pole = 0,     ///< closed form of eq. (32) (PoleJet); curvature exact
    Bicubic = 1,  ///< the bi-3 rule at a knot-line crossing: directly on the 3x3
                  ///< grid of an interior, smooth, 4-valent vertex with four
                  ///< quads; for a 1-link vertex one step later, on the refined
                  ///< rings (section 7). Position, derivatives, curvature exact
    Catmark = 2,  ///< Far's Catmull-Clark limit masks (extraordinary, boundary
                  ///< or sharp vertices; on the control mesh one step later):
                  ///< position and tangents, no second derivatives (curvature
                  ///< unavailable)
};

/// \brief Limit stencils of every level-L vertex over the level's extended
/// space S_L (level-L vertices, then its moments).
///
/// Row v gives the limit position; du..dvv hold the derivative weights with
/// the same sparsity as position.weights. Derivatives are with respect to the
/// parameters of level L+1: one unit per level-(L+1) edge for Bicubic rows,
/// eq. (32) with the level-(L+1) eigencoefficients for Pole rows, Far's
/// tangent masks for Catmark rows. du x dv points to the side from which the
/// faces wind counter-clockwise.
struct LimitRows {
    SparseRows position;          ///< limit position weights, one row per level-L vertex
    std::vector<double> du;       ///< weights of du, aligned with position.weights
    std::vector<double> dv;       ///< weights of dv, aligned with position.weights
    std::vector<double> duu;      ///< weights of duu, aligned with position.weights
    std::vector<double> duv;      ///< weights of duv, aligned with position.weights
    std::vector<double> dvv;      ///< weights of dvv, aligned with position.weights
    std::vector<LimitKind> kind;  ///< one per level-L vertex
};

/// \brief Builds the limit rows of level \p level. Cost linear in the level's
/// size (no further refinement, except one Far step on the control mesh).
/// \note Refine first: 0 <= level <= refiner.GetMaxLevel().
LimitRows CreateLimitRows(PolarRefiner const& refiner, int level);

/// \brief Limit values of every level-L vertex from extended level-L values.
struct VertexLimits {
    std::vector<double> position;  ///< limit point, 3 per vertex
    std::vector<double> normal;    ///< unit normal, 3 per vertex (0 where undefined)
    std::vector<double> gaussian;  ///< Gaussian curvature per vertex; 0 where kind is Catmark
    std::vector<double> mean;      ///< mean curvature per vertex; 0 where kind is Catmark
    std::vector<LimitKind> kind;   ///< how each vertex's limit was obtained
};

/// \brief Applies \p rows to \p extended (3 doubles per element of S_L).
VertexLimits EvaluateLimits(LimitRows const& rows, std::vector<double> const& extended);

/// \brief The jets of all poles from control positions (uses the Fourier operator).
std::vector<PoleJet> ComputePoleJets(PolarRefiner const& refiner,
                                     std::vector<double> const& controlPositions);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_LIMIT_H
