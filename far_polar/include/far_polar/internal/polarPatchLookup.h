//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// (Internal) The raw patch lookup behind PolarPatchMap::FindPatch: the patch
// and its own (s, t) at a ptex location, without the ptex Jacobian. Only for
// far_polar's own code, which evaluates in (s, t) on purpose (Surface's pole
// corners, the tessellators, the viewer). Clients use PolarPatchMap::FindPatch
// and PolarPatchCoord.
//
#ifndef FAR_POLAR_INTERNAL_POLAR_PATCH_LOOKUP_H
#define FAR_POLAR_INTERNAL_POLAR_PATCH_LOOKUP_H

#include "far_polar/polarPatchCoord.h"
#include "far_polar/polarPatchMap.h"

namespace far_polar {
namespace internal {

/// \brief The patch at ptex (u, v) of \p ptexFace (u, v clamped to [0, 1]) and
/// the patch's own coordinates (s, t): (u, v) away from the pole corners, the
/// ring cell's radial and angular coordinates in them. Returns false when
/// there is no patch (ptex face out of range, or a hole face); the outputs are
/// then left unchanged.
bool FindPatchST(PolarPatchMap const& map, int ptexFace, double u, double v,
                 PolarPatchTable::PatchHandle* handle, double* s, double* t);

/// \brief Builds PolarPatchCoords (PolarPatchMap) and reads their pole data
/// (PolarPatchTable).
struct PolarPatchCoordAccess {
    /// \brief The coordinate's mutable fields.
    static PtexLocation& Location(PolarPatchCoord& c) { return c._location; }
    static PolarPatchTable::PatchHandle& Handle(PolarPatchCoord& c) { return c._handle; }
    static PolarPatchTable::PatchHandle& PoleHandle(PolarPatchCoord& c) { return c._poleHandle; }
    static double& S(PolarPatchCoord& c) { return c._s; }
    static double& T(PolarPatchCoord& c) { return c._t; }
    static double& PoleT(PolarPatchCoord& c) { return c._poleT; }
    static int& Level(PolarPatchCoord& c) { return c._level; }
    static bool& Corner(PolarPatchCoord& c) { return c._corner; }
    static bool& Pole(PolarPatchCoord& c) { return c._pole; }
    static PolarPatchCoord::Jacobian& Jet(PolarPatchCoord& c) { return c._jacobian; }
    /// \brief The pole patch's t at s = 0 (the edge u = 0).
    static double PoleT(PolarPatchCoord const& c) { return c._poleT; }
    /// \brief The C^2PS level of the pole corner's patch.
    static int Level(PolarPatchCoord const& c) { return c._level; }
};

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_INTERNAL_POLAR_PATCH_LOOKUP_H
