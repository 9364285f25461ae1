//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_LIMIT_ROWS_H
#define FAR_POLAR_LIMIT_ROWS_H

#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

#include <cstdint>
#include <vector>

namespace far_polar {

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
/// @param refiner the refiner, refined to at least \p level
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \note Throws far_polar::Error when the level is not refined yet.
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
/// @param rows CreateLimitRows() of level L
/// @param extended 3 doubles per element of S_L (rows.position.numColumns)
/// \note Throws far_polar::Error when extended has another size.
VertexLimits EvaluateLimits(LimitRows const& rows, std::vector<double> const& extended);

}  // namespace far_polar

#endif  // FAR_POLAR_LIMIT_ROWS_H
