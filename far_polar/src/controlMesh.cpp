//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/controlMesh.h"

#include "far_polar/error.h"
#include "meshChecks.h"

#include <opensubdiv/far/types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace far_polar {
namespace internal {

std::string FaceSizeProblem(int size) {
    if (size < 3)
        return "face has " + std::to_string(size) + " vertices (at least 3 needed)";
    if (size > OpenSubdiv::Far::VALENCE_LIMIT)
        return "face has " + std::to_string(size) + " vertices, above OpenSubdiv's limit of " +
               std::to_string(OpenSubdiv::Far::VALENCE_LIMIT);
    return std::string();
}

std::string CountVertexFace(std::vector<int>& facesAt, int v) {
    if (++facesAt[v] <= OpenSubdiv::Far::VALENCE_LIMIT)
        return std::string();
    return "vertex " + std::to_string(v) + " is in more than " +
           std::to_string(OpenSubdiv::Far::VALENCE_LIMIT) +
           " faces, above OpenSubdiv's valence limit";
}

namespace {

/// Every face has 3..VALENCE_LIMIT vertices and the sizes add up.
std::string checkFaceSizes(std::vector<int> const& faceSizes, size_t numFaceVertices, int* where) {
    size_t total = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        std::string problem = FaceSizeProblem(faceSizes[f]);
        if (!problem.empty()) {
            *where = (int)f;
            return problem;
        }
        total += (size_t)faceSizes[f];
    }
    if (total != numFaceVertices)
        return "faceVertices has " + std::to_string(numFaceVertices) +
               " entries, faceSizes add up to " + std::to_string(total);
    return std::string();
}

/// Every index in range, every vertex in at most VALENCE_LIMIT faces.
std::string checkIndicesAndValences(int numVertices, std::vector<int> const& faceSizes,
                                    std::vector<int> const& faceVertices, int* where) {
    std::vector<int> facesAt(numVertices > 0 ? numVertices : 0, 0);
    size_t base = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        for (int i = 0; i < faceSizes[f]; ++i) {
            int v = faceVertices[base + i];
            std::string problem;
            if (v < 0 || v >= numVertices)
                problem = "vertex index " + std::to_string(v) + " out of range (mesh has " +
                          std::to_string(numVertices) + " vertices)";
            else
                problem = CountVertexFace(facesAt, v);
            if (!problem.empty()) {
                *where = (int)f;
                return problem;
            }
        }
        base += (size_t)faceSizes[f];
    }
    return std::string();
}

inline uint64_t edgeKey(int a, int b) {
    if (a > b)
        std::swap(a, b);
    return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

}  // namespace

int FindCreaseNotAnEdge(int numVertices, std::vector<int> const& faceSizes,
                        std::vector<int> const& faceVertices, std::vector<int> const& creasePairs) {
    if (creasePairs.empty())
        return -1;
    // The crease pairs' keys, sorted; a face edge between two crease vertices
    // marks its key found (binary search: cheaper than hashing every key).
    std::vector<uint8_t> onCrease(numVertices, 0);
    std::vector<uint64_t> wanted;
    wanted.reserve(creasePairs.size() / 2);
    for (size_t i = 0; i + 1 < creasePairs.size(); i += 2) {
        onCrease[creasePairs[i]] = onCrease[creasePairs[i + 1]] = 1;
        wanted.push_back(edgeKey(creasePairs[i], creasePairs[i + 1]));
    }
    std::sort(wanted.begin(), wanted.end());
    std::vector<uint8_t> found(wanted.size(), 0);
    size_t base = 0;
    for (int n : faceSizes) {
        for (int k = 0; k < n; ++k) {
            int a = faceVertices[base + k], b = faceVertices[base + (k + 1) % n];
            if (!onCrease[a] || !onCrease[b])
                continue;
            auto it = std::lower_bound(wanted.begin(), wanted.end(), edgeKey(a, b));
            if (it != wanted.end() && *it == edgeKey(a, b))
                found[it - wanted.begin()] = 1;
        }
        base += (size_t)n;
    }
    for (size_t i = 0; i + 1 < creasePairs.size(); i += 2) {
        uint64_t key = edgeKey(creasePairs[i], creasePairs[i + 1]);
        if (!found[std::lower_bound(wanted.begin(), wanted.end(), key) - wanted.begin()])
            return (int)(i / 2);
    }
    return -1;
}

std::string FindTopologyProblem(int numVertices, std::vector<int> const& faceSizes,
                                std::vector<int> const& faceVertices, int* where) {
    *where = -1;
    std::string problem = checkFaceSizes(faceSizes, faceVertices.size(), where);
    if (problem.empty())
        problem = checkIndicesAndValences(numVertices, faceSizes, faceVertices, where);
    return problem;
}

}  // namespace internal

namespace {

void validateFVarChannel(ControlMesh const& mesh, size_t c, std::string const& name) {
    FVarChannel const& ch = mesh.fvarChannels[c];
    std::string what = "face-varying channel " + std::to_string(c) + " ('" + ch.name + "')";
    if (ch.width < 1 || ch.width > 16)
        throw Error(name, 0, what + ": width " + std::to_string(ch.width) + " is outside 1..16");
    // No values at all: a topology-only channel (PolarRefinerFactory::Create
    // from a Far::TopologyDescriptor); the values come with each call then.
    if (ch.numValues < 0 ||
        (!ch.values.empty() && ch.values.size() != (size_t)ch.width * (size_t)ch.numValues))
        throw Error(name, 0,
                    what + ": " + std::to_string(ch.values.size()) + " components, expected " +
                        std::to_string(ch.width) + " per value (" + std::to_string(ch.numValues) +
                        " values)");
    if (ch.valueIndices.size() != mesh.faceVertices.size())
        throw Error(name, 0,
                    what + ": " + std::to_string(ch.valueIndices.size()) +
                        " value indices, expected one per face-vertex (" +
                        std::to_string(mesh.faceVertices.size()) + ")");
    for (size_t i = 0; i < ch.valueIndices.size(); ++i)
        if (ch.valueIndices[i] < 0 || ch.valueIndices[i] >= ch.numValues)
            throw Error(name, 0,
                        what + ": value index " + std::to_string(ch.valueIndices[i]) +
                            " at face-vertex " + std::to_string(i) + " out of range (" +
                            std::to_string(ch.numValues) + " values)");
    for (size_t i = 0; i < ch.values.size(); ++i)
        if (!std::isfinite(ch.values[i]) || std::fabs(ch.values[i]) > ControlMesh::kMaxCoordinate)
            throw Error(name, 0,
                        what + ": value " + std::to_string(i / ch.width) +
                            " is not finite or above 1e30 in magnitude");
}

}  // namespace

void ValidateControlMesh(ControlMesh const& mesh) {
    std::string const& name = mesh.name.empty() ? std::string("mesh") : mesh.name;
    if (mesh.numVertices <= 0)
        throw Error(name, 0, "mesh has no vertices");
    if (mesh.faceSizes.empty())
        throw Error(name, 0, "mesh has no faces");
    // No positions at all: a topology-only mesh (refinement and tables need
    // none; the positions come with each evaluation then).
    if (!mesh.positions.empty() && mesh.positions.size() != 3 * (size_t)mesh.numVertices)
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
    // Far would only warn (on stdout) and drop the tag.
    int missing = internal::FindCreaseNotAnEdge(mesh.numVertices, mesh.faceSizes, mesh.faceVertices,
                                                mesh.creaseVertexPairs);
    if (missing >= 0)
        throw Error(name, 0,
                    "crease on " + std::to_string(mesh.creaseVertexPairs[2 * missing]) + "-" +
                        std::to_string(mesh.creaseVertexPairs[2 * missing + 1]) +
                        ", which is not an edge of the mesh");
    for (float s : mesh.cornerSharpness)
        if (!std::isfinite(s) || s < 0.0f)
            throw Error(name, 0, "corner sharpness must be >= 0");
    for (int f : mesh.holeFaces)
        if (f < 0 || f >= mesh.GetNumFaces())
            throw Error(name, 0, "hole face " + std::to_string(f) + " out of range");
    for (size_t c = 0; c < mesh.fvarChannels.size(); ++c)
        validateFVarChannel(mesh, c, name);
}

}  // namespace far_polar
