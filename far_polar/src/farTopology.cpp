//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// A level's full topology for Far (see farTopology.h): the steps of Vtr's
// Level::completeTopologyFromFaceVertices (OpenSubdiv 3.5, vtr/level.cpp),
// with edges found by key, and a TopologyRefinerFactory specialization that
// hands the result to Far.
//
#include "farTopology.h"

#include "farLevel.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>

namespace far_polar {
namespace internal {

namespace {

/// The edges of every face-corner, created as the faces meet them (Far's
/// first pass), with the counts of every relation.
struct EdgePass {
    std::vector<int> edgeFaceCount, edgeLastFace, vertexFaceCount, vertexEdgeCount;
    std::vector<int> nonManifoldEdges;
};

void createEdges(PolarLevel const& level, FarEdgeKeys const& keys, FarTopology& t, EdgePass& p) {
    int nv = level.numVertices;
    size_t corners = level.faceVertices.size();
    std::vector<int> edgeOfKey(keys.numKeys, -1);
    t.faceEdges.assign(corners, -1);
    t.edgeVertices.reserve(corners);
    p.edgeFaceCount.reserve(corners / 2 + 1);
    p.edgeLastFace.reserve(corners / 2 + 1);
    p.vertexFaceCount.assign(nv, 0);
    p.vertexEdgeCount.assign(nv, 0);
    for (int f = 0; f < level.GetNumFaces(); ++f) {
        int b = t.faceOffsets[f], n = level.faceSizes[f];
        for (int i = 0; i < n; ++i) {
            int v0 = level.faceVertices[b + i], v1 = level.faceVertices[b + (i + 1) % n];
            int key = keys.cornerKeys[b + i];
            int e = -1;
            if (v0 != v1)
                e = edgeOfKey[key];
            else
                p.nonManifoldEdges.push_back(t.numEdges);
            if (e >= 0) {
                if (p.edgeLastFace[e] == f) {  // the edge again in this face: a new instance
                    p.nonManifoldEdges.push_back(e);
                    p.nonManifoldEdges.push_back(t.numEdges);
                    e = -1;
                } else if (p.edgeFaceCount[e] > 1 || v0 == t.edgeVertices[2 * e]) {
                    p.nonManifoldEdges.push_back(e);
                }
            }
            if (e < 0) {
                e = t.numEdges++;
                t.edgeVertices.push_back(v0);
                t.edgeVertices.push_back(v1);
                p.edgeFaceCount.push_back(0);
                p.edgeLastFace.push_back(-1);
                ++p.vertexEdgeCount[v0];
                ++p.vertexEdgeCount[v1];
                if (v0 != v1 && edgeOfKey[key] < 0)
                    edgeOfKey[key] = e;
            }
            ++p.edgeFaceCount[e];
            p.edgeLastFace[e] = f;
            ++p.vertexFaceCount[v0];
            t.faceEdges[b + i] = e;
        }
    }
}

std::vector<int> offsetsOf(std::vector<int> const& counts) {
    std::vector<int> o(counts.size() + 1, 0);
    for (size_t i = 0; i < counts.size(); ++i)
        o[i + 1] = o[i] + counts[i];
    return o;
}

/// Where fillRelations() writes: Far's own arrays, laid out by our offsets.
struct Relations {
    int* edgeFaces;
    int* vertexFaces;
    int* vertexEdges;
};

int findIn(int const* a, int n, int value) {
    return (int)(std::find(a, a + n, value) - a);
}

/// Vtr's Level::orderVertexFacesAndEdges on these arrays: the faces and edges
/// of vertex \p v counter-clockwise, from its first face (interior) or its
/// leading boundary edge; false where \p v is not locally manifold.
bool orderVertex(PolarLevel const& level, FarTopology const& t, Relations const& r, int v,
                 std::vector<int>& fo, std::vector<int>& eo) {
    int* vEdges = r.vertexEdges + t.vertexEdgeOffsets[v];
    int* vFaces = r.vertexFaces + t.vertexFaceOffsets[v];
    int eCount = t.vertexEdgeOffsets[v + 1] - t.vertexEdgeOffsets[v];
    int fCount = t.vertexFaceOffsets[v + 1] - t.vertexFaceOffsets[v];
    if (fCount == 0 || eCount < 2 || eCount - fCount > 1)
        return false;
    auto fverts = [&](int f) { return level.faceVertices.data() + t.faceOffsets[f]; };
    auto fedges = [&](int f) { return t.faceEdges.data() + t.faceOffsets[f]; };
    auto fsize = [&](int f) { return level.faceSizes[f]; };
    auto efaces = [&](int e) { return r.edgeFaces + t.edgeFaceOffsets[e]; };
    auto nefaces = [&](int e) { return t.edgeFaceOffsets[e + 1] - t.edgeFaceOffsets[e]; };
    int fStart = -1, eStart = -1, fvStart = 0;
    if (eCount == fCount) {
        fStart = vFaces[0];
        fvStart = findIn(fverts(fStart), fsize(fStart), v);
        eStart = fedges(fStart)[fvStart];
    } else {
        for (int i = 0; i < eCount; ++i) {
            int e = vEdges[i];
            if (nefaces(e) == 1) {
                eStart = e;
                fStart = efaces(e)[0];
                fvStart = findIn(fverts(fStart), fsize(fStart), v);
                if (eStart == fedges(fStart)[fvStart])
                    break;
            }
        }
        if (fStart < 0)
            return false;
    }
    fo.assign(1, fStart);
    eo.assign(1, eStart);
    int eFirst = eStart;
    while ((int)eo.size() < eCount) {
        int n = fsize(fStart);
        int eNext = fedges(fStart)[fvStart ? fvStart - 1 : n - 1];
        if (eNext == eStart || eNext == eFirst)
            return false;
        eo.push_back(eNext);
        if ((int)fo.size() < fCount) {
            int const* eFaces = efaces(eNext);
            int ne = nefaces(eNext);
            if (ne == 0 || (ne == 1 && eFaces[0] == fStart))
                return false;
            fStart = eFaces[eFaces[0] == fStart];
            fvStart = findIn(fedges(fStart), fsize(fStart), eNext);
            if (fvStart == fsize(fStart))
                return false;
            fo.push_back(fStart);
        }
        eStart = eNext;
    }
    if ((int)fo.size() != fCount)
        return false;
    std::copy(fo.begin(), fo.end(), vFaces);
    std::copy(eo.begin(), eo.end(), vEdges);
    return true;
}

/// Edge-faces and vertex-faces in face order, vertex-edges in edge order (as
/// Far appends them), then every manifold vertex ordered (orderVertex(); a
/// vertex that cannot be is tagged non-manifold, as Far tags it).
void fillRelations(PolarLevel const& level, FarTopology& t, Relations const& r) {
    std::vector<int> ef(t.edgeFaceOffsets.begin(), t.edgeFaceOffsets.end() - 1);
    std::vector<int> vf(t.vertexFaceOffsets.begin(), t.vertexFaceOffsets.end() - 1);
    std::vector<int> ve(t.vertexEdgeOffsets.begin(), t.vertexEdgeOffsets.end() - 1);
    for (int f = 0; f < level.GetNumFaces(); ++f)
        for (int k = t.faceOffsets[f]; k < t.faceOffsets[f + 1]; ++k) {
            r.edgeFaces[ef[t.faceEdges[k]]++] = f;
            r.vertexFaces[vf[level.faceVertices[k]]++] = f;
        }
    for (int e = 0; e < t.numEdges; ++e) {
        r.vertexEdges[ve[t.edgeVertices[2 * e]]++] = e;
        r.vertexEdges[ve[t.edgeVertices[2 * e + 1]]++] = e;
    }
    std::vector<int> fo, eo;
    for (int v = 0; v < level.numVertices; ++v)
        if (!t.vertexNonManifold[v] && !orderVertex(level, t, r, v, fo, eo))
            t.vertexNonManifold[v] = 1;
}

/// The tags of the first pass (non-manifold edges and their end vertices)
/// and Far's own (a child of a non-manifold edge or vertex is one, as in
/// Far's multi-level refiner).
void tagNonManifold(PolarLevel const& level, FarEdgeKeys const& keys, FarTopology& t,
                    EdgePass const& p) {
    t.edgeNonManifold.assign(t.numEdges, 0);
    t.vertexNonManifold.assign(level.numVertices, 0);
    for (int e : p.nonManifoldEdges) {
        t.edgeNonManifold[e] = 1;
        t.vertexNonManifold[t.edgeVertices[2 * e]] = 1;
        t.vertexNonManifold[t.edgeVertices[2 * e + 1]] = 1;
    }
    if (!keys.edgeNonManifold.empty())
        for (size_t k = 0; k < t.faceEdges.size(); ++k) {
            int key = keys.cornerKeys[k];
            if (key < keys.numFarEdges && keys.edgeNonManifold[key])
                t.edgeNonManifold[t.faceEdges[k]] = 1;
        }
    if (!keys.vertexNonManifold.empty())
        for (int v = 0; v < level.numVertices; ++v)
            t.vertexNonManifold[v] |= keys.vertexNonManifold[v];
}

}  // namespace

bool BuildFarTopology(PolarLevel const& level, FarEdgeKeys const& keys, FarTopology& t,
                      std::string* why) {
    auto fail = [why](char const* reason) {
        if (why)
            *why = reason;
        return false;
    };
    if (keys.cornerKeys.size() != level.faceVertices.size() ||
        (!keys.vertexNonManifold.empty() &&
         keys.vertexNonManifold.size() != (size_t)level.numVertices) ||
        (!keys.edgeNonManifold.empty() && keys.edgeNonManifold.size() != (size_t)keys.numFarEdges))
        return fail("the edge keys do not match the level's faces");
    for (int k : keys.cornerKeys)
        if (k < 0 || k >= keys.numKeys)
            return fail("an edge key is out of range");
    t = FarTopology();
    t.faceOffsets = offsetsOf(level.faceSizes);
    EdgePass pass;
    createEdges(level, keys, t, pass);
    t.edgeFaceOffsets = offsetsOf(pass.edgeFaceCount);
    t.vertexFaceOffsets = offsetsOf(pass.vertexFaceCount);
    t.vertexEdgeOffsets = offsetsOf(pass.vertexEdgeCount);
    tagNonManifold(level, keys, t, pass);
    int maxSize = 0, maxEdges = 0, maxFaces = 0;
    for (int n : level.faceSizes)
        maxSize = std::max(maxSize, n);
    for (int v = 0; v < level.numVertices; ++v) {
        maxEdges = std::max(maxEdges, pass.vertexEdgeCount[v]);
        maxFaces = std::max(maxFaces, pass.vertexFaceCount[v]);
    }
    if (maxFaces > std::max(maxSize, maxEdges))
        return fail("a vertex is in more faces than Far's maximum valence can be set to");
    if (std::max(maxSize, std::max(maxEdges, maxFaces)) > Far::VALENCE_LIMIT)
        return fail("a vertex's valence is above OpenSubdiv's limit");
    return true;
}

/// What the factory specialization reads.
struct FarTopologyMesh {
    PolarLevel const& level;
    FarTopology& topo;  ///< its vertex tags completed while Far is given the relations
    std::string* message;
};

}  // namespace internal
}  // namespace far_polar

// The specialization Far's factory asks for (it must live in Far's namespace).
namespace OpenSubdiv {
namespace OPENSUBDIV_VERSION {
namespace Far {

using far_polar::internal::FarTopologyMesh;

template <>
void TopologyRefinerFactory<FarTopologyMesh>::reportInvalidTopology(
    Vtr::internal::Level::TopologyError, char const* msg, FarTopologyMesh const& m) {
    if (m.message && m.message->empty() && msg)
        *m.message = msg;
}

template <>
bool TopologyRefinerFactory<FarTopologyMesh>::resizeComponentTopology(TopologyRefiner& r,
                                                                      FarTopologyMesh const& m) {
    far_polar::internal::FarTopology const& t = m.topo;
    int nv = m.level.numVertices, nf = m.level.GetNumFaces();
    setNumBaseVertices(r, nv);
    setNumBaseFaces(r, nf);
    for (int f = 0; f < nf; ++f)
        setNumBaseFaceVertices(r, f, m.level.faceSizes[f]);
    setNumBaseEdges(r, t.numEdges);
    for (int e = 0; e < t.numEdges; ++e)
        setNumBaseEdgeFaces(r, e, t.edgeFaceOffsets[e + 1] - t.edgeFaceOffsets[e]);
    // (One relation per loop: with the two interleaved in one loop, GCC 12 at
    // -O3 left every vertex-edge offset at 0.)
    for (int v = 0; v < nv; ++v)
        setNumBaseVertexFaces(r, v, t.vertexFaceOffsets[v + 1] - t.vertexFaceOffsets[v]);
    for (int v = 0; v < nv; ++v)
        setNumBaseVertexEdges(r, v, t.vertexEdgeOffsets[v + 1] - t.vertexEdgeOffsets[v]);
    // The relations must be laid out as ours are (checked where they end).
    Vtr::internal::Level const& L0 = *r._levels[0];
    if (L0.getOffsetOfVertexEdges(nv - 1) != t.vertexEdgeOffsets[nv - 1] ||
        L0.getOffsetOfVertexFaces(nv - 1) != t.vertexFaceOffsets[nv - 1] ||
        (t.numEdges > 0 &&
         L0.getOffsetOfEdgeFaces(t.numEdges - 1) != t.edgeFaceOffsets[t.numEdges - 1])) {
        reportInvalidTopology(Vtr::internal::Level::TOPOLOGY_MISSING_VERT_EDGES,
                              "Far laid out the relations differently", m);
        return false;
    }
    return true;
}

template <>
bool TopologyRefinerFactory<FarTopologyMesh>::assignComponentTopology(TopologyRefiner& r,
                                                                      FarTopologyMesh const& m) {
    far_polar::internal::FarTopology& t = m.topo;
    far_polar::internal::PolarLevel const& L = m.level;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        IndexArray fv = getBaseFaceVertices(r, f), fe = getBaseFaceEdges(r, f);
        for (int i = 0; i < fv.size(); ++i) {
            fv[i] = L.faceVertices[t.faceOffsets[f] + i];
            fe[i] = t.faceEdges[t.faceOffsets[f] + i];
        }
    }
    for (int e = 0; e < t.numEdges; ++e) {
        IndexArray ev = getBaseEdgeVertices(r, e);
        ev[0] = t.edgeVertices[2 * e];
        ev[1] = t.edgeVertices[2 * e + 1];
    }
    // Straight into Far's arrays (their layout was checked when sized).
    far_polar::internal::Relations rel{getBaseEdgeFaces(r, 0).begin(),
                                       getBaseVertexFaces(r, 0).begin(),
                                       getBaseVertexEdges(r, 0).begin()};
    far_polar::internal::fillRelations(L, t, rel);
    for (int e = 0; e < t.numEdges; ++e)
        if (t.edgeNonManifold[e])
            setBaseEdgeNonManifold(r, e, true);
    for (int v = 0; v < L.numVertices; ++v)
        if (t.vertexNonManifold[v])
            setBaseVertexNonManifold(r, v, true);
    // Far's own local indices, as its face-list rebuild assigns them.
    populateBaseLocalIndices(r);
    return true;
}

template <>
bool TopologyRefinerFactory<FarTopologyMesh>::assignComponentTags(TopologyRefiner& r,
                                                                  FarTopologyMesh const& m) {
    far_polar::internal::PolarLevel const& L = m.level;
    for (size_t i = 0; i < L.creaseSharpness.size(); ++i) {
        Index e = findBaseEdge(r, L.creaseVertexPairs[2 * i], L.creaseVertexPairs[2 * i + 1]);
        if (e == INDEX_INVALID) {
            reportInvalidTopology(Vtr::internal::Level::TOPOLOGY_INVALID_CREASE_EDGE,
                                  "a sharp edge carried to the level does not exist", m);
            return false;
        }
        setBaseEdgeSharpness(r, e, L.creaseSharpness[i]);
    }
    for (size_t i = 0; i < L.cornerSharpness.size(); ++i)
        setBaseVertexSharpness(r, L.cornerVertices[i], L.cornerSharpness[i]);
    for (size_t f = 0; f < L.faceHole.size(); ++f)
        if (L.faceHole[f])
            setBaseFaceHole(r, (Index)f, true);
    return true;
}

template <>
bool TopologyRefinerFactory<FarTopologyMesh>::assignFaceVaryingTopology(TopologyRefiner& r,
                                                                        FarTopologyMesh const& m) {
    far_polar::internal::PolarLevel const& L = m.level;
    for (size_t c = 0; c < L.fvar.size(); ++c) {
        int channel = createBaseFVarChannel(r, L.fvar[c].numValues);
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            IndexArray dst = getBaseFaceFVarValues(r, f, channel);
            for (int i = 0; i < dst.size(); ++i)
                dst[i] = L.fvar[c].valueIndices[m.topo.faceOffsets[f] + i];
        }
    }
    return true;
}

}  // namespace Far
}  // namespace OPENSUBDIV_VERSION
}  // namespace OpenSubdiv

namespace far_polar {
namespace internal {

std::unique_ptr<Far::TopologyRefiner> CreateFarRefinerFromTopology(PolarLevel const& level,
                                                                   FarTopology& topo,
                                                                   Sdc::Options const& sdc,
                                                                   std::string* why) {
    std::string message;
    FarTopologyMesh mesh{level, topo, &message};
    using Factory = Far::TopologyRefinerFactory<FarTopologyMesh>;
    Factory::Options options(Sdc::SCHEME_CATMARK, sdc);
    options.validateFullTopology = false;
    std::unique_ptr<Far::TopologyRefiner> refiner;
    {
        FarErrorCapture capture;  // Far's messages, on this thread only
        refiner.reset(Factory::Create(mesh, options));
        if (message.empty())
            message = capture.GetMessage();
    }
    if (!refiner && why)
        *why = message.empty() ? "Far rejected the level's full topology" : message;
    return refiner;
}

std::unique_ptr<Far::TopologyRefiner> CreateFarRefinerFromEdges(PolarLevel const& level,
                                                                Sdc::Options const& sdc,
                                                                std::string* why) {
    if (!level.farEdges) {
        if (why)
            *why = "the level has no edges from its parent's Far level";
        return nullptr;
    }
    FarTopology topo;
    if (!BuildFarTopology(level, *level.farEdges, topo, why))
        return nullptr;
    return CreateFarRefinerFromTopology(level, topo, sdc, why);
}

}  // namespace internal
}  // namespace far_polar
