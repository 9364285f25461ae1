//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// A refined level's full Far topology, handed to Far through a
// Far::TopologyRefinerFactory specialization instead of a face list that Far
// would have to rebuild its edges from. The edges are known from the Far level
// the level was derived from (its parent refined once): every face-corner
// carries the identity ("key") of the edge leaving it. Two effects:
//
// - linear cost: a face-list rebuild finds each edge by a search among the
//   edges of its first vertex, quadratic in the valence at a pole;
// - Far's edges: a face-list rebuild merges two edges with the same end
//   vertices (which Far keeps apart, e.g. the two child edges of an edge that
//   starts and ends at one vertex); keys keep them apart.
//
// Everything else -- the numbering of the edges (so of the next level's
// vertices), the order of every relation, the non-manifold tags -- is what
// Far's own face-list rebuild (Vtr's Level::completeTopologyFromFaceVertices)
// gives, so that levels are numbered and summed exactly as before.
//
#ifndef FAR_POLAR_SRC_FAR_TOPOLOGY_H
#define FAR_POLAR_SRC_FAR_TOPOLOGY_H

#include "far_polar/internal/polarLevel.h"

#include <opensubdiv/far/topologyRefiner.h>
#include <opensubdiv/sdc/options.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace far_polar {
namespace internal {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

/// \brief The edges of a level as the Far refiner that made it knows them
/// (PolarLevel::farEdges).
///
/// Per face-corner the key of the edge from that corner to the next: an edge
/// of Far's refined level, named from the parent level (half of a parent
/// edge, or an edge inside a parent face; keys below numFarEdges, see
/// polarStep.cpp's childEdgeKeys()), or a new diagonal of a split fan-corner
/// quad (keys from numFarEdges on). Far's non-manifold tags of those edges and
/// of the vertices come with them.
struct FarEdgeKeys {
    int numKeys = 0;                         ///< keys in all
    int numFarEdges = 0;                     ///< keys that may name Far's edges
    std::vector<int> cornerKeys;             ///< parallel to PolarLevel::faceVertices
    std::vector<uint8_t> edgeNonManifold;    ///< per key below numFarEdges: Far's tag
    std::vector<uint8_t> vertexNonManifold;  ///< per vertex: Far's tag
};

/// \brief What Far is given for a level besides its faces: the edges of its
/// face-corners, the end vertices of each edge, the layout of the edge-face,
/// vertex-face and vertex-edge relations (filled in Far's own arrays when the
/// refiner is created) and the non-manifold tags.
struct FarTopology {
    int numEdges = 0;
    std::vector<int> faceOffsets;        ///< per face, plus the total
    std::vector<int> faceEdges;          ///< parallel to PolarLevel::faceVertices
    std::vector<int> edgeVertices;       ///< two per edge
    std::vector<int> edgeFaceOffsets;    ///< per edge, plus the total
    std::vector<int> vertexFaceOffsets;  ///< per vertex, plus the total
    std::vector<int> vertexEdgeOffsets;  ///< per vertex, plus the total
    std::vector<uint8_t> edgeNonManifold;
    std::vector<uint8_t> vertexNonManifold;  ///< completed by CreateFarRefinerFromTopology()
};

/// Builds \p level's topology as Far's face-list rebuild does (edges
/// numbered as the faces meet them, the same non-manifold tests; the
/// relations are then filled in face order and the faces and edges of each
/// manifold vertex ordered counter-clockwise from its first face or its
/// leading boundary edge, as Vtr's Level::completeTopologyFromFaceVertices
/// does), except that two corners share an edge when they share its key, not
/// merely its end vertices; Far's own non-manifold tags are added. False, with
/// the reason in \p why, where the keys do not fit the level or Far could not
/// be given the result: a vertex in more faces than any face has vertices or
/// any vertex has edges (Far's maximum valence cannot be set from outside; a
/// non-manifold case), or a valence above OpenSubdiv's limit.
bool BuildFarTopology(PolarLevel const& level, FarEdgeKeys const& keys, FarTopology& out,
                      std::string* why);

/// Far's refiner over \p level with the topology \p topo (BuildFarTopology(),
/// whose vertex tags are completed here), \p level's sharpness, holes and
/// face-varying channels; unrefined. Null, with Far's reason in \p why, where
/// Far rejects it.
std::unique_ptr<Far::TopologyRefiner> CreateFarRefinerFromTopology(PolarLevel const& level,
                                                                   FarTopology& topo,
                                                                   Sdc::Options const& sdc,
                                                                   std::string* why);

/// Far's refiner over \p level from its PolarLevel::farEdges
/// (BuildFarTopology(), then CreateFarRefinerFromTopology()); null, with the
/// reason in \p why, where the level has none or they cannot be used.
std::unique_ptr<Far::TopologyRefiner> CreateFarRefinerFromEdges(PolarLevel const& level,
                                                                Sdc::Options const& sdc,
                                                                std::string* why);

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_FAR_TOPOLOGY_H
