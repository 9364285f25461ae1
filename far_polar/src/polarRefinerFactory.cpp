//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PolarRefinerFactory: a PolarRefiner from a Far::TopologyDescriptor or from
// level 0 of a Far::TopologyRefiner, as a Far client builds its refiner.
//
#include "far_polar/polarRefinerFactory.h"
#include "far_polar/farDescriptor.h"

#include "farLevel.h"

#include <opensubdiv/far/topologyLevel.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <string>

namespace far_polar {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

std::string const kName = "TopologyDescriptor";

void requireCatmark(Sdc::SchemeType type, char const* where) {
    if (type == Sdc::SCHEME_CATMARK)
        return;
    std::string scheme = type == Sdc::SCHEME_LOOP ? "Loop" : "Bilinear";
    throw Error(std::string(where) + ": scheme " + scheme +
                " is not supported: far_polar refines Catmull-Clark (Sdc::SCHEME_CATMARK)");
}

void requireArray(void const* p, int count, char const* field) {
    if (count < 0)
        throw Error(kName, 0, std::string(field) + ": negative count " + std::to_string(count));
    if (count > 0 && !p)
        throw Error(kName, 0,
                    std::string(field) + " is null with a count of " + std::to_string(count));
}

// Far's isLeftHanded: each face keeps its first entry, the rest reversed.
void copyFace(int const* src, int n, bool leftHanded, std::vector<int>& dst) {
    dst.push_back(src[0]);
    for (int j = 1; j < n; ++j)
        dst.push_back(leftHanded ? src[n - j] : src[j]);
}

void copyFaces(Far::TopologyDescriptor const& d, ControlMesh& m) {
    requireArray(d.numVertsPerFace, d.numFaces, "numVertsPerFace");
    m.faceSizes.assign(d.numVertsPerFace, d.numVertsPerFace + d.numFaces);
    long long total = 0;
    for (int f = 0; f < d.numFaces; ++f) {
        if (m.faceSizes[f] < 3)
            throw Error(kName, 0,
                        "face " + std::to_string(f) + " has " + std::to_string(m.faceSizes[f]) +
                            " vertices (at least 3)");
        total += m.faceSizes[f];
    }
    if (total > (1 << 30))
        throw Error(kName, 0, "too many face-vertices (" + std::to_string(total) + ")");
    requireArray(d.vertIndicesPerFace, (int)total, "vertIndicesPerFace");
    m.faceVertices.reserve((size_t)total);
    int const* fv = d.vertIndicesPerFace;
    for (int f = 0; f < d.numFaces; ++f, fv += m.faceSizes[f - 1])
        copyFace(fv, m.faceSizes[f], d.isLeftHanded, m.faceVertices);
}

void copyTags(Far::TopologyDescriptor const& d, ControlMesh& m) {
    requireArray(d.creaseVertexIndexPairs, d.numCreases, "creaseVertexIndexPairs");
    requireArray(d.creaseWeights, d.numCreases, "creaseWeights");
    m.creaseVertexPairs.assign(d.creaseVertexIndexPairs,
                               d.creaseVertexIndexPairs + 2 * d.numCreases);
    m.creaseSharpness.assign(d.creaseWeights, d.creaseWeights + d.numCreases);
    requireArray(d.cornerVertexIndices, d.numCorners, "cornerVertexIndices");
    requireArray(d.cornerWeights, d.numCorners, "cornerWeights");
    m.cornerVertices.assign(d.cornerVertexIndices, d.cornerVertexIndices + d.numCorners);
    m.cornerSharpness.assign(d.cornerWeights, d.cornerWeights + d.numCorners);
    requireArray(d.holeIndices, d.numHoles, "holeIndices");
    m.holeFaces.assign(d.holeIndices, d.holeIndices + d.numHoles);
}

void copyFVar(Far::TopologyDescriptor const& d, ControlMesh& m) {
    requireArray(d.fvarChannels, d.numFVarChannels, "fvarChannels");
    for (int c = 0; c < d.numFVarChannels; ++c) {
        Far::TopologyDescriptor::FVarChannel const& src = d.fvarChannels[c];
        requireArray(src.valueIndices, (int)m.faceVertices.size(), "fvarChannels[].valueIndices");
        FVarChannel ch;
        ch.name = "fvar" + std::to_string(c);
        ch.numValues = src.numValues;
        int const* vi = src.valueIndices;
        for (int f = 0; f < m.GetNumFaces(); vi += m.faceSizes[f], ++f)
            copyFace(vi, m.faceSizes[f], d.isLeftHanded, ch.valueIndices);
        m.fvarChannels.push_back(std::move(ch));
    }
}

// Far's own factory with validateFullTopology set: Far's verdict on the mesh,
// with Far's message.
void validateWithFar(ControlMesh const& mesh) {
    FarTopologyDescriptor d(mesh);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options o(Sdc::SCHEME_CATMARK, mesh.sdcOptions);
    o.validateFullTopology = true;
    internal::FarErrorCapture capture;  // Far's reason, on this thread only
    std::unique_ptr<Far::TopologyRefiner> far(Factory::Create(d.Get(), o));
    if (!far)
        throw Error(mesh.name, 0,
                    "Far's full topology validation failed" +
                        (capture.GetMessage().empty() ? std::string()
                                                      : ": " + capture.GetMessage()));
}

void copyLevel0Tags(Far::TopologyLevel const& L, ControlMesh& m) {
    for (int e = 0; e < L.GetNumEdges(); ++e) {
        // Far makes boundary and non-manifold edges infinitely sharp itself.
        if (L.GetEdgeFaces(e).size() != 2 || L.IsEdgeNonManifold(e))
            continue;
        float s = L.GetEdgeSharpness(e);
        if (s <= 0.0f)
            continue;
        Far::ConstIndexArray ev = L.GetEdgeVertices(e);
        m.creaseVertexPairs.push_back(ev[0]);
        m.creaseVertexPairs.push_back(ev[1]);
        m.creaseSharpness.push_back(s);
    }
    for (int v = 0; v < L.GetNumVertices(); ++v)
        if (L.GetVertexSharpness(v) > 0.0f) {
            m.cornerVertices.push_back(v);
            m.cornerSharpness.push_back(L.GetVertexSharpness(v));
        }
}

ControlMesh meshFromLevel0(Far::TopologyRefiner const& far) {
    Far::TopologyLevel const& L = far.GetLevel(0);
    ControlMesh m;
    m.name = "TopologyRefiner";
    m.sdcOptions = far.GetSchemeOptions();
    m.numVertices = L.GetNumVertices();
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        Far::ConstIndexArray fv = L.GetFaceVertices(f);
        m.faceSizes.push_back(fv.size());
        m.faceVertices.insert(m.faceVertices.end(), fv.begin(), fv.end());
        if (L.IsFaceHole(f))
            m.holeFaces.push_back(f);
    }
    copyLevel0Tags(L, m);
    for (int c = 0; c < L.GetNumFVarChannels(); ++c) {
        FVarChannel ch;
        ch.name = "fvar" + std::to_string(c);
        ch.numValues = L.GetNumFVarValues(c);
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            Far::ConstIndexArray fvv = L.GetFaceFVarValues(f, c);
            ch.valueIndices.insert(ch.valueIndices.end(), fvv.begin(), fvv.end());
        }
        m.fvarChannels.push_back(std::move(ch));
    }
    return m;
}

}  // namespace

ControlMesh PolarRefinerFactory::ConvertDescriptor(Far::TopologyDescriptor const& d,
                                                   Sdc::Options const& schemeOptions) {
    if (d.numVertices <= 0)
        throw Error(kName, 0, "numVertices is " + std::to_string(d.numVertices));
    if (d.numFaces <= 0)
        throw Error(kName, 0, "numFaces is " + std::to_string(d.numFaces));
    ControlMesh m;
    m.name = kName;
    m.numVertices = d.numVertices;
    m.sdcOptions = schemeOptions;
    copyFaces(d, m);
    copyTags(d, m);
    copyFVar(d, m);
    return m;
}

std::unique_ptr<PolarRefiner> PolarRefinerFactory::Create(Far::TopologyDescriptor const& descriptor,
                                                          Options const& options) {
    requireCatmark(options.schemeType, "PolarRefinerFactory::Create");
    ControlMesh mesh = ConvertDescriptor(descriptor, options.schemeOptions);
    ValidateControlMesh(mesh);
    if (options.validateFullTopology)
        validateWithFar(mesh);
    return std::unique_ptr<PolarRefiner>(
        new PolarRefiner(mesh, static_cast<PolarRefinerOptions const&>(options)));
}

std::unique_ptr<PolarRefiner> PolarRefinerFactory::Create(Far::TopologyRefiner const& baseRefiner,
                                                          PolarRefinerOptions const& options) {
    requireCatmark(baseRefiner.GetSchemeType(), "PolarRefinerFactory::Create");
    return std::unique_ptr<PolarRefiner>(new PolarRefiner(meshFromLevel0(baseRefiner), options));
}

}  // namespace far_polar
