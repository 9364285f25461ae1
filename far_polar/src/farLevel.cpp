//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "farLevel.h"

#include "far_polar/farErrors.h"
#include "farTopology.h"

#include <opensubdiv/far/error.h>

#include <atomic>
#include <cstdio>
#include <string>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

// Far reports why it rejects a topology through its one process-wide error
// callback. FarErrorHandler() is put there once, at static initialization
// (before main(), before any thread of the host), and never replaced by
// far_polar: while a far_polar Far call is in flight on a thread, that
// thread's message is kept (thread_local) and becomes the far_polar::Error;
// every other message goes to the host's callback (SetFarErrorCallback()).
thread_local std::string* t_farMessage = nullptr;
std::atomic<FarErrorCallback> g_hostCallback{nullptr};

// Far's names of its error types, as Far (3.5) prints them without a callback.
char const* farErrorName(Far::ErrorType type) {
    static char const* const names[] = {"No Error", "Fatal Error", "Coding Error (internal)",
                                        "Coding Error", "Error"};
    return (unsigned)type < 5 ? names[(unsigned)type] : "Error";
}

[[maybe_unused]] bool const g_handlerInstalled = [] {
    Far::SetErrorCallback(FarErrorHandler);
    return true;
}();

}  // namespace

void SetFarErrorCallback(FarErrorCallback callback) {
    g_hostCallback.store(callback);
}

FarErrorCallback GetFarErrorCallback() {
    return g_hostCallback.load();
}

void FarErrorHandler(Far::ErrorType type, char const* message) {
    if (std::string* kept = t_farMessage) {
        if (kept->empty() && message)
            *kept = message;
        return;
    }
    if (FarErrorCallback host = g_hostCallback.load()) {
        host(type, message);
    } else if (message) {  // as Far prints without a callback
        std::printf("%s: %s\n", farErrorName(type), message);
    } else {
        std::printf("%s\n", farErrorName(type));
    }
}

namespace internal {

FarErrorCapture::FarErrorCapture() : _previous(t_farMessage) {
    t_farMessage = &_message;
}

FarErrorCapture::~FarErrorCapture() {
    t_farMessage = _previous;
}

namespace {

// Far's own message, shortened to its reason: "Failure in
// TopologyRefinerFactory<>::Create() -- REASON".
std::string farReason(std::string const& message) {
    size_t dash = message.find(" -- ");
    std::string reason = dash == std::string::npos ? message : message.substr(dash + 4);
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == '.'))
        reason.pop_back();
    return reason.substr(0, 300);
}

}  // namespace

std::unique_ptr<Far::TopologyRefiner> CreateFarRefiner(internal::PolarLevel const& level,
                                                       Sdc::Options const& sdc,
                                                       std::string const& name) {
    // A level derived from its parent's Far level hands Far its full
    // topology; where that cannot be used (farTopology.h says where), or at
    // level 0, Far rebuilds it from the face list.
    if (level.farEdges) {
        std::unique_ptr<Far::TopologyRefiner> derived =
            CreateFarRefinerFromEdges(level, sdc, nullptr);
        if (derived)
            return derived;
    }
    Far::TopologyDescriptor desc;
    desc.numVertices = level.numVertices;
    desc.numFaces = level.GetNumFaces();
    desc.numVertsPerFace = level.faceSizes.data();
    desc.vertIndicesPerFace = level.faceVertices.data();
    desc.numCreases = (int)level.creaseSharpness.size();
    desc.creaseVertexIndexPairs = level.creaseVertexPairs.data();
    desc.creaseWeights = level.creaseSharpness.data();
    desc.numCorners = (int)level.cornerSharpness.size();
    desc.cornerVertexIndices = level.cornerVertices.data();
    desc.cornerWeights = level.cornerSharpness.data();
    std::vector<int> holes;
    for (size_t f = 0; f < level.faceHole.size(); ++f)
        if (level.faceHole[f])
            holes.push_back((int)f);
    desc.numHoles = (int)holes.size();
    desc.holeIndices = holes.data();
    std::vector<Far::TopologyDescriptor::FVarChannel> channels(level.fvar.size());
    for (size_t c = 0; c < level.fvar.size(); ++c) {
        channels[c].numValues = level.fvar[c].numValues;
        channels[c].valueIndices = level.fvar[c].valueIndices.data();
    }
    desc.numFVarChannels = (int)channels.size();
    desc.fvarChannels = channels.data();
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options options(Sdc::SCHEME_CATMARK, sdc);
    options.validateFullTopology = false;
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::string message;
    {
        FarErrorCapture capture;  // Far's reason, on this thread only
        refiner.reset(Factory::Create(desc, options));
        message = capture.GetMessage();
    }
    if (!refiner)
        throw Error(name, 0,
                    "OpenSubdiv Far rejected the mesh topology" +
                        (message.empty() ? std::string() : ": " + farReason(message)));
    return refiner;
}

}  // namespace internal

void GetVisibleFaces(internal::PolarLevel const& level, std::vector<int>& faceSizes,
                     std::vector<int>& faceVertices) {
    faceSizes.clear();
    faceVertices.clear();
    faceSizes.reserve(level.faceSizes.size());
    faceVertices.reserve(level.faceVertices.size());
    size_t base = 0;
    for (size_t f = 0; f < level.faceSizes.size(); ++f) {
        int n = level.faceSizes[f];
        if (f >= level.faceHole.size() || !level.faceHole[f]) {
            faceSizes.push_back(n);
            faceVertices.insert(faceVertices.end(), level.faceVertices.begin() + base,
                                level.faceVertices.begin() + base + n);
        }
        base += (size_t)n;
    }
}

void GetVisibleFaceValues(internal::PolarLevel const& level, int channel,
                          std::vector<int>& valueIndices) {
    FAR_POLAR_CHECK(channel >= 0 && channel < (int)level.fvar.size(),
                    "GetVisibleFaceValues: no such face-varying channel");
    std::vector<int> const& all = level.fvar[channel].valueIndices;
    valueIndices.clear();
    valueIndices.reserve(all.size());
    size_t base = 0;
    for (size_t f = 0; f < level.faceSizes.size(); ++f) {
        int n = level.faceSizes[f];
        if (f >= level.faceHole.size() || !level.faceHole[f])
            valueIndices.insert(valueIndices.end(), all.begin() + base, all.begin() + base + n);
        base += (size_t)n;
    }
}

}  // namespace far_polar
