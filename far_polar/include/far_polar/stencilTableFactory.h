//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// StencilTableFactoryReal: Far::StencilTableFactoryReal's Create() on a
// PolarRefiner, with Far's options and Far's table layouts.
//
#ifndef FAR_POLAR_STENCIL_TABLE_FACTORY_H
#define FAR_POLAR_STENCIL_TABLE_FACTORY_H

#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"

#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>

namespace far_polar {

/// \brief Far's stencil tables of a PolarRefiner: C^2PS rows at the poles,
/// Far's Catmull-Clark rows elsewhere, in the layouts Far's
/// Far::StencilTableFactoryReal<REAL>::Create(TopologyRefiner const&, Options)
/// produces. On a mesh without poles the tables are Far's own.
///
/// Options are Far's (Far::StencilTableFactoryReal<REAL>::Options), all honoured:
///  - interpolationMode: INTERPOLATE_VERTEX, INTERPOLATE_VARYING (needs
///    PolarRefiner::Options::varying) or INTERPOLATE_FACE_VARYING (channel
///    fvarChannel's values; control points are its level-0 values);
///  - maxLevel: stencils up to min(maxLevel, refiner.GetMaxLevel());
///  - generateIntermediateLevels: one stencil per vertex of every level
///    1..maxLevel, level after level, each level in its own numbering (Far's
///    order); otherwise the vertices of maxLevel only;
///  - factorizeIntermediateLevels: stencils over the control points; when
///    false each level's stencils read the previous level's points in that
///    level's numbering (as Far's; with generateIntermediateLevels false, the
///    maxLevel stencils over level maxLevel-1, which Far 3.5 does not produce:
///    it returns every level there, and fails with generateControlVerts);
///  - generateControlVerts: one identity stencil per control point first;
///  - generateOffsets: offsets are always filled, as Far's factory does.
///
/// The tables have no moment rows: each pole's five 1-link moments are
/// expanded into their 1-link weights, so a polar row has O(n) weights (the
/// factorized rows are dense on the control 1-link, as the Flattened layout
/// of PolarStencilTableFactory). PolarStencilTableFactory's chains keep the
/// moments and so O(1) weights per polar row.
template <typename REAL>
class StencilTableFactoryReal {
public:
    using FarFactory = OpenSubdiv::Far::StencilTableFactoryReal<REAL>;  ///< Far's factory
    using Options = typename FarFactory::Options;                       ///< Far's options
    using Mode = typename FarFactory::Mode;   ///< Far's interpolation modes
    using Table = FarStencilTableReal<REAL>;  ///< Far::StencilTable for float

    /// Far's mode names, so that code written for Far's factory reads unchanged.
    static constexpr Mode INTERPOLATE_VERTEX = FarFactory::INTERPOLATE_VERTEX;
    static constexpr Mode INTERPOLATE_VARYING = FarFactory::INTERPOLATE_VARYING;  ///< see above
    static constexpr Mode INTERPOLATE_FACE_VARYING =
        FarFactory::INTERPOLATE_FACE_VARYING;  ///< see above

    /// \brief The stencil table of \p refiner for \p options.
    /// @param refiner the refiner
    /// @param options Far's options (see above)
    /// \note The caller owns (deletes) the returned table, as with Far's
    ///       factory. Throws far_polar::Error for an unknown interpolation mode,
    ///       a missing face-varying channel, or varying stencils of a refiner
    ///       built without PolarRefiner::Options::varying.
    static Table const* Create(PolarRefiner const& refiner, Options options = Options());
};

/// \brief StencilTableFactoryReal in float, as Far::StencilTableFactory.
using StencilTableFactory = StencilTableFactoryReal<float>;

}  // namespace far_polar

#endif  // FAR_POLAR_STENCIL_TABLE_FACTORY_H
