//
// Tests of far_polar/farErrors.h: OpenSubdiv Far's one process-wide error
// callback shared with a host. Refiners built on several threads at once each
// get their own Far reason and print nothing; the host's own Far errors reach
// the host's callback (or stdout, as Far prints them); a callback the host
// set on Far itself is never replaced.
//
#include "far_polar/farErrors.h"
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarRefiner.h"

#include "testUtils.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace far_polar;
namespace Far = OpenSubdiv::Far;

namespace {

// A fan Far rejects cheaply: triangles (hub, c_k, p_i), k = i mod K, around
// the hub vertex 0 through K shared (non-manifold) edges hub-c_k, and an edge
// p_i-hub each: K + n edges at the hub, above Far's valence limit (65535),
// while the mesh passes far_polar's own checks. (Triangles meeting only at
// the hub would do too, but Far's edge search at the hub is quadratic in its
// edges there: seconds per mesh.)
int const kFanShared = 256, kFanTriangles = 65300;

ControlMesh FarRejectedFan() {
    ControlMesh m;
    m.name = "fan";
    m.numVertices = 1 + kFanShared + kFanTriangles;
    m.positions = {0, 0, 0};
    for (int k = 0; k < kFanShared; ++k)
        m.positions.insert(m.positions.end(), {std::cos(k * 0.01), std::sin(k * 0.01), 0.0});
    for (int i = 0; i < kFanTriangles; ++i) {
        m.positions.insert(m.positions.end(), {std::cos(i * 1e-4), std::sin(i * 1e-4), 1.0});
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {0, 1 + i % kFanShared, 1 + kFanShared + i});
    }
    return m;
}

// Far's reason for the fan, as its TopologyRefinerFactory words it.
std::string FanReason() {
    return "vertex with valence " + std::to_string(kFanShared + kFanTriangles) + " > 65535 max";
}

// The fan given to Far directly, as a host would: Far rejects it (null).
bool HostFarCallFails(ControlMesh const& m) {
    Far::TopologyDescriptor desc;
    desc.numVertices = m.numVertices;
    desc.numFaces = m.GetNumFaces();
    desc.numVertsPerFace = m.faceSizes.data();
    desc.vertIndicesPerFace = m.faceVertices.data();
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::unique_ptr<Far::TopologyRefiner> r(
        Factory::Create(desc, Factory::Options(OpenSubdiv::Sdc::SCHEME_CATMARK)));
    return !r;
}

// What a host's callback received.
std::mutex g_hostMutex;
std::vector<std::string> g_hostMessages;

void RecordHostError(Far::ErrorType, char const* message) {
    std::lock_guard<std::mutex> lock(g_hostMutex);
    g_hostMessages.push_back(message ? message : "(null)");
}

std::vector<std::string> TakeHostMessages() {
    std::lock_guard<std::mutex> lock(g_hostMutex);
    std::vector<std::string> m;
    m.swap(g_hostMessages);
    return m;
}

// Everything written on file descriptor 1 while alive (no gtest assertion
// inside: its failure lines would land here).
class StdoutCapture {
public:
    StdoutCapture() {
        _path = testing::TempDir() + "/farErrors_stdout." + std::to_string(getpid());
        std::fflush(stdout);
        _saved = dup(1);
        int fd = open(_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(fd, 1);
        close(fd);
    }
    std::string Finish() {
        std::fflush(stdout);
        dup2(_saved, 1);
        close(_saved);
        std::ifstream in(_path);
        std::stringstream ss;
        ss << in.rdbuf();
        std::remove(_path.c_str());
        return ss.str();
    }

private:
    std::string _path;
    int _saved = -1;
};

// The message of the Error building and refining \p m throws ("" if none).
std::string RefineError(ControlMesh const& m, int level) {
    try {
        PolarRefiner r(m);
        r.RefineUniform(level);
        return "";
    } catch (Error const& e) {
        return e.what();
    }
}

}  // namespace

// Three threads build refiners at once, 60 rounds: two refine the globe to
// level 2 (a Far refiner per level), one builds the fan, which Far rejects.
// Every rejection names Far's reason, nothing reaches the host's callback,
// and nothing is printed. (With the former set-and-clear of Far's callback
// around each Far call, 51 of 60 rounds lost the reason and Far printed its
// line on stdout.)
TEST(FarErrors, RefinersOnThreadsEachGetTheirOwnFarReason) {
    ControlMesh globe = ReadObj(test::DataPath("globe.obj")), fan = FarRejectedFan();
    SetFarErrorCallback(RecordHostError);
    int const rounds = 60;
    std::vector<std::string> rejections(rounds), globeErrors;
    StdoutCapture capture;
    for (int k = 0; k < rounds; ++k) {
        std::string a, b;
        std::thread t0([&] { a = RefineError(globe, 2); });
        std::thread t1([&] { rejections[k] = RefineError(fan, 1); });
        std::thread t2([&] { b = RefineError(globe, 2); });
        t0.join(), t1.join(), t2.join();
        for (std::string const& e : {a, b})
            if (!e.empty())
                globeErrors.push_back(e);
    }
    std::string printed = capture.Finish();
    SetFarErrorCallback(nullptr);
    std::string const expected = "fan: OpenSubdiv Far rejected the mesh topology: " + FanReason();
    for (int k = 0; k < rounds; ++k)
        EXPECT_EQ(rejections[k], expected) << "round " << k;
    EXPECT_TRUE(globeErrors.empty()) << globeErrors.front();
    EXPECT_EQ(printed, "");
    EXPECT_TRUE(TakeHostMessages().empty());
}

// The host's own Far calls: their errors go to the callback registered
// through far_polar (and far_polar's rejections do not), or without one, to
// stdout as Far prints them itself.
TEST(FarErrors, HostsOwnFarErrorsReachItsCallback) {
    ControlMesh fan = FarRejectedFan();
    SetFarErrorCallback(RecordHostError);
    EXPECT_EQ(GetFarErrorCallback(), &RecordHostError);
    EXPECT_TRUE(HostFarCallFails(fan));
    EXPECT_NE(RefineError(fan, 0).find(FanReason()), std::string::npos);
    std::vector<std::string> got = TakeHostMessages();
    ASSERT_EQ(got.size(), 1u);
    EXPECT_NE(got[0].find("TopologyRefinerFactory"), std::string::npos) << got[0];
    EXPECT_NE(got[0].find(FanReason()), std::string::npos) << got[0];

    SetFarErrorCallback(nullptr);
    EXPECT_EQ(GetFarErrorCallback(), nullptr);
    StdoutCapture capture;
    bool failed = HostFarCallFails(fan);
    std::string rejected = RefineError(fan, 0);
    std::string printed = capture.Finish();
    EXPECT_TRUE(failed);
    EXPECT_NE(rejected.find(FanReason()), std::string::npos) << rejected;
    // one line, from the host's call only, as Far prints it without a callback
    EXPECT_EQ(printed,
              "Error: Failure in TopologyRefinerFactory<>::Create() -- " + FanReason() + ".\n");
    EXPECT_EQ(std::count(printed.begin(), printed.end(), '\n'), 1) << printed;
    EXPECT_TRUE(TakeHostMessages().empty());
}

// A host that sets Far::SetErrorCallback itself keeps it: far_polar's
// refiners (accepted or rejected) never replace or clear it; far_polar's
// rejection then reaches it too and the Error has no Far reason (documented).
TEST(FarErrors, NeverReplacesACallbackTheHostSetOnFar) {
    ControlMesh globe = ReadObj(test::DataPath("globe.obj")), fan = FarRejectedFan();
    Far::SetErrorCallback(RecordHostError);
    std::string ok = RefineError(globe, 2), rejected = RefineError(fan, 1);
    bool failed = HostFarCallFails(fan);
    Far::SetErrorCallback(FarErrorHandler);  // far_polar's sorting again
    EXPECT_EQ(ok, "");
    EXPECT_EQ(rejected, "fan: OpenSubdiv Far rejected the mesh topology");
    EXPECT_TRUE(failed);
    std::vector<std::string> got = TakeHostMessages();
    ASSERT_EQ(got.size(), 2u);  // far_polar's rejection, then the host's own
    for (std::string const& m : got)
        EXPECT_NE(m.find(FanReason()), std::string::npos) << m;
    // restored: the reason is back
    EXPECT_NE(RefineError(fan, 1).find(FanReason()), std::string::npos);
    EXPECT_TRUE(TakeHostMessages().empty());
}
