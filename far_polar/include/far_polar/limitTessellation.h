//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_LIMIT_TESSELLATION_H
#define FAR_POLAR_LIMIT_TESSELLATION_H

#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {

/// \brief The limit surface sampled on an N x N grid of every ptex face and
/// welded (shared edges and corners evaluated once), with unit normals.
struct LimitTessellation {
    std::vector<double> positions;  ///< 3 per vertex
    std::vector<double> normals;    ///< 3 per vertex, unit
    std::vector<int> quads;         ///< 4 vertex indices per quad, counter-clockwise
};

/// \brief Tessellates the limit surface of \p table (points from
/// PolarPatchTable::ComputePoints): N x N segments on every quad's ptex face
/// and (N/2) x (N/2) on each sub-face of a non-quad (N rounded up to even), so
/// that the samples of every shared edge coincide; vertices on shared edges
/// are evaluated from both sides and welded (they agree to rounding). Hole
/// faces (no patches, as in Far) are left out.
LimitTessellation TessellateLimit(PolarRefiner const& refiner, PolarPatchTable const& table,
                                  std::vector<double> const& points, int N);

}  // namespace far_polar

#endif  // FAR_POLAR_LIMIT_TESSELLATION_H
