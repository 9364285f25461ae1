//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_SCHEME_H
#define FAR_POLAR_POLAR_SCHEME_H

#include <array>
#include <vector>

namespace far_polar {

/// \brief The five Fourier moments of a pole's 1-link q_{1h}, h = 0..n-1:
///   a0 = (1/n) sum q_{1h},
///   a1 = (1/n) sum c_{h/n} q_{1h},   b1 = (1/n) sum s_{h/n} q_{1h},
///   a2 = (1/n) sum c_{2h/n} q_{1h},  b2 = (1/n) sum s_{2h/n} q_{1h},
/// with c_t = cos(2 pi t), s_t = sin(2 pi t). Stencil tables store them as five
/// auxiliary rows per pole, in this order.
enum Moment : int { kMean = 0, kCos1 = 1, kSin1 = 2, kCos2 = 3, kSin2 = 4, kNumMoments = 5 };

/// \brief Coefficients of one refined polar vertex on the old polar vertex and
/// the five moments of the old 1-link (eq. 1-3 rewritten through eq. 4's
/// trigonometric sums; see polarScheme.cpp for the derivation).
struct FourierRow {
    double pole = 0.0;                         ///< weight of q_00^m
    std::array<double, kNumMoments> moment{};  ///< weights of a0, a1, b1, a2, b2
};

/// \brief Mesh-free rules of C^2PS (Myles & Peters 2009, section 3).
///
/// Everything here depends only on the valence n = n_m of the level being
/// refined; the refined level has valence 2n. Index conventions: the 1-link
/// q_{1h} is listed in the winding order of the fan triangles
/// (pole, q_{1h}, q_{1,h+1}); the refined 1-link q'_{1j}, j = 0..2n-1, has
/// j = 2h at the edge point of (pole, q_{1h}) and j = 2h+1 at the face point of
/// fan triangle h.
class PolarScheme {
public:
    /// \brief b_g of eq. (4) (g may be a half-integer, as in b_{h - j/2}).
    /// @param n the valence being refined (n > 0)
    /// @param g the index g
    static double B(int n, double g);

    /// \brief d_g of eq. (4).
    /// @param n the valence being refined (n > 0)
    /// @param g the index g
    static double D(int n, double g);

    /// \brief Weight of 1-link vertex h in moment k (see Moment).
    /// @param k the moment
    /// @param n the valence (n > 0)
    /// @param h the 1-link vertex, 0 <= h < n
    static double MomentWeight(Moment k, int n, int h);

    /// \brief Rule (1): q'_00 = 3/4 q_00 + 1/4 a0.
    static FourierRow PoleRule();

    /// \brief Rule (2) for q'_{1j}: 1/2 q_00 + sum_h b_{h-j/2} q_{1h}
    ///        = 1/2 q_00 + 1/2 a0 + c a1 + s b1 + 1/2 (c2 a2 + s2 b2),
    ///        c = c_{j/2n}, s = s_{j/2n}, c2 = c_{2j/2n}, s2 = s_{2j/2n}.
    /// @param n the valence being refined (n > 0)
    /// @param j the refined 1-link vertex, 0 <= j < 2n
    static FourierRow LinkRule(int n, int j);

    /// \brief The Fourier term of rule (3) for q'_{2j}:
    ///        sum_h d_{h-j/2} q_{1h} = -1/6 (c_{j/2n} a1 + s_{j/2n} b1).
    /// @param n the valence being refined (n > 0)
    /// @param j the refined 2-link vertex, 0 <= j < 2n
    static FourierRow TwoLinkFourierTerm(int n, int j);

    /// \brief The moments of the refined 1-link (valence 2n) as combinations of
    ///        q_00 and the old moments: a0' = (q_00 + a0)/2, a1' = a1/2,
    ///        b1' = b1/2, a2' = a2/4, b2' = b2/4 (exact for 2n >= 5).
    /// @param k the refined moment
    static FourierRow RefinedMoment(Moment k);

    /// \brief Dense rule (2) weights on the n old 1-link vertices (the pole's
    ///        weight 1/2 not included). O(n); for checks and small tables.
    /// @param n the valence being refined (n > 0)
    /// @param j the refined 1-link vertex, 0 <= j < 2n
    static std::vector<double> LinkRuleDense(int n, int j);

    /// \brief Dense weights of sum_h d_{h-j/2} q_{1h} on the old 1-link.
    /// @param n the valence being refined (n > 0)
    /// @param j the refined 2-link vertex, 0 <= j < 2n
    static std::vector<double> TwoLinkFourierTermDense(int n, int j);
};

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_SCHEME_H
