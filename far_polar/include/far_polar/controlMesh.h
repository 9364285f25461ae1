//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_CONTROL_MESH_H
#define FAR_POLAR_CONTROL_MESH_H

#include <opensubdiv/sdc/options.h>

#include <string>
#include <vector>

namespace far_polar {

/// \brief A control mesh in the layout of Far::TopologyDescriptor, plus positions.
///
/// Faces are listed as in Far: faceSizes[f] vertices each, concatenated in
/// faceVertices, counter-clockwise seen from outside. Vertex indices are 0-based.
/// Crease and corner tags follow Far's descriptor arrays.
struct ControlMesh {
    int numVertices = 0;                 ///< number of control vertices
    std::vector<int> faceSizes;          ///< vertices per face, one entry per face
    std::vector<int> faceVertices;       ///< sum(faceSizes) vertex indices
    std::vector<int> creaseVertexPairs;  ///< 2 per sharp edge
    std::vector<float> creaseSharpness;  ///< 1 per sharp edge
    std::vector<int> cornerVertices;     ///< 1 per sharp vertex
    std::vector<float> cornerSharpness;  ///< 1 per sharp vertex
    std::vector<double> positions;       ///< 3 * numVertices coordinates (x, y, z)
    std::string name;                    ///< used in messages (the file path when read)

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

/// \brief Checks a mesh given through the API: sizes agree, indices in range,
/// faces have >= 3 distinct vertices, coordinates finite and at most
/// ControlMesh::kMaxCoordinate in magnitude, sharpness finite and >= 0, face
/// sizes and vertex valences within OpenSubdiv's limit (65535), and the mesh is
/// manifold (each edge in at most two faces, consistently oriented, no bowtie
/// vertices).
///
/// \note Throws far_polar::Error naming the first problem found.
void ValidateControlMesh(ControlMesh const& mesh);

}  // namespace far_polar

#endif  // FAR_POLAR_CONTROL_MESH_H
