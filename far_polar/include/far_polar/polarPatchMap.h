//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_PATCH_MAP_H
#define FAR_POLAR_POLAR_PATCH_MAP_H

#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/ptexLocation.h"

#include <opensubdiv/far/patchMap.h>

#include <memory>
#include <vector>

namespace far_polar {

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
    explicit PolarPatchMap(PolarPatchTable const& table);
    ~PolarPatchMap();

    /// \brief The patch at (u, v) of ptex face \p ptexFace, u, v in [0, 1],
    /// with the coordinates Osd's evaluators take.
    OpenSubdiv::Osd::PatchCoord FindPatch(int ptexFace, double u, double v) const;

    /// \brief The same in double: the handle and the patch coordinates (s, t).
    /// Returns false when the ptex face is out of range.
    bool FindPatch(int ptexFace, double u, double v, PolarPatchTable::PatchHandle* handle,
                   double* s, double* t) const;

private:
    PolarPatchTable const& _table;
    std::unique_ptr<OpenSubdiv::Far::PatchMap> _farMap;
};

/// \brief The ptex location of every vertex of level \p level of \p refiner
/// (refine first; \p table made from the same refiner): what Storm's primitive parameters and
/// polar_refine --limit-from patches need.
std::vector<PtexLocation> ComputeVertexLocations(PolarRefiner const& refiner,
                                                 PolarPatchTable const& table, int level);

/// \brief The polar (r, tau) of a ptex location in a polar ptex face
/// (PolarPatchMap's parametrization; false outside the polar faces).
bool PtexToPolar(PolarPatchTable const& table, int ptexFace, double u, double v, int* pole,
                 double* r, double* tau);

/// \brief The inverse: the ptex location of polar (r, tau) of \p pole,
/// 0 <= r <= 2, tau in [0, n].
PtexLocation PolarToPtex(PolarPatchTable const& table, int pole, double r, double tau);

/// \brief The Jacobian of the patch coordinates (s, t) that PolarPatchMap::FindPatch
/// gives at ptex (u, v) of \p ptexFace: J = {ds/du, ds/dv, dt/du, dt/dv}.
///
/// Osd's EvalPatches and PolarPatchTable::Evaluate return derivatives with
/// respect to (s, t); the ptex derivatives are dP/du = Ds J[0] + Dt J[2] and
/// dP/dv = Ds J[1] + Dt J[3] (second derivatives follow by the chain rule, J
/// being constant along each patch only away from the pole corners). Outside
/// the pole corners (s, t) is (u, v): J is the identity, or 1/2 the identity
/// on a sub-face of a non-quad (PatchParam::NonQuadRoot(): Far and Osd scale
/// its derivatives by 2^depth, twice the sub-face's own ptex parameter). In a
/// pole corner (s, t) is the ring cell's own radial and
/// angular coordinate of level m (r = max(u, v) / 2, see PolarPatchMap): for
/// u >= v, J = 2^m {1/2, 0, -v/(2u^2), 1/(2u)}, for v > u, J = 2^m {0, 1/2,
/// -1/(2v), u/(2v^2)}: derivatives with respect to the corner's own ptex (u, v)
/// (the map has a kink on the diagonal u = v, where they jump; the normal does
/// not). Returns false outside the ptex range and at the pole itself (u = v =
/// 0), where the angular coordinate is singular.
bool PtexJacobian(PolarPatchMap const& map, PolarPatchTable const& table, int ptexFace, double u,
                  double v, double J[4]);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_PATCH_MAP_H
