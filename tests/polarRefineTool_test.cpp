//
// Tests of the polar_refine tool: --report against the library's closed form,
// --out against RefinePositions, and failures (exit 2, one line, no file).
//
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"

#include "testUtils.h"
#include "toolRun.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

using namespace far_polar;

namespace {

using test::Exists;
using test::RunTool;
using test::ToolRun;

std::vector<double> Numbers(std::string const& s) {
    std::vector<double> v;
    std::regex num(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), num); it != std::sregex_iterator();
         ++it)
        v.push_back(std::stod(it->str()));
    return v;
}

}  // namespace

TEST(PolarRefineTool, ReportGivesThePolesClosedForm) {
    std::string in = test::ShapePath("catmark_bishop.obj");
    ToolRun r = RunTool(in + " --level 2 --report");
    ASSERT_EQ(r.status, 0) << r.err;
    ControlMesh m = ReadObj(in);
    PolarRefiner ref(m);
    ref.RefineUniform(2);
    std::vector<PoleJet> jets = ComputePoleJets(ref, m.positions);
    ASSERT_EQ(jets.size(), 3u);
    // one JSON object with the documented keys, in order
    std::regex shape(
        R"(^\{"poles":\[.*\],"rejected":\[.*\],"level":2,"vertices":[0-9]+,"faces":[0-9]+\}\n$)");
    EXPECT_TRUE(std::regex_match(r.out, shape)) << r.out.substr(0, 300);
    for (size_t p = 0; p < jets.size(); ++p) {
        std::string key =
            "{\"vertex\":" + std::to_string(ref.GetLevel(0).poles[p].pole) + ",\"valence\":24,";
        size_t at = r.out.find(key);
        ASSERT_NE(at, std::string::npos) << key;
        std::vector<double> v = Numbers(r.out.substr(at, r.out.find('}', at) - at));
        // vertex, valence, limit xyz, normal xyz, gaussian, mean
        ASSERT_EQ(v.size(), 10u);
        for (int c = 0; c < 3; ++c) {
            EXPECT_DOUBLE_EQ(v[2 + c], jets[p].limit[c]);
            EXPECT_DOUBLE_EQ(v[5 + c], jets[p].normal[c]);
        }
        EXPECT_DOUBLE_EQ(v[8], jets[p].gaussian);
        EXPECT_DOUBLE_EQ(v[9], jets[p].mean);
    }
    EXPECT_NE(r.out.find("{\"vertex\":844,\"reason\":\"crease tag on a fan edge\"}"),
              std::string::npos);
    EXPECT_NE(r.out.find("\"vertices\":" + std::to_string(ref.GetLevel(2).numVertices)),
              std::string::npos);
}

TEST(PolarRefineTool, OutWritesTheLevelMeshInDouble) {
    std::string in = test::ShapePath("catmark_pole64.obj");
    std::string out = testing::TempDir() + "/pole64_l3.obj";
    std::remove(out.c_str());
    for (char const* scheme : {"c2ps", "catmark"}) {
        ToolRun r = RunTool(in + " --level 3 --scheme " + scheme + " --out " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        ControlMesh written = ReadObj(out);
        ControlMesh m = ReadObj(in);
        PolarRefiner::Options o;
        o.scheme = std::string(scheme) == "c2ps" ? PolarRefiner::Scheme::C2PS
                                                 : PolarRefiner::Scheme::Catmark;
        PolarRefiner ref(m, o);
        ref.RefineUniform(3);
        EXPECT_EQ(written.positions, RefinePositions(ref, m.positions, 3));  // %.17g: exact
        EXPECT_EQ(written.faceSizes, ref.GetLevel(3).faceSizes);
        EXPECT_EQ(written.faceVertices, ref.GetLevel(3).faceVertices);
    }
}

TEST(PolarRefineTool, BadInputFailsWithExit2AndNoOutput) {
    std::string out = testing::TempDir() + "/should_not_exist.obj";
    std::remove(out.c_str());
    std::string good = test::ShapePath("catmark_pole8.obj");
    struct Case {
        std::string args, expect;
    };
    std::vector<Case> cases = {
        {std::string(FAR_POLAR_SOURCE_DIR) + "/tests/data/bad/index_past_end.obj --level 1 --out " +
             out,
         "index_past_end.obj:5: face index 5 out of range"},
        {good + " --level 13 --out " + out, "level 13 is above the maximum 12"},
        {good + " --level -1 --out " + out, "level must be >= 0"},
        {good + " --level two --out " + out, "invalid level 'two'"},
        {good + " --out " + out, "--level L is required"},
        {"--level 1 --out " + out, "no input file (usage: polar_refine IN.obj --level L"},
        {good + " --level 1 --scheme loop --out " + out, "unknown scheme 'loop'"},
        {"/nonexistent.obj --level 1 --out " + out, "/nonexistent.obj: cannot open"},
        {test::ShapePath("catmark_car.obj") + " --level 11 --out " + out, "MiB"},
    };
    for (Case const& c : cases)
        test::ExpectRefused(c.args, c.expect, out);
}

// Non-manifold input (an edge in three faces) refines, with one warning line.
TEST(PolarRefineTool, NonManifoldInputRefinesWithOneWarningLine) {
    std::string in = test::ShapePath("catmark_fan.obj");
    std::string out = testing::TempDir() + "/fan_l2.obj";
    ToolRun r = RunTool(in + " --level 2 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "polar_refine: warning: " + in +
                         ": 4 non-manifold edges and 5 non-manifold vertices (refined as "
                         "OpenSubdiv Far refines them, never polar)\n");
    ControlMesh m = ReadObj(in);
    PolarRefiner ref(m);
    ref.RefineUniform(2);
    EXPECT_EQ(ReadObj(out).positions, RefinePositions(ref, m.positions, 2));
    std::remove(out.c_str());
}

// Hole faces (t hole, and Far's own holes with interpolateboundary 0) are left
// out of --out and of the report's face count.
TEST(PolarRefineTool, OutLeavesHoleFacesOut) {
    for (char const* shape : {"catmark_hole_test2.obj", "catmark_edgenone.obj"}) {
        std::string in = test::ShapePath(shape);
        std::string out = testing::TempDir() + "/holes_l2.obj";
        ToolRun r = RunTool(in + " --level 2 --report --out " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        ControlMesh m = ReadObj(in);
        PolarRefiner ref(m);
        ref.RefineUniform(2);
        PolarLevel const& L = ref.GetLevel(2);
        int holes = 0;
        for (uint8_t h : L.faceHole)
            holes += h;
        EXPECT_GT(holes, 0) << shape;
        ControlMesh written = ReadObj(out);
        EXPECT_EQ(written.GetNumFaces(), L.GetNumFaces() - holes) << shape;
        std::vector<int> sizes, verts;
        GetVisibleFaces(L, sizes, verts);
        EXPECT_EQ(written.faceSizes, sizes);
        EXPECT_EQ(written.faceVertices, verts);
        EXPECT_NE(r.out.find("\"faces\":" + std::to_string(sizes.size()) + "}"), std::string::npos)
            << r.out;
        std::remove(out.c_str());
    }
    // catmark_edgenone: Far shows 208 faces at level 2
    ToolRun r = RunTool(test::ShapePath("catmark_edgenone.obj") + " --level 2 --report");
    EXPECT_NE(r.out.find("\"faces\":208}"), std::string::npos) << r.out;
}
