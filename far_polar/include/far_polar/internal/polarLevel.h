//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// (Internal) The data of one refinement level, as Far keeps its levels in
// Vtr::internal::Level behind Far::TopologyLevel. Clients read levels through
// far_polar::TopologyLevel (PolarRefiner::GetLevel()); this header is
// installed only because PolarRefiner holds these structs by value.
//
#ifndef FAR_POLAR_INTERNAL_POLAR_LEVEL_H
#define FAR_POLAR_INTERNAL_POLAR_LEVEL_H

#include "far_polar/polarConfig.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace far_polar {
namespace internal {

struct FarEdgeKeys;  // far_polar/src/farTopology.h

/// \brief One face-varying channel of one refinement level.
///
/// Values are numbered as Far numbers a refined level's face-varying values;
/// the extended space appends five moment rows per configuration in which the
/// channel is continuous (configs), refined there by the C^2PS rules as the
/// positions are. At the other poles (a seam at the pole or on links 1-2) and
/// everywhere else the channel is refined by Far's face-varying rules.
struct PolarFVarLevel {
    int numValues = 0;              ///< values of the level
    std::vector<int> valueIndices;  ///< one per face-vertex, parallel to PolarLevel::faceVertices
    /// Per pole of PolarLevel::poles: its index into configs when the channel
    /// has one value at every vertex of links 0-2 there, else -1.
    std::vector<int> poleConfig;
    /// The continuous poles' configurations in value indices (pole, link1,
    /// link2 hold value indices; fanFaces are the vertex configuration's).
    std::vector<PolarConfig> configs;

    /// \brief Moment rows of this channel (five per continuous pole).
    int GetNumMoments() const { return 5 * (int)configs.size(); }
    /// \brief The channel's extended space: values, then the moment rows.
    int GetExtendedSize() const { return numValues + GetNumMoments(); }
    /// \brief Index of moment k of configs[i] in the extended space.
    int GetMomentIndex(int i, int k) const { return numValues + 5 * i + k; }
};

/// \brief The topology of one refinement level.
struct PolarLevel {
    int numVertices = 0;            ///< vertices of the level
    std::vector<int> faceSizes;     ///< vertices per face
    std::vector<int> faceVertices;  ///< face vertex indices, concatenated
    std::vector<int>
        faceOffsets;  ///< first faceVertices entry of each face, plus the total (IndexFaces())
    std::vector<uint8_t> poleTriangle;  ///< 1 for a face of a polar fan
    /// 1 for a hole face (Far's TopologyLevel::IsFaceHole: a control hole, a
    /// child of one, or a face at the boundary with VTX_BOUNDARY_NONE). Hole
    /// faces stay in the face lists (their vertices refine as Far refines
    /// them) but are left out of what is shown or exported (GetVisibleFaces()).
    std::vector<uint8_t> faceHole;
    std::vector<PolarConfig> poles;      ///< configurations, valence n * 2^m
    std::vector<int> creaseVertexPairs;  ///< sharp edges carried to the next level
    std::vector<float> creaseSharpness;  ///< sharpness of each edge of creaseVertexPairs
    std::vector<int> cornerVertices;     ///< sharp vertices carried to the next level
    std::vector<float> cornerSharpness;  ///< sharpness of each vertex of cornerVertices
    std::vector<PolarFVarLevel> fvar;    ///< face-varying channels (ControlMesh::fvarChannels)
    /// Far's edges of this level as its parent's refined Far level knows them
    /// (set by a refinement step; null at level 0 and where a step did not
    /// derive them): Far's refiner for the level is then given its full
    /// topology instead of rebuilding it from the face list.
    std::shared_ptr<FarEdgeKeys const> farEdges;

    /// \brief Number of faces (entries of faceSizes).
    int GetNumFaces() const { return (int)faceSizes.size(); }
    /// \brief Auxiliary moment rows of this level (five per pole, see Moment).
    int GetNumMoments() const { return 5 * (int)poles.size(); }
    /// \brief The level's extended space: vertices, then the moment rows.
    int GetExtendedSize() const { return numVertices + GetNumMoments(); }
    /// \brief Index of moment k of pole p in the extended space.
    int GetMomentIndex(int p, int k) const { return numVertices + 5 * p + k; }
};

/// \brief Fills PolarLevel::faceOffsets from PolarLevel::faceSizes.
inline void IndexFaces(PolarLevel& level) {
    level.faceOffsets.resize(level.faceSizes.size() + 1);
    int sum = 0;
    for (std::size_t f = 0; f < level.faceSizes.size(); ++f) {
        level.faceOffsets[f] = sum;
        sum += level.faceSizes[f];
    }
    level.faceOffsets[level.faceSizes.size()] = sum;
}

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_INTERNAL_POLAR_LEVEL_H
