//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
#ifndef FAR_POLAR_SRC_MESH_CHECKS_H
#define FAR_POLAR_SRC_MESH_CHECKS_H

#include <string>
#include <vector>

namespace far_polar {
namespace internal {

/// \brief The first topological problem of a face list (empty string when
/// none): face sizes, index ranges, repeated vertices, non-manifold or
/// inconsistently oriented edges, bowtie vertices. \p where receives the
/// offending face (-1 when the problem is not one face's).
std::string FindTopologyProblem(int numVertices, std::vector<int> const& faceSizes,
                                std::vector<int> const& faceVertices, int* where);

}  // namespace internal
}  // namespace far_polar

#endif
