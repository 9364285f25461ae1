//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_FAR_DESCRIPTOR_H
#define FAR_POLAR_FAR_DESCRIPTOR_H

#include "far_polar/controlMesh.h"

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

namespace far_polar {

/// \brief A Far::TopologyDescriptor over the arrays of a ControlMesh: faces,
/// creases, corners, holes and (optionally) the face-varying channels' value
/// topology, as Far's factory reads them.
///
/// The descriptor points into the mesh's arrays: the mesh must outlive it and
/// stay unchanged. Movable, not copyable (it owns the channel records the
/// descriptor points to).
class FarTopologyDescriptor {
public:
    /// \brief The descriptor of \p mesh.
    /// @param mesh the control mesh (not copied; must outlive this object)
    /// @param withFVar also describe the mesh's face-varying channels
    explicit FarTopologyDescriptor(ControlMesh const& mesh, bool withFVar = true);
    /// \brief Moves (the descriptor keeps pointing at the moved channel records).
    FarTopologyDescriptor(FarTopologyDescriptor&&) = default;
    /// \brief Moves (the descriptor keeps pointing at the moved channel records).
    FarTopologyDescriptor& operator=(FarTopologyDescriptor&&) = default;
    FarTopologyDescriptor(FarTopologyDescriptor const&) = delete;
    FarTopologyDescriptor& operator=(FarTopologyDescriptor const&) = delete;

    /// \brief The descriptor, for Far::TopologyRefinerFactory or
    /// PolarRefinerFactory::Create().
    OpenSubdiv::Far::TopologyDescriptor const& Get() const { return _descriptor; }

private:
    OpenSubdiv::Far::TopologyDescriptor _descriptor;
    std::vector<OpenSubdiv::Far::TopologyDescriptor::FVarChannel> _channels;
};

/// \brief Far's own (unrefined) Catmark refiner of \p mesh, with its Sdc
/// options: what a Far client builds from the same mesh.
/// @param mesh the control mesh
/// @param withFVar also hand Far the face-varying channels
/// @return the refiner, owned by the caller; null where Far rejects the
///         topology (as Far's factory returns null)
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> CreateFarTopologyRefiner(ControlMesh const& mesh,
                                                                           bool withFVar = true);

}  // namespace far_polar

#endif  // FAR_POLAR_FAR_DESCRIPTOR_H
