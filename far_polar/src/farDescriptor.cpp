//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/farDescriptor.h"

#include <opensubdiv/far/topologyRefinerFactory.h>

namespace far_polar {

namespace Far = OpenSubdiv::Far;

FarTopologyDescriptor::FarTopologyDescriptor(ControlMesh const& m, bool withFVar) {
    Far::TopologyDescriptor& d = _descriptor;
    d.numVertices = m.numVertices;
    d.numFaces = m.GetNumFaces();
    d.numVertsPerFace = m.faceSizes.data();
    d.vertIndicesPerFace = m.faceVertices.data();
    d.numCreases = (int)m.creaseSharpness.size();
    d.creaseVertexIndexPairs = m.creaseVertexPairs.data();
    d.creaseWeights = m.creaseSharpness.data();
    d.numCorners = (int)m.cornerSharpness.size();
    d.cornerVertexIndices = m.cornerVertices.data();
    d.cornerWeights = m.cornerSharpness.data();
    d.numHoles = (int)m.holeFaces.size();
    d.holeIndices = m.holeFaces.data();
    if (withFVar)
        for (FVarChannel const& c : m.fvarChannels) {
            Far::TopologyDescriptor::FVarChannel ch;
            ch.numValues = c.numValues;
            ch.valueIndices = c.valueIndices.data();
            _channels.push_back(ch);
        }
    d.numFVarChannels = (int)_channels.size();
    d.fvarChannels = _channels.data();
}

std::unique_ptr<Far::TopologyRefiner> CreateFarTopologyRefiner(ControlMesh const& mesh,
                                                               bool withFVar) {
    FarTopologyDescriptor desc(mesh, withFVar);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    return std::unique_ptr<Far::TopologyRefiner>(Factory::Create(
        desc.Get(), Factory::Options(OpenSubdiv::Sdc::SCHEME_CATMARK, mesh.sdcOptions)));
}

}  // namespace far_polar
