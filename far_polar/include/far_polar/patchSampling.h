//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_PATCH_SAMPLING_H
#define FAR_POLAR_PATCH_SAMPLING_H

#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {

/// \brief Position and unit normal at a ptex location (at the pole, where the
/// angular tangent vanishes, the limit of Ds x Dt / r there: Ds x Dst).
void SamplePositionNormal(PolarPatchTable const& table, PolarPatchMap const& map,
                          std::vector<double> const& points, int ptexFace, double u, double v,
                          double* position, double* normal);

/// \brief Limit positions and unit normals (3 doubles per vertex) of the
/// level-L vertices, evaluated through \p table at their ptex locations
/// (ComputeVertexLocations): polar_refine --limit-from patches.
void EvaluateVertexLimitsFromPatches(PolarRefiner const& refiner, PolarPatchTable const& table,
                                     int level, std::vector<double> const& controlPositions,
                                     std::vector<double>* positions, std::vector<double>* normals);

}  // namespace far_polar

#endif  // FAR_POLAR_PATCH_SAMPLING_H
