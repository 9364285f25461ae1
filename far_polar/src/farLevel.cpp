//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "farLevel.h"

namespace far_polar {
namespace internal {

std::unique_ptr<Far::TopologyRefiner> CreateFarRefiner(PolarLevel const& level,
                                                       Sdc::Options const& sdc,
                                                       std::string const& name) {
    Far::TopologyDescriptor desc;
    desc.numVertices = level.numVertices;
    desc.numFaces = level.GetNumFaces();
    desc.numVertsPerFace = level.faceSizes.data();
    desc.vertIndicesPerFace = level.faceVertices.data();
    desc.numCreases = (int)level.creaseSharpness.size();
    desc.creaseVertexIndexPairs = level.creaseVertexPairs.data();
    desc.creaseWeights = level.creaseSharpness.data();
    desc.numCorners = (int)level.cornerSharpness.size();
    desc.cornerVertexIndices = level.cornerVertices.data();
    desc.cornerWeights = level.cornerSharpness.data();
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options options(Sdc::SCHEME_CATMARK, sdc);
    options.validateFullTopology = false;
    std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, options));
    if (!refiner)
        throw Error(name, 0, "OpenSubdiv Far rejected the mesh topology");
    return refiner;
}

}  // namespace internal
}  // namespace far_polar
