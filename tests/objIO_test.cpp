//
// Tests of OBJ input/output (far_polar/objIO.h): the accepted forms, the
// OpenSubdiv tags, errors that name file and line, atomic %.17g output.
//
#include "far_polar/objIO.h"
#include "far_polar/error.h"

#include "testUtils.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace far_polar;

namespace {
std::string WriteTemp(std::string const& name, std::string const& text) {
    std::string path = testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

std::string ErrorOf(std::string const& path) {
    try {
        ReadObj(path);
    } catch (Error const& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(ObjReader, AcceptsTheCommonFaceFormsAndTags) {
    std::string path = WriteTemp("forms.obj",
                                 "# a quad and a triangle\n"
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0.5 0.25\n"
                                 "vt 0 0\nvn 0 0 1\n"
                                 "g group\ns off\n"
                                 "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
                                 "f -4//1 -1//1 -3//1   # relative indices: 2 5 3\n"
                                 "t crease 2/1/0 1 2 3.5\n"
                                 "t corner 1/1/0 0 10\n"
                                 "t interpolateboundary 1/0/0 1\n"
                                 "t smoothtriangles 1/0/0 1\n");
    std::vector<std::string> warnings;
    ControlMesh m = ReadObj(path, &warnings);
    EXPECT_EQ(m.numVertices, 5);
    EXPECT_EQ(m.faceSizes, (std::vector<int>{4, 3}));
    EXPECT_EQ(m.faceVertices, (std::vector<int>{0, 1, 2, 3, 1, 4, 2}));
    EXPECT_EQ(m.positions[3 * 4 + 2], 0.25);
    EXPECT_EQ(m.creaseVertexPairs, (std::vector<int>{1, 2}));
    EXPECT_EQ(m.creaseSharpness, (std::vector<float>{3.5f}));
    EXPECT_EQ(m.cornerVertices, (std::vector<int>{0}));
    EXPECT_EQ(m.sdcOptions.GetVtxBoundaryInterpolation(),
              OpenSubdiv::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("smoothtriangles"), std::string::npos);
}

TEST(ObjReader, DefaultsToEdgeOnlyBoundaries) {
    ControlMesh m = test::LoadShape("catmark_pole8.obj");
    EXPECT_EQ(m.sdcOptions.GetVtxBoundaryInterpolation(),
              OpenSubdiv::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    EXPECT_EQ(m.numVertices, 17);
    EXPECT_EQ(m.GetNumFaces(), 16);
}

TEST(ObjReader, ErrorsNameFileLineAndProblem) {
    struct Case {
        std::string text, expect;
    };
    std::vector<Case> cases = {
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", ":3: face has 2 vertices"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ":4: face index 4 out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4: face index 0"},
        {"v 0 0 nan\n", ":1: non-finite coordinate"},
        {"v 0 0 0\nv 1 x 0\n", ":2: bad coordinate 'x'"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", ":4: face repeats vertex"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nbogus 1\n", ":5: unknown OBJ statement 'bogus'"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt crease 2/1/0 0 1\n", ":5: 't crease' announces"},
        {"", ": no vertices"},
    };
    for (size_t i = 0; i < cases.size(); ++i) {
        std::string path = WriteTemp("bad" + std::to_string(i) + ".obj", cases[i].text);
        std::string err = ErrorOf(path);
        EXPECT_EQ(err.rfind(path, 0), 0u) << err;  // starts with the path
        EXPECT_NE(err.find(cases[i].expect), std::string::npos) << "got: " << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
    }
    EXPECT_NE(ErrorOf(testing::TempDir() + "/does-not-exist.obj").find("cannot open"),
              std::string::npos);
}

TEST(ObjReader, RejectsNonManifoldInputLikeOpenSubdivsFanShape) {
    // catmark_fan.obj has an edge shared by three faces.
    std::string err = ErrorOf(test::ShapePath("catmark_fan.obj"));
    EXPECT_NE(err.find("catmark_fan.obj:64: non-manifold edge 7-8 (shared by more than two faces)"),
              std::string::npos)
        << err;
}

TEST(ObjWriter, WritesFullPrecisionAtomically) {
    std::string path = testing::TempDir() + "/out.obj";
    std::vector<double> p = {0.1, 1.0 / 3.0, -2e-17, 1, 2, 3, 4, 5, 6};
    WriteObj(path, p, {3}, {0, 1, 2});
    ControlMesh m = ReadObj(path);
    EXPECT_EQ(m.positions, p);  // %.17g round-trips doubles exactly
    EXPECT_THROW(WriteObj("/nonexistent-dir/x.obj", p, {3}, {0, 1, 2}), Error);
    std::ifstream tmp("/nonexistent-dir/x.obj");
    EXPECT_FALSE(tmp.good());
}
