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
/// @param table the patch table
/// @param map a map of \p table
/// @param points the table's points (PolarPatchTable::ComputePoints())
/// @param ptexFace the ptex face
/// @param u, v the ptex coordinates
/// @param[out] position 3 doubles
/// @param[out] normal 3 doubles, unit (0 where undefined)
/// \note Throws far_polar::Error when there is no patch at the location or
///       \p points has another size.
void SamplePositionNormal(PolarPatchTable const& table, PolarPatchMap const& map,
                          std::vector<double> const& points, int ptexFace, double u, double v,
                          double* position, double* normal);

/// \brief Limit positions and unit normals (3 doubles per vertex) of the
/// level-L vertices, evaluated through \p table at their ptex locations
/// (ComputeVertexLocations): polar_refine --limit-from patches. Vertices of
/// hole faces only (no patch) get CreateLimitRows()'s limits.
/// @param refiner the refiner
/// @param table a patch table made from \p refiner
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// @param controlPositions 3 doubles per control vertex
/// @param[out] positions 3 doubles per level-\p level vertex
/// @param[out] normals 3 doubles per level-\p level vertex
/// \note Throws far_polar::Error when the level is not refined, the table is
///       not of this refiner, or controlPositions has another size.
void EvaluateVertexLimitsFromPatches(PolarRefiner const& refiner, PolarPatchTable const& table,
                                     int level, std::vector<double> const& controlPositions,
                                     std::vector<double>* positions, std::vector<double>* normals);

}  // namespace far_polar

#endif  // FAR_POLAR_PATCH_SAMPLING_H
