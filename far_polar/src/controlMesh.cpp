//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/controlMesh.h"

#include "far_polar/error.h"
#include "meshChecks.h"

#include <opensubdiv/far/types.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>

namespace far_polar {
namespace internal {

namespace {
inline uint64_t edgeKey(int a, int b) {
    return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

int findRoot(std::vector<int>& parent, int i) {
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}
}  // namespace

// Each check reports the first offending face through \p where, so that the
// OBJ reader can name its line.
std::string FindTopologyProblem(int numVertices, std::vector<int> const& faceSizes,
                                std::vector<int> const& faceVertices, int* where) {
    *where = -1;
    size_t total = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        if (faceSizes[f] < 3) {
            *where = (int)f;
            return "face has " + std::to_string(faceSizes[f]) + " vertices (at least 3 needed)";
        }
        total += (size_t)faceSizes[f];
    }
    if (total != faceVertices.size())
        return "faceVertices has " + std::to_string(faceVertices.size()) +
               " entries, faceSizes add up to " + std::to_string(total);

    // Sizes and ranges and repeated vertices first (O(total) with a mark per
    // vertex), then at most two faces per edge, then unique directed edges (a
    // repeat means a duplicated face or inconsistent orientation).
    std::unordered_map<uint64_t, int> directed;
    directed.reserve(total * 2);
    std::vector<int> seenIn(numVertices > 0 ? numVertices : 0, -1);
    std::vector<int> facesAt(seenIn.size(), 0), edgesAt(seenIn.size(), 0);
    size_t base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        int const* fv = &faceVertices[base];
        if (n > OpenSubdiv::Far::VALENCE_LIMIT) {
            *where = (int)f;
            return "face has " + std::to_string(n) + " vertices, above OpenSubdiv's limit of " +
                   std::to_string(OpenSubdiv::Far::VALENCE_LIMIT);
        }
        for (int i = 0; i < n; ++i) {
            if (fv[i] < 0 || fv[i] >= numVertices) {
                *where = (int)f;
                return "vertex index " + std::to_string(fv[i]) + " out of range (mesh has " +
                       std::to_string(numVertices) + " vertices)";
            }
            if (seenIn[fv[i]] == (int)f) {
                *where = (int)f;
                return "face repeats vertex " + std::to_string(fv[i]) + " (degenerate face)";
            }
            seenIn[fv[i]] = (int)f;
            ++facesAt[fv[i]];
        }
        base += (size_t)n;
    }
    std::unordered_map<uint64_t, int> facesOnEdge;
    facesOnEdge.reserve(total);
    base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        int const* fv = &faceVertices[base];
        for (int i = 0; i < n; ++i) {
            int a = std::min(fv[i], fv[(i + 1) % n]), b = std::max(fv[i], fv[(i + 1) % n]);
            int& count = ++facesOnEdge[edgeKey(a, b)];
            if (count == 1)
                ++edgesAt[a], ++edgesAt[b];
            if (count == 3) {
                *where = (int)f;
                return "non-manifold edge " + std::to_string(a) + "-" + std::to_string(b) +
                       " (shared by more than two faces)";
            }
        }
        base += (size_t)n;
    }
    // Far refuses a vertex with more than VALENCE_LIMIT incident edges or faces.
    base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        for (int i = 0; i < n; ++i) {
            int v = faceVertices[base + i];
            int valence = std::max(facesAt[v], edgesAt[v]);
            if (valence > OpenSubdiv::Far::VALENCE_LIMIT) {
                *where = (int)f;
                return "vertex " + std::to_string(v) + " has valence " + std::to_string(valence) +
                       ", above OpenSubdiv's limit of " +
                       std::to_string(OpenSubdiv::Far::VALENCE_LIMIT);
            }
        }
        base += (size_t)n;
    }
    base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        int const* fv = &faceVertices[base];
        for (int i = 0; i < n; ++i) {
            int a = fv[i], b = fv[(i + 1) % n];
            if (!directed.emplace(edgeKey(a, b), (int)f).second) {
                *where = (int)f;
                return "edge " + std::to_string(a) + "-" + std::to_string(b) +
                       " is used twice in the same direction (duplicated face or inconsistent "
                       "orientation)";
            }
        }
        base += (size_t)n;
    }
    // An undirected edge with both directions used twice would already have
    // failed above; so every edge has at most two faces. Now bowtie vertices:
    // the corners around each vertex must form a single fan (edge-connected).
    std::vector<int> cornerVertex(total), cornerFace(total);
    std::unordered_map<uint64_t, int> outCorner;  // directed edge v->x : corner at v
    outCorner.reserve(total * 2);
    base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        for (int i = 0; i < n; ++i) {
            size_t c = base + i;
            cornerVertex[c] = faceVertices[c];
            cornerFace[c] = (int)f;
            outCorner.emplace(edgeKey(faceVertices[c], faceVertices[base + (i + 1) % n]), (int)c);
        }
        base += (size_t)n;
    }
    std::vector<int> parent(total);
    std::iota(parent.begin(), parent.end(), 0);
    base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        for (int i = 0; i < n; ++i) {
            // Corner at v = fv[i]: its incoming edge is prev->v; the corner of
            // the neighbouring face across that edge is the one leaving v
            // towards prev.
            int v = faceVertices[base + i];
            int prev = faceVertices[base + (i + n - 1) % n];
            auto it = outCorner.find(edgeKey(v, prev));
            if (it != outCorner.end()) {
                int a = findRoot(parent, (int)(base + i)), b = findRoot(parent, it->second);
                if (a != b)
                    parent[a] = b;
            }
        }
        base += (size_t)n;
    }
    std::vector<int> fanOf(numVertices, -1);
    for (size_t c = 0; c < total; ++c) {
        int root = findRoot(parent, (int)c);
        int v = cornerVertex[c];
        if (fanOf[v] < 0)
            fanOf[v] = root;
        else if (fanOf[v] != root) {
            *where = cornerFace[c];
            return "non-manifold vertex " + std::to_string(v) +
                   " (its faces form more than one fan: bowtie)";
        }
    }
    return std::string();
}

}  // namespace internal

void ValidateControlMesh(ControlMesh const& mesh) {
    std::string const& name = mesh.name.empty() ? std::string("mesh") : mesh.name;
    if (mesh.numVertices <= 0)
        throw Error(name, 0, "mesh has no vertices");
    if (mesh.faceSizes.empty())
        throw Error(name, 0, "mesh has no faces");
    if (mesh.positions.size() != 3 * (size_t)mesh.numVertices)
        throw Error(name, 0,
                    "positions has " + std::to_string(mesh.positions.size()) +
                        " values, expected 3 per vertex (" +
                        std::to_string(3 * (size_t)mesh.numVertices) + ")");
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!std::isfinite(mesh.positions[i]))
            throw Error(name, 0,
                        "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
        if (std::fabs(mesh.positions[i]) > ControlMesh::kMaxCoordinate)
            throw Error(name, 0,
                        "vertex " + std::to_string(i / 3) +
                            " has a coordinate above 1e30 in magnitude (not supported)");
    }
    int where = -1;
    std::string problem =
        internal::FindTopologyProblem(mesh.numVertices, mesh.faceSizes, mesh.faceVertices, &where);
    if (!problem.empty())
        throw Error(name, 0, (where >= 0 ? "face " + std::to_string(where) + ": " : "") + problem);
    if (mesh.creaseVertexPairs.size() != 2 * mesh.creaseSharpness.size())
        throw Error(name, 0, "creaseVertexPairs must hold two indices per creaseSharpness value");
    if (mesh.cornerVertices.size() != mesh.cornerSharpness.size())
        throw Error(name, 0, "cornerVertices and cornerSharpness differ in size");
    for (int v : mesh.creaseVertexPairs)
        if (v < 0 || v >= mesh.numVertices)
            throw Error(name, 0, "crease vertex " + std::to_string(v) + " out of range");
    for (int v : mesh.cornerVertices)
        if (v < 0 || v >= mesh.numVertices)
            throw Error(name, 0, "corner vertex " + std::to_string(v) + " out of range");
    for (float s : mesh.creaseSharpness)
        if (!std::isfinite(s) || s < 0.0f)
            throw Error(name, 0, "crease sharpness must be >= 0");
    for (float s : mesh.cornerSharpness)
        if (!std::isfinite(s) || s < 0.0f)
            throw Error(name, 0, "corner sharpness must be >= 0");
}

}  // namespace far_polar
