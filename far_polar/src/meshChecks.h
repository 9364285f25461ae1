//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// The checks of a face list that OpenSubdiv Far does not make itself. Far
// accepts non-manifold edges and vertices and faces that repeat a vertex, so
// these are not checked; what Far rejects, its TopologyRefinerFactory reports.
//
#ifndef FAR_POLAR_SRC_MESH_CHECKS_H
#define FAR_POLAR_SRC_MESH_CHECKS_H

#include <string>
#include <vector>

namespace far_polar {
namespace internal {

/// \brief The first problem of a face list (empty string when none): face
/// sizes below 3 or above OpenSubdiv's limit, sizes that do not add up,
/// vertex indices out of range, vertices in more faces than OpenSubdiv's
/// limit. \p where receives the offending face (-1 when the problem is not
/// one face's). Linear time, one counter per vertex.
std::string FindTopologyProblem(int numVertices, std::vector<int> const& faceSizes,
                                std::vector<int> const& faceVertices, int* where);

/// \brief Face-size check of one face (empty string when fine).
std::string FaceSizeProblem(int size);

/// \brief Counts \p v's faces in \p facesAt; the message when the count passes
/// OpenSubdiv's valence limit (empty string when fine).
std::string CountVertexFace(std::vector<int>& facesAt, int v);

/// \brief The first crease pair (index into the pairs, 2 vertices each) that is
/// no edge of the faces, or -1. The pairs' indices must be in range. Only
/// edges between two crease vertices are looked up (a hash set of the pairs).
int FindCreaseNotAnEdge(int numVertices, std::vector<int> const& faceSizes,
                        std::vector<int> const& faceVertices, std::vector<int> const& creasePairs);

}  // namespace internal
}  // namespace far_polar

#endif
