//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_PRIMVAR_REFINER_H
#define FAR_POLAR_PRIMVAR_REFINER_H

#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {

/// \brief Level-L positions (3 doubles per vertex) from control positions,
/// through the per-level operators in double precision.
std::vector<double> RefinePositions(PolarRefiner const& refiner, std::vector<double> const& control,
                                    int level);

/// \brief The extended level-L values (vertices then moments), as RefinePositions().
std::vector<double> RefineExtended(PolarRefiner const& refiner, std::vector<double> const& control,
                                   int level);

}  // namespace far_polar

#endif  // FAR_POLAR_PRIMVAR_REFINER_H
