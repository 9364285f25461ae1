//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_FVAR_TESSELLATION_H
#define FAR_POLAR_FVAR_TESSELLATION_H

#include "far_polar/limitTessellation.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {

/// \brief The limit values of one face-varying channel on the quads of
/// TessellateLimit() (what an OBJ writer needs for vt with f v/vt).
struct LimitTessellationFVar {
    int width = 2;               ///< doubles per value
    std::vector<double> values;  ///< the values, welded where they agree (not across seams)
    std::vector<int>
        quadValues;  ///< 4 value indices per quad, parallel to LimitTessellation::quads
};

/// \brief Channel \p channel of \p table (made with
/// PolarPatchTableOptions::generateFVarTables) sampled on the grid of
/// TessellateLimit(refiner, table, points, N): the same ptex faces, rates and
/// quad order, each corner evaluated through the face-varying patch of its
/// own ptex face, so the values of a seam stay apart on its two sides.
/// @param fvarPoints the channel's values, PolarPatchTable::ComputeFVarPoints()
/// \note Throws far_polar::Error when the table has no such channel, N is
///       outside 1..1024, or the table is not of this refiner.
LimitTessellationFVar TessellateLimitFaceVarying(PolarRefiner const& refiner,
                                                 PolarPatchTable const& table,
                                                 std::vector<double> const& fvarPoints, int channel,
                                                 int N);

}  // namespace far_polar

#endif  // FAR_POLAR_FVAR_TESSELLATION_H
