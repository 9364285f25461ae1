//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// (Internal) How a PolarPatchTable covers the ptex faces of the pole regions:
// what PolarPatchMap, the viewer and the tests read to find a polar patch from
// a ptex location. Clients use PolarPatchMap. PolarPatchTable's public header
// only declares these types; the table's factory (the builder in
// far_polar/src/polarPatchTableBuilder.cpp) fills them in.
//
#ifndef FAR_POLAR_INTERNAL_POLAR_PATCH_DATA_H
#define FAR_POLAR_INTERNAL_POLAR_PATCH_DATA_H

#include "far_polar/polarPatchTable.h"

#include <vector>

namespace far_polar {
namespace internal {

/// \brief How a ptex face is covered.
struct PtexRegion {
    /// 0 Far's patches; 1 polar affine (ring/cap cells); 2 pole corner; 3
    /// polar affine but covered by Far's patches (the 1-2 quad of a pole
    /// whose 2-link is irregular: Far's patches over C^2PS level-1 points)
    int kind = 0;
    int pole = -1;         ///< configuration index
    int sector = 0;        ///< fan triangle h of the pole
    double O[2] = {0, 0};  ///< (r, tau) = O + u A + v B: the origin
    double A[2] = {0, 0};  ///< the image of the ptex u axis
    double B[2] = {0, 0};  ///< the image of the ptex v axis
};

/// \brief Polar patches of one pole: first patch of level m (index m,
/// m = 1..D) and the first band stored at that level.
struct PolePatches {
    int valence = 0;  ///< n, the pole's valence at level 0
    /// The 2-link is irregular: the 1-2 quads are Far's patches (PtexRegion
    /// kind 3) and the polar patches start at level 2 (at level 1 only the
    /// end cap of polar depth 1, radii [0, 1])
    bool farQuads = false;
    /// The first level with polar patches: 1, or 2 where farQuads and D > 1
    int firstLevel = 1;
    std::vector<int> firstPatch;  ///< per level, -1 below firstLevel
    std::vector<int> firstBand;   ///< 2 below D, 0 at D
    std::vector<int> cornerPtex;  ///< ptex id of the pole corner of fan triangle h
    std::vector<int> quadPtex;    ///< ptex id of the 1-2 quad h
    std::vector<int> linkPtex;    ///< ptex ids of the link corners: 2h at q_1h, 2h+1 at q_1,h+1
};

/// \brief Read access to a PolarPatchTable's ptex regions and pole patches.
struct PolarPatchTableAccess {
    /// \brief One PtexRegion per ptex face.
    static std::vector<PtexRegion> const& GetPtexRegions(PolarPatchTable const& table) {
        return table._regions;
    }
    /// \brief The polar patches of every pole.
    static std::vector<PolePatches> const& GetPolePatches(PolarPatchTable const& table) {
        return table._poles;
    }
};

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_INTERNAL_POLAR_PATCH_DATA_H
