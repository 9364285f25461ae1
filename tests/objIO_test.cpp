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
                                 "t frobnicate 0/0/0\n");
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
    // One face has texture coordinates, the other none: no channel, a warning.
    EXPECT_TRUE(m.fvarChannels.empty());
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find(":16: tag 't frobnicate' is not supported and was ignored"),
              std::string::npos)
        << warnings[0];
    EXPECT_NE(warnings[1].find("1 faces have texture coordinates and 1 have none"),
              std::string::npos)
        << warnings[1];
}

// The tags of OpenSubdiv's regression shapes, as its shape utilities
// (regression/common/far_utils.h) turn them into Sdc::Options and Far tags.
TEST(ObjReader, ReadsOpenSubdivsOptionTagsAndHoles) {
    using Opt = OpenSubdiv::Sdc::Options;
    std::string quad =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
        "f 1 2 3 4\nf 2 5 6 3\n";
    ControlMesh m = ReadObjFromString(quad +
                                      "t creasemethod 0/0/1 chaikin\n"
                                      "t smoothtriangles 0/0/1 smooth\n"
                                      "t facevaryinginterpolateboundary 1/0/0 3\n"
                                      "t facevaryingpropagatecorners 1/0/0 1\n"
                                      "t hole 1/0/0 1\n"
                                      "t interpolateboundary 1/0/0 0\n");
    EXPECT_EQ(m.sdcOptions.GetCreasingMethod(), Opt::CREASE_CHAIKIN);
    EXPECT_EQ(m.sdcOptions.GetTriangleSubdivision(), Opt::TRI_SUB_SMOOTH);
    EXPECT_EQ(m.sdcOptions.GetFVarLinearInterpolation(), Opt::FVAR_LINEAR_CORNERS_PLUS2);
    EXPECT_EQ(m.sdcOptions.GetVtxBoundaryInterpolation(), Opt::VTX_BOUNDARY_NONE);
    EXPECT_EQ(m.holeFaces, (std::vector<int>{1}));
    ControlMesh d = ReadObjFromString(quad +
                                      "t creasemethod 0/0/1 normal\n"
                                      "t smoothtriangles 0/0/1 catmark\n");
    EXPECT_EQ(d.sdcOptions.GetCreasingMethod(), Opt::CREASE_UNIFORM);
    EXPECT_EQ(d.sdcOptions.GetTriangleSubdivision(), Opt::TRI_SUB_CATMARK);
    EXPECT_EQ(d.sdcOptions.GetFVarLinearInterpolation(), Opt().GetFVarLinearInterpolation());
    EXPECT_TRUE(d.holeFaces.empty());
}

TEST(ObjReader, WarnsAboutHierarchicalEdits) {
    std::vector<std::string> warnings;
    ControlMesh m = ReadObj(test::ShapePath("catmark_square_hedit2.obj"), &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find(":46: tag 't vertexedit' is a hierarchical edit, which OpenSubdiv "
                               "Far does not implement; ignored"),
              std::string::npos)
        << warnings[0];
    EXPECT_NE(warnings[1].find(":47: tag 't edgeedit' is a hierarchical edit"), std::string::npos)
        << warnings[1];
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
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt hole 1/0/0 1\n", ":5: hole face 1 out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt creasemethod 0/0/1 sharp\n",
         ":5: 't creasemethod' takes one string: normal or chaikin"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt smoothtriangles 1/0/0 1\n",
         ":5: 't smoothtriangles' takes one string: catmark or smooth"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt facevaryinginterpolateboundary 1/0/0 6\n",
         ":5: 't facevaryinginterpolateboundary' takes one integer from 0 to 5"},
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

// Whatever Far accepts is valid input: an edge in three faces (catmark_fan),
// a face that repeats a vertex, two parts touching at a vertex.
TEST(ObjReader, AcceptsNonManifoldInputAsFarDoes) {
    ControlMesh fan = ReadObj(test::ShapePath("catmark_fan.obj"));
    EXPECT_EQ(fan.GetNumFaces(), 13);
    ControlMesh rep = ReadObjFromString("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2 3\n");
    EXPECT_EQ(rep.faceVertices, (std::vector<int>{0, 1, 1, 2}));
    ControlMesh bowtie =
        ReadObjFromString("v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
    EXPECT_EQ(bowtie.GetNumFaces(), 2);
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
