//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_LEVEL_OPERATORS_H
#define FAR_POLAR_LEVEL_OPERATORS_H

#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

namespace far_polar {

/// \brief The composed operator S_0 -> S_L (level-L vertices and moments) in
/// double precision; the composed table is its first numVertices rows.
/// @param refiner refined to at least \p level
/// @param level the output level L
/// @param dropTolerance weights with |w| <= this are dropped while composing
/// \note Throws far_polar::Error when the level is not refined yet.
SparseRows ComposeLevels(PolarRefiner const& refiner, int level, double dropTolerance = 0.0);

/// \brief Control vertices -> S_0: identity rows, then the Fourier rows.
/// @param refiner any PolarRefiner (level 0 is enough)
SparseRows ExtendedControlOperator(PolarRefiner const& refiner);

}  // namespace far_polar

#endif  // FAR_POLAR_LEVEL_OPERATORS_H
