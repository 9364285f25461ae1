//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_FVAR_LIMITS_H
#define FAR_POLAR_FVAR_LIMITS_H

#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/ptexLocation.h"

#include <vector>

namespace far_polar {

/// \brief The ptex location of every face corner of level \p level, inside
/// the corner's own face: the ptex face (and, at a pole, the fan sector) that
/// the level-\p level face descends from, so that a corner on a seam is
/// located on its face's side of it (the pole of fan triangle h in the pole
/// corner of sector h, at ptex (0, 0)).
/// @param refiner the refiner (refined to \p level)
/// @param table a patch table made from \p refiner
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \return one location per entry of the level's face-vertex list
///         (internal::PolarLevel::faceVertices), hole faces included
/// \note Throws far_polar::Error when the level is not refined or the table
///       is not of this refiner.
std::vector<PtexLocation> ComputeFaceCornerLocations(PolarRefiner const& refiner,
                                                     PolarPatchTable const& table, int level);

/// \brief One ptex location per level-\p level value of face-varying channel
/// \p channel: that of the first visible face corner using the value
/// (ComputeFaceCornerLocations()); a value used by hole faces only gets
/// face = -1.
/// @param refiner the refiner (refined to \p level)
/// @param table a patch table made from \p refiner
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// @param channel the face-varying channel
/// \note Throws far_polar::Error when the level is not refined, the channel
///       does not exist or the table is not of this refiner.
std::vector<PtexLocation> ComputeFVarValueLocations(PolarRefiner const& refiner,
                                                    PolarPatchTable const& table, int level,
                                                    int channel);

/// \brief The limit of face-varying channel \p channel at every level-\p level
/// value: the channel's face-varying patch (PolarPatchTable::EvaluateFaceVarying)
/// evaluated at the value's ptex location (ComputeFVarValueLocations()), so
/// that the two sides of a seam keep their own limits. Values used by hole
/// faces only keep their refined values (RefineFaceVarying()). The limit UVs
/// of polar_refine --limit-positions.
/// @param refiner the refiner (refined to \p level)
/// @param table a patch table made from \p refiner with
///        PolarPatchTableOptions::generateFVarTables
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// @param channel the face-varying channel
/// \return PolarPatchTable::GetFVarValueWidth() doubles per value, in the
///         level's value order (internal::PolarFVarLevel)
/// \note Throws far_polar::Error when the level is not refined, the channel
///       does not exist, or the table has no such face-varying channel or is
///       not of this refiner.
std::vector<double> LimitFaceVarying(PolarRefiner const& refiner, PolarPatchTable const& table,
                                     int level, int channel);

}  // namespace far_polar

#endif  // FAR_POLAR_FVAR_LIMITS_H
