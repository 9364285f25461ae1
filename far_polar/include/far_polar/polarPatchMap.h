//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_PATCH_MAP_H
#define FAR_POLAR_POLAR_PATCH_MAP_H

#include "far_polar/polarPatchCoord.h"
#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/ptexLocation.h"

#include <opensubdiv/far/patchMap.h>

#include <memory>
#include <vector>

namespace far_polar {

class PolarPatchMap;
namespace internal {
/// \brief (Internal: far_polar/internal/polarPatchLookup.h) the raw lookup.
bool FindPatchST(PolarPatchMap const& map, int ptexFace, double u, double v,
                 PolarPatchTable::PatchHandle* handle, double* s, double* t);
}  // namespace internal

/// \brief Finds the patch of a PolarPatchTable at a ptex location, as
/// Far::PatchMap does for a Far::PatchTable.
///
/// Polar parametrization of pole p (valence n), in level-0 units: link k of
/// level m at radius r = k 2^-m, its column j at angle tau = j 2^-m (fan
/// triangle h spans tau in [h, h+1]). The ptex faces map to it as follows:
///  - the 1-2 quad h and the two link corners of fan triangle h are affine:
///    their corners go to the (r, tau) of their vertices and edge midpoints;
///  - the pole corner of fan triangle h (ptex u from the pole towards q_1h, v
///    towards q_1,h+1) is r = max(u, v) / 2 and tau = h + v / (2u) where
///    u >= v, tau = h + 1 - u / (2v) where v > u: each half of the square goes
///    to one of the two level-1 fan triangles the corner quad is split into.
///    The map is continuous: on v = 0 and u = 0 it is the radial edges
///    (r = u/2, r = v/2), on u = 1 and v = 1 the edges shared with the link
///    corners (r = 1/2), and the diagonal u = v is the split edge.
///
/// Faces outside the poles, and the 1-2 quads of a pole whose 2-link is
/// irregular (PtexRegion kind 3: Far's patches; PtexToPolar still gives
/// their affine (r, tau)), are found by Far::PatchMap.
class PolarPatchMap {
public:
    /// \brief A map of \p table (kept by reference; it must outlive the map).
    /// @param table the patch table to search
    explicit PolarPatchMap(PolarPatchTable const& table);
    ~PolarPatchMap();

    /// \brief The patch at (u, v) of ptex face \p ptexFace, u, v in [0, 1], with
    /// what evaluating the surface there with ptex derivatives takes (the port
    /// of Far::PatchMap::FindPatch: pass the result to
    /// PolarPatchTable::EvaluateBasis(coord, ...) or Evaluate(coord, ...), or
    /// its GetOsdPatchCoord() to Osd's evaluators and ConvertToPtexDerivatives()).
    /// @param ptexFace 0 <= ptexFace < PolarPatchTable::GetNumPtexFaces()
    /// @param u, v the ptex coordinates (clamped to [0, 1])
    /// \note Throws far_polar::Error when there is no patch there (ptex face
    ///       out of range, or a hole face).
    PolarPatchCoord FindPatch(int ptexFace, double u, double v) const;

    /// \brief The same without throwing.
    /// @param ptexFace the ptex face
    /// @param u, v the ptex coordinates (clamped to [0, 1])
    /// @param[out] coord the coordinate
    /// \return false when there is no patch there (ptex face out of range, or
    ///         a hole face); \p coord is then left unchanged.
    bool FindPatch(int ptexFace, double u, double v, PolarPatchCoord* coord) const;

private:
    friend bool internal::FindPatchST(PolarPatchMap const&, int, double, double,
                                      PolarPatchTable::PatchHandle*, double*, double*);
    PolarPatchTable const& _table;
    std::unique_ptr<OpenSubdiv::Far::PatchMap> _farMap;
};

/// \brief The ptex location of every vertex of level \p level of \p refiner
/// (refine first; \p table made from the same refiner): what Storm's primitive parameters and
/// polar_refine --limit-from patches need.
/// @param refiner the refiner
/// @param table a patch table made from \p refiner
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \return one location per level-\p level vertex
/// \note Throws far_polar::Error when the level is not refined or the table
///       is not of this refiner.
std::vector<PtexLocation> ComputeVertexLocations(PolarRefiner const& refiner,
                                                 PolarPatchTable const& table, int level);

/// \brief The polar (r, tau) of a ptex location in a polar ptex face
/// (PolarPatchMap's parametrization).
/// @param table the patch table
/// @param ptexFace the ptex face
/// @param u, v the ptex coordinates
/// @param[out] pole the pole whose faces hold the location
/// @param[out] r, tau the polar coordinates
/// \return false outside the polar faces (outputs left unchanged)
bool PtexToPolar(PolarPatchTable const& table, int ptexFace, double u, double v, int* pole,
                 double* r, double* tau);

/// \brief The inverse: the ptex location of polar (r, tau) of \p pole,
/// 0 <= r <= 2, tau in [0, n].
/// @param table the patch table
/// @param pole 0 <= pole < PolarRefiner::GetNumPoles()
/// @param r, tau the polar coordinates
/// \note Throws far_polar::Error when the pole does not exist.
PtexLocation PolarToPtex(PolarPatchTable const& table, int pole, double r, double tau);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_PATCH_MAP_H
