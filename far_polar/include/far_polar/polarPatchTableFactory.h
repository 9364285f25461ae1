//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_PATCH_TABLE_FACTORY_H
#define FAR_POLAR_POLAR_PATCH_TABLE_FACTORY_H

#include "far_polar/error.h"
#include "far_polar/polarPatchTable.h"
#include "far_polar/polarRefiner.h"

#include <memory>
#include <vector>

namespace far_polar {

/// \brief Options of PolarPatchTableFactory::Create().
struct PolarPatchTableOptions {
    /// End caps Far uses at Catmull-Clark extraordinary vertices.
    enum class EndCap {
        GregoryBasis,  ///< Far's Gregory basis patches (as Blender and Cycles)
        BSplineBasis,  ///< Far's B-spline basis patches (as Storm)
    };
    EndCap endCap = EndCap::GregoryBasis;  ///< Far's end caps (default Gregory basis)
    /// Far's feature isolation level (Far::TopologyRefiner::RefineAdaptive).
    int isolationLevel = 4;
    /// Polar depth D >= 1: ring patches at levels 1..D, the end cap inside
    /// radius 2 2^-D. The default keeps the end cap's measured error below
    /// 1e-6 of the mesh size on the meshes of data/ (at most 1.4e-8 of the
    /// bounding-box diagonal: docs/patches.md, "Polar end cap").
    int polarDepth = 6;
    /// Also build face-varying patches of every channel of the control mesh
    /// (PolarPatchTable::GetNumFVarChannels(), as Far::PatchTableFactory's
    /// option of this name). Far's part is made with its non-legacy
    /// face-varying patches (generateFVarLegacyLinearPatches off: they follow
    /// each channel's interpolation mode), and Far then isolates face-varying
    /// features too, so its vertex patches can be finer than without.
    bool generateFVarTables = false;
    /// Build the patches of the polar faces only (each pole's fan triangles
    /// and 1-2 quads), what PolarSurfaceFactory needs: Far's patches only on
    /// the 1-2 quads of poles whose 2-link is not regular (none, and no Far
    /// refinement, when every 2-link is regular); the other ptex faces get no
    /// patch (PolarPatchMap finds none there). The polar patches and the
    /// stencils of their points are the full table's (bitwise; other point
    /// indices where Far's points differ), Far's patches on those 1-2 quads
    /// the same surface (Far refines around them alone). The level-0
    /// topology is then read from the refiner's own Far refiner
    /// (PolarRefiner::GetBaseFarRefiner()). Off by default: every face has
    /// patches.
    bool polarFacesOnly = false;
    /// With polarFacesOnly: control faces that get Far's patches too (none of
    /// them a polar face), e.g. PolarSurfaceFactory's faces at a valence-2
    /// interior vertex, where OpenSubdiv 3.5.0's Bfr fails. Read only with
    /// polarFacesOnly.
    std::vector<int> farFaces;
};

/// \brief Builds the patch table of a PolarRefiner's limit surface.
///
/// Every ptex face of the control mesh is covered (with
/// Options::polarFacesOnly only the polar faces and Options::farFaces):
///  - faces outside links 0-2 of every pole: Far::PatchTableFactory on the
///    control mesh (adaptive to Options::isolationLevel, Far's end caps), which
///    is exactly the C^2PS limit there (C^2PS changes no point Far uses);
///  - the quads between link 1 and 2 and the three ptex faces of every fan
///    triangle: REGULAR patches of the C^2PS rings of levels 1..D, each the
///    exact bi-3 patch of a level-m face between links 2 and 4 (radii
///    [2, 4] 2^-m in the polar parametrization), control points computed from
///    the control points by the C^2PS rules, refined around each pole only
///    (O(n 2^D) per pole);
///  - inside radius 2 2^-D: the polar end cap, two bands of REGULAR patches
///    over the level-D rings extended by two rows chosen so that the cap
///    passes through the pole's limit point with the pole's tangent plane
///    (eq. 32): row 0 = (6 p0 - 2 q_1j + 2 T_j) / 4, row -1 = q_1j - 2 T_j,
///    T_j = cos(2 pi j/N) p1 + sin(2 pi j/N) p2 (level-D eigencoefficients,
///    N = n 2^D; T_j is the frequency-1 part of q_1j, so rows -1, 0, 1 are
///    the B-spline rows of the linear, constant and r^2 parts of the rings).
///    The cap is C^2 with the last ring (the same tensor B-spline), passes
///    through p0 in every direction, and its radial derivative at the pole,
///    the spline of T_j, lies in the span of p1 and p2: the normal there is
///    eq. (32)'s.
///
/// A pole whose 2-link is not regular (a 2-link vertex that is not interior,
/// smooth and 4-valent with four quads, or outward neighbours that are not a
/// loop of n distinct vertices: the bishop's pole 838, catmark_pole64) has
/// no level-1 rings (they read link 3). Its ring patches start at level 2
/// (radii [1/2, 1] and inward, from the level-1 rings, which read links 0-2
/// only), and its 1-2 quads are given to Far::PatchTableFactory with the
/// other faces: Far's refined points are taken level by level, the level-1
/// rows of that pole's C^2PS vertices (the new pole, 1-link and 2-link) are
/// replaced by rules (1)-(3), and every later level and end-cap point is
/// composed from them. Those patches are then the C^2PS limit wherever Far's
/// patch is regular (C^2PS is Catmull-Clark beyond the level-1 2-link), and
/// Far's end caps approximate it at the irregular vertex, as anywhere else.
///
/// \note Throws far_polar::Error for options out of range (a face of
///       farFaces that is not a face or is a polar one included), and for
///       isolationLevel 0 when a pole's 2-link is not regular (its 1-2 quads
///       need Far's patches of level 1 or deeper).
class PolarPatchTableFactory {
public:
    /// \brief The options (nested, as Far's factories have them).
    using Options = PolarPatchTableOptions;
    /// \brief The table of \p refiner's control mesh (the refiner need not be refined).
    /// @param refiner the refiner (not kept: the table holds its own data)
    /// @param options end caps, isolation level, polar depth, face-varying tables
    /// \return the table, owned by the caller (std::unique_ptr, as Far's
    ///         factories return a table the caller deletes)
    /// \note Throws far_polar::Error as the class's note says.
    static std::unique_ptr<PolarPatchTable const> Create(PolarRefiner const& refiner,
                                                         Options options = Options());
};

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_PATCH_TABLE_FACTORY_H
