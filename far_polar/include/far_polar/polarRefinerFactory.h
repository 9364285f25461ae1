//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_REFINER_FACTORY_H
#define FAR_POLAR_POLAR_REFINER_FACTORY_H

#include "far_polar/controlMesh.h"
#include "far_polar/error.h"
#include "far_polar/polarRefiner.h"

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefiner.h>
#include <opensubdiv/sdc/options.h>
#include <opensubdiv/sdc/types.h>

#include <memory>

namespace far_polar {

/// \brief Builds a PolarRefiner from what a Far client already holds: a
/// Far::TopologyDescriptor, as Far::TopologyRefinerFactory<TopologyDescriptor>
/// does, or an unrefined Far::TopologyRefiner.
///
/// Construction is topological: no positions are needed (detection looks at
/// topology only); evaluation calls take the points (PrimvarRefinerReal,
/// RefinePositions(), the stencil tables). Every descriptor field is honoured:
/// faces, creases, corners, holes, isLeftHanded (Far's reversal of each face
/// after its first vertex) and face-varying channels (value topology only).
class PolarRefinerFactory {
public:
    /// \brief What Far::TopologyRefinerFactory<>::Options holds, plus
    /// far_polar's own options (PolarRefinerOptions, inherited).
    struct Options : PolarRefinerOptions {
        /// \brief As Far's: Options(Sdc::SchemeType, Sdc::Options).
        /// @param sdcType the subdivision scheme; only Sdc::SCHEME_CATMARK is accepted
        /// @param sdcOptions passed to Far unchanged (Far's defaults, e.g.
        ///        VTX_BOUNDARY_NONE, unless set)
        Options(OpenSubdiv::Sdc::SchemeType sdcType = OpenSubdiv::Sdc::SCHEME_CATMARK,
                OpenSubdiv::Sdc::Options sdcOptions = OpenSubdiv::Sdc::Options())
            : schemeType(sdcType), schemeOptions(sdcOptions) {}

        OpenSubdiv::Sdc::SchemeType schemeType;  ///< must be Sdc::SCHEME_CATMARK
        OpenSubdiv::Sdc::Options schemeOptions;  ///< Sdc options passed to Far
        /// As Far's validateFullTopology: also build Far's refiner with full
        /// topology validation and fail when Far finds a problem.
        bool validateFullTopology = false;
    };

    /// \brief A refiner over \p descriptor, as
    /// Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create().
    /// @param descriptor the control mesh's topology, as Far reads it
    /// @param options scheme, Sdc options, validation, far_polar's options
    /// @return the refiner, owned by the caller
    /// \note Throws far_polar::Error for a scheme other than Catmark, for
    ///       indices out of range, and for topology Far rejects (Far's reason
    ///       in the message), where Far's factory returns null.
    static std::unique_ptr<PolarRefiner> Create(
        OpenSubdiv::Far::TopologyDescriptor const& descriptor, Options const& options = Options());

    /// \brief A refiner over level 0 of a Far refiner the client already built
    /// (its scheme options, sharpness, holes and face-varying topology).
    /// @param baseRefiner a Catmark Far::TopologyRefiner; only its level 0 is read
    /// @param options far_polar's options (the Sdc options are the refiner's)
    /// @return the refiner, owned by the caller
    /// \note Throws far_polar::Error for a scheme other than Catmark.
    static std::unique_ptr<PolarRefiner> Create(
        OpenSubdiv::Far::TopologyRefiner const& baseRefiner,
        PolarRefinerOptions const& options = PolarRefinerOptions());

    /// \brief The control mesh (topology only, no positions) that Create()
    /// builds from \p descriptor: what a ControlMesh-based client would pass.
    /// @param descriptor as in Create()
    /// @param schemeOptions stored in ControlMesh::sdcOptions
    /// \note Throws far_polar::Error for counts or indices out of range.
    static ControlMesh ConvertDescriptor(OpenSubdiv::Far::TopologyDescriptor const& descriptor,
                                         OpenSubdiv::Sdc::Options const& schemeOptions);
};

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_REFINER_FACTORY_H
