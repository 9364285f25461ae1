//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_LIMIT_STENCIL_TABLE_FACTORY_H
#define FAR_POLAR_LIMIT_STENCIL_TABLE_FACTORY_H

#include "far_polar/polarRefiner.h"
#include "far_polar/polarSurfaceFactory.h"

#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>

namespace far_polar {

/// \brief Limit stencils at arbitrary ptex locations of a PolarRefiner's
/// control mesh, as Far::LimitStencilTableFactoryReal<REAL> makes them for a
/// Far::TopologyRefiner: the same LocationArray (ptex face, s, t arrays) and
/// LocationArrayVec (Far's own types), the same Options fields, and a
/// Far::LimitStencilTableReal<REAL> that any consumer of Far's takes.
///
/// Stencils are exact C^2PS limits (PolarSurfaceFactory's surfaces: Bfr's
/// away from the poles, the C^2PS patch-table limit on the faces of links
/// 0-2), on the control vertices. Derivatives are with respect to ptex (s, t)
/// in Far's convention: on a quad the ptex face's own coordinates, on a
/// sub-face of a non-quad twice the sub-face's normalized ptex coordinates
/// (Far's 2^depth scaling; Bfr's sub-face tile coordinate), in the pole
/// corners too. At the pole itself (s = t = 0 of a pole corner) the
/// derivatives are the one-sided ones along the corner's two edges (see
/// Surface). Face-varying stencils (INTERPOLATE_FACE_VARYING, fvarChannel)
/// are on the channel's control values, from the factory's face-varying
/// surfaces, polar faces included.
///
/// A refiner with prepared poles (PolarRefiner::Options::preparePoles): the
/// locations are ptex locations of the prepared cage (level 0, whose faces
/// the surfaces have), and the stencils are on the original control points
/// (or values), composed with the preparation's operator.
template <typename REAL>
class LimitStencilTableFactoryReal {
public:
    /// \brief Far's modes (INTERPOLATE_VERTEX, INTERPOLATE_VARYING, INTERPOLATE_FACE_VARYING).
    using Mode = typename OpenSubdiv::Far::LimitStencilTableFactoryReal<REAL>::Mode;
    /// \brief Far's options: interpolationMode, generate1stDerivatives (default
    /// on), generate2ndDerivatives, fvarChannel.
    using Options = typename OpenSubdiv::Far::LimitStencilTableFactoryReal<REAL>::Options;
    /// \brief Far's location descriptor: ptexIdx, numLocations, s and t arrays.
    using LocationArray =
        typename OpenSubdiv::Far::LimitStencilTableFactoryReal<REAL>::LocationArray;
    /// \brief Far's vector of location arrays.
    using LocationArrayVec =
        typename OpenSubdiv::Far::LimitStencilTableFactoryReal<REAL>::LocationArrayVec;

    /// \brief One stencil per location, in the order of \p locationArrays.
    ///
    /// @param refiner        the refiner (need not be refined)
    /// @param locationArrays ptex locations, (s, t) in [0, 1]
    /// @param options        Far's options
    /// @param factory        optional: a surface factory of \p refiner to use
    ///                       (saves building one)
    /// \note The caller deletes the table. Throws far_polar::Error for a ptex
    ///       index out of range, a hole face, and a face-varying channel out of
    ///       range.
    static OpenSubdiv::Far::LimitStencilTableReal<REAL> const* Create(
        PolarRefiner const& refiner, LocationArrayVec const& locationArrays,
        Options options = Options(), PolarSurfaceFactory const* factory = nullptr);
};

/// \brief The float factory (as Far::LimitStencilTableFactory).
using LimitStencilTableFactory = LimitStencilTableFactoryReal<float>;

}  // namespace far_polar

#endif  // FAR_POLAR_LIMIT_STENCIL_TABLE_FACTORY_H
