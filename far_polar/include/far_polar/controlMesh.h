//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_CONTROL_MESH_H
#define FAR_POLAR_CONTROL_MESH_H

#include "far_polar/error.h"

#include <opensubdiv/sdc/options.h>

#include <string>
#include <vector>

namespace far_polar {

/// \brief One face-varying channel in the layout of
/// Far::TopologyDescriptor::FVarChannel, plus its values (texture coordinates
/// by default: two components per value).
///
/// Every face-vertex of the mesh has one value index (valueIndices parallel
/// to ControlMesh::faceVertices); faces that share a vertex and the same value
/// index are continuous there, different indices make a seam. Refined by Far's
/// face-varying rules (Sdc::Options::GetFVarLinearInterpolation()) away from
/// the poles; at a pole as docs/face-varying.md states (C^2PS where the
/// channel is continuous, the linear fan rule at a seam).
struct FVarChannel {
    int numValues = 0;              ///< distinct values of the channel
    int width = 2;                  ///< components per value (2 for u, v)
    std::vector<int> valueIndices;  ///< one per face-vertex, in [0, numValues)
    /// width * numValues components, or none: a topology-only channel whose
    /// values each refinement call is handed (PrimvarRefinerReal).
    std::vector<double> values;
    std::string name = "uv";  ///< used in messages and exports
};

/// \brief A control mesh in the layout of Far::TopologyDescriptor, plus positions.
///
/// Faces are listed as in Far: faceSizes[f] vertices each, concatenated in
/// faceVertices, counter-clockwise seen from outside. Vertex indices are 0-based.
/// Crease and corner tags follow Far's descriptor arrays. Whatever Far's
/// TopologyRefinerFactory accepts is a valid mesh: non-manifold edges and
/// vertices, faces that repeat a vertex, several parts touching at a vertex.
struct ControlMesh {
    int numVertices = 0;                 ///< number of control vertices
    std::vector<int> faceSizes;          ///< vertices per face, one entry per face
    std::vector<int> faceVertices;       ///< sum(faceSizes) vertex indices
    std::vector<int> creaseVertexPairs;  ///< 2 per sharp edge
    std::vector<float> creaseSharpness;  ///< 1 per sharp edge
    std::vector<int> cornerVertices;     ///< 1 per sharp vertex
    std::vector<float> cornerSharpness;  ///< 1 per sharp vertex
    /// Control faces tagged as holes (Far::TopologyDescriptor::holeIndices):
    /// they and their children are left out of every face list shown or
    /// exported, while their vertices refine as Far refines them.
    std::vector<int> holeFaces;
    /// 3 * numVertices coordinates (x, y, z), or none: refinement, detection
    /// and tables are topological; a topology-only mesh (built from a
    /// Far::TopologyDescriptor) has its points handed to each evaluation.
    std::vector<double> positions;
    /// Face-varying channels (OBJ `vt` with `f v/vt` fills channel 0).
    std::vector<FVarChannel> fvarChannels;
    std::string name;  ///< used in messages (the file path when read)

    /// Largest coordinate magnitude accepted: far_polar forms products of up
    /// to four coordinates (curvature at the poles), which stay finite below it.
    static constexpr double kMaxCoordinate = 1e30;

    /// Sdc options passed unchanged to Far. Default as OpenSubdiv's regression
    /// shape utilities: boundary interpolation edge-only.
    OpenSubdiv::Sdc::Options sdcOptions = DefaultSdcOptions();

    /// \brief Edge-only boundary interpolation, all else Far's defaults.
    static OpenSubdiv::Sdc::Options DefaultSdcOptions() {
        OpenSubdiv::Sdc::Options o;
        o.SetVtxBoundaryInterpolation(OpenSubdiv::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
        return o;
    }

    /// \brief Number of faces (entries of faceSizes).
    int GetNumFaces() const { return (int)faceSizes.size(); }
};

/// \brief Checks what OpenSubdiv Far does not check itself: sizes agree,
/// vertex indices in range, faces of at least 3 vertices, coordinates finite
/// and at most ControlMesh::kMaxCoordinate in magnitude, sharpness finite and
/// >= 0, tag and hole indices in range, crease pairs that are edges of the
/// faces (Far would drop them with a warning on stdout; a hash lookup of the
/// pairs only), face sizes and vertex valences
/// (faces per vertex) within OpenSubdiv's limit (65535), face-varying channels
/// whose sizes agree, value indices in range and values finite and at most
/// ControlMesh::kMaxCoordinate in magnitude. Linear in the mesh
/// size, no hashing. Topology Far rejects is reported when Far's refiner is
/// built (PolarRefiner's constructor).
///
/// @param mesh the mesh to check (its name starts each message)
/// \note Throws far_polar::Error naming the first problem found.
void ValidateControlMesh(ControlMesh const& mesh);

}  // namespace far_polar

#endif  // FAR_POLAR_CONTROL_MESH_H
