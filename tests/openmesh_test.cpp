//
// far_polar tests -- the OpenMesh way in (far_polar/openmesh.h, target
// far_polar::openmesh) and ReadMeshFile()'s OFF/PLY/STL/OM readers.
//
#include "far_polar/openmesh.h"
#include "far_polar/meshFile.h"
#include "far_polar/objIO.h"
#include "testUtils.h"
#include "toolRun.h"

#include <gtest/gtest.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace far_polar {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    using TexCoord2D = OpenMesh::Vec2d;
    VertexAttributes(OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status);
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

std::string TempPath(std::string const& name) {
    return ::testing::TempDir() + "/openmesh_test_" + std::to_string(getpid()) + "_" + name;
}

void WriteText(std::string const& path, std::string const& text) {
    std::ofstream(path, std::ios::binary) << text;
}

double MaxAbs(std::vector<double> const& v) {
    double m = 0.0;
    for (double x : v)
        m = std::max(m, std::fabs(x));
    return m;
}

double MaxDiff(std::vector<double> const& a, std::vector<double> const& b) {
    EXPECT_EQ(a.size(), b.size());
    double m = 0.0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        m = std::max(m, std::fabs(a[i] - b[i]));
    return m;
}

using Crease = std::tuple<int, int, float>;
std::set<Crease> Creases(ControlMesh const& m) {
    std::set<Crease> s;
    for (size_t i = 0; i < m.creaseSharpness.size(); ++i) {
        int a = m.creaseVertexPairs[2 * i], b = m.creaseVertexPairs[2 * i + 1];
        s.insert(Crease(std::min(a, b), std::max(a, b), m.creaseSharpness[i]));
    }
    return s;
}

std::set<std::pair<int, float>> Corners(ControlMesh const& m) {
    std::set<std::pair<int, float>> s;
    for (size_t i = 0; i < m.cornerSharpness.size(); ++i)
        s.insert({m.cornerVertices[i], m.cornerSharpness[i]});
    return s;
}

// The UVs of every face corner (value indices may be numbered differently).
std::vector<double> CornerUVs(ControlMesh const& m) {
    std::vector<double> uv;
    FVarChannel const& ch = m.fvarChannels.at(0);
    for (int i : ch.valueIndices)
        uv.insert(uv.end(), {ch.values[ch.width * i], ch.values[ch.width * i + 1]});
    return uv;
}

// Same vertices, faces in the same corner order, same positions (to \p tol).
void ExpectSameMesh(ControlMesh const& a, ControlMesh const& b, double tol) {
    EXPECT_EQ(a.numVertices, b.numVertices);
    EXPECT_EQ(a.faceSizes, b.faceSizes);
    EXPECT_EQ(a.faceVertices, b.faceVertices);
    EXPECT_LE(MaxDiff(a.positions, b.positions), tol * MaxAbs(a.positions));
}

TEST(OpenMeshConversion, RoundTripKeepsFacesCornerOrderCreasesCornersAndHoles) {
    for (char const* shape :
         {"catmark_cube_creases1.obj", "catmark_cube_corner3.obj", "catmark_hole_test1.obj"}) {
        SCOPED_TRACE(shape);
        ControlMesh in = test::LoadShape(shape);
        PolyMesh om;
        ToOpenMesh(in, om);
        EXPECT_EQ((size_t)in.numVertices, om.n_vertices());
        EXPECT_EQ((size_t)in.GetNumFaces(), om.n_faces());
        ControlMesh back = FromOpenMesh(om, shape);
        ExpectSameMesh(in, back, 0.0);
        EXPECT_EQ(Creases(in), Creases(back));
        EXPECT_EQ(Corners(in), Corners(back));
        EXPECT_EQ(in.holeFaces, back.holeFaces);
    }
}

TEST(OpenMeshConversion, InfinitelySharpFeatureFlagsAreCreasesAndCorners) {
    ControlMesh in = test::LoadShape("catmark_cube.obj");
    PolyMesh om;
    ToOpenMesh(in, om);
    auto h = om.find_halfedge(om.vertex_handle(0), om.vertex_handle(1));
    ASSERT_TRUE(h.is_valid());
    om.status(om.edge_handle(h)).set_feature(true);
    om.status(om.vertex_handle(5)).set_feature(true);
    ControlMesh back = FromOpenMesh(om);
    float const inf = OpenSubdiv::Sdc::Crease::SHARPNESS_INFINITE;
    EXPECT_EQ(std::set<Crease>({Crease(0, 1, inf)}), Creases(back));
    EXPECT_EQ((std::set<std::pair<int, float>>{{5, inf}}), Corners(back));
}

TEST(OpenMeshConversion, UVSeamsRoundTripThroughHalfedgeTexCoords) {
    ControlMesh in = ReadObj(test::DataPath("globe_uv.obj"));
    ASSERT_EQ(1u, in.fvarChannels.size());
    PolyMesh om;
    ToOpenMesh(in, om);
    EXPECT_TRUE(om.has_halfedge_texcoords2D());
    EXPECT_FALSE(om.has_vertex_texcoords2D());  // the globe's UVs have seams
    ControlMesh back = FromOpenMesh(om);
    ASSERT_EQ(1u, back.fvarChannels.size());
    EXPECT_EQ(in.fvarChannels[0].numValues, back.fvarChannels[0].numValues);
    EXPECT_EQ(CornerUVs(in), CornerUVs(back));
}

TEST(OpenMeshConversion, TriMeshStoresQuadsAsFans) {
    ControlMesh in = test::LoadShape("catmark_cube.obj");
    TriMesh om;
    ToOpenMesh(in, om);
    EXPECT_EQ(12u, om.n_faces());
    ControlMesh back = FromOpenMesh(om);
    ASSERT_EQ(12, back.GetNumFaces());
    for (int f = 0; f < 6; ++f)  // quad (a b c d) -> (a b c), (a c d)
        for (int k : {0, 1, 2}) {
            int const fan[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (int t : {0, 1})
                EXPECT_EQ(in.faceVertices[4 * f + fan[t][k]], back.faceVertices[6 * f + 3 * t + k]);
        }
}

TEST(OpenMeshConversion, NonManifoldMeshIsAnErrorNamingTheMesh) {
    ControlMesh fin;  // three triangles on the edge 0-1
    fin.name = "three_fins";
    fin.numVertices = 5;
    fin.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
    fin.faceSizes = {3, 3, 3};
    fin.faceVertices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    PolyMesh om;
    try {
        ToOpenMesh(fin, om);
        FAIL() << "no error";
    } catch (Error const& e) {
        EXPECT_EQ("three_fins", e.GetPath());
        EXPECT_NE(std::string::npos, std::string(e.what()).find("manifold")) << e.what();
    }
}

// The subdivider's result against PolarRefiner + RefinePositions on the
// ControlMesh of the same OpenMesh mesh.
void ExpectSubdividerMatchesRefiner(ControlMesh const& in, int level, int poles) {
    PolyMesh om;
    ToOpenMesh(in, om);
    ControlMesh control = FromOpenMesh(om);
    PolarSubdividerT<PolyMesh> subdivide;
    ASSERT_TRUE(subdivide.attach(om));
    ASSERT_TRUE(subdivide((size_t)level));
    subdivide.detach();
    EXPECT_EQ(poles, subdivide.GetNumPoles());

    PolarRefiner refiner(control);
    refiner.RefineUniform(level);
    ControlMesh expected;
    expected.positions = RefinePositions(refiner, control.positions, level);
    expected.numVertices = (int)expected.positions.size() / 3;
    GetVisibleFaces(refiner.GetLevelData(level), expected.faceSizes, expected.faceVertices);
    ExpectSameMesh(expected, FromOpenMesh(om), 0.0);
}

TEST(PolarSubdivider, EqualsRefinePositionsOnTheSameMesh) {
    ExpectSubdividerMatchesRefiner(ReadObj(test::DataPath("globe.obj")), 3, 2);
    ExpectSubdividerMatchesRefiner(ReadObj(test::DataPath("catmark_bishop.obj")), 2, 3);
}

TEST(PolarSubdivider, CarriesUVsAsRefineFaceVarying) {
    ControlMesh in = ReadObj(test::DataPath("globe_uv.obj"));
    PolyMesh om;
    ToOpenMesh(in, om);
    PolarSubdividerT<PolyMesh>()(om, 2);
    PolarRefiner refiner(in);
    refiner.RefineUniform(2);
    std::vector<double> values = RefineFaceVarying(refiner, 0, 2);
    std::vector<int> indices, sizes, vertices;
    GetVisibleFaces(refiner.GetLevelData(2), sizes, vertices);
    GetVisibleFaceValues(refiner.GetLevelData(2), 0, indices);
    std::vector<double> expected;
    for (int i : indices)
        expected.insert(expected.end(), {values[2 * i], values[2 * i + 1]});
    EXPECT_EQ(expected, CornerUVs(FromOpenMesh(om)));
}

// Nearest point of \p points to \p p (small meshes only).
double Nearest(std::vector<double> const& points, double const* p) {
    double best = 1e300;
    for (size_t i = 0; i < points.size(); i += 3)
        best = std::min(best,
                        std::hypot(points[i] - p[0], points[i + 1] - p[1], points[i + 2] - p[2]));
    return best;
}

TEST(PolarSubdivider, EqualsOpenMeshCatmullClarkOnAClosedMeshWithoutPoles) {
    ControlMesh in = test::LoadShape("catmark_cube.obj");
    PolyMesh ours, theirs;
    ToOpenMesh(in, ours);
    ToOpenMesh(in, theirs);
    PolarSubdividerT<PolyMesh>()(ours, 2);
    OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh>()(theirs, 2);
    ASSERT_EQ(theirs.n_vertices(), ours.n_vertices());
    ASSERT_EQ(theirs.n_faces(), ours.n_faces());
    std::vector<double> a = FromOpenMesh(ours).positions, b = FromOpenMesh(theirs).positions;
    double worst = 0.0;
    for (size_t i = 0; i < b.size(); i += 3)
        worst = std::max(worst, Nearest(a, &b[i]));
    EXPECT_LT(worst, 1e-12);
}

TEST(PolarSubdivider, TopologyOnlyIsRefused) {
    ControlMesh in = test::LoadShape("catmark_cube.obj");
    PolyMesh om;
    ToOpenMesh(in, om);
    PolarSubdividerT<PolyMesh> subdivide(om);
    EXPECT_FALSE(subdivide(1, false));
    EXPECT_EQ(8u, om.n_vertices());
}

// \p in written by OpenMesh::IO as EXT, read back by ReadMeshFile().
ControlMesh ThroughFile(ControlMesh const& in, std::string const& ext,
                        OpenMesh::IO::Options opt = OpenMesh::IO::Options::Default) {
    PolyMesh om;
    ToOpenMesh(in, om);
    std::string const path = TempPath("mesh." + ext);
    EXPECT_TRUE(OpenMesh::IO::write_mesh(om, path, opt, 17)) << path;
    ControlMesh back = ReadMeshFile(path);
    EXPECT_EQ(path, back.name);
    std::remove(path.c_str());
    return back;
}

// \p in with coordinates and UVs rounded to float: OpenMesh 9's OFF, PLY and
// STL readers read single precision, so such a mesh goes through them unchanged.
ControlMesh RoundedToFloat(ControlMesh in) {
    for (double& x : in.positions)
        x = (float)x;
    for (FVarChannel& ch : in.fvarChannels)
        for (double& x : ch.values)
            x = (float)x;
    return in;
}

// \p in as an OBJ file read by ReadMeshFile() (the OBJ path).
ControlMesh ThroughObj(ControlMesh const& in) {
    std::string const path = TempPath("mesh.obj");
    WriteObj(path, in.positions, in.faceSizes, in.faceVertices, nullptr, std::string(),
             in.fvarChannels.empty() ? nullptr : &in.fvarChannels[0]);
    ControlMesh back = ReadMeshFile(path);
    std::remove(path.c_str());
    return back;
}

TEST(ReadMeshFile, OffPlyAndOmEqualTheObjPath) {
    ControlMesh const globe = RoundedToFloat(ReadObj(test::DataPath("globe.obj")));
    ControlMesh const obj = ThroughObj(globe);
    ExpectSameMesh(globe, obj, 0.0);
    PolarRefiner objRefiner(obj);
    objRefiner.RefineUniform(2);
    std::vector<double> objLevel2 = RefinePositions(objRefiner, obj.positions, 2);
    for (char const* ext : {"off", "ply", "om"}) {
        SCOPED_TRACE(ext);
        ControlMesh back = ThroughFile(globe, ext);
        ExpectSameMesh(obj, back, 0.0);
        EXPECT_TRUE(back.fvarChannels.empty());
        PolarRefiner r(back);
        r.RefineUniform(2);
        EXPECT_EQ(2, r.GetNumPoles());
        EXPECT_EQ(objLevel2, RefinePositions(r, back.positions, 2));
    }
}

TEST(ReadMeshFile, OffAndPlyReadSinglePrecisionOmDouble) {
    ControlMesh const globe = ReadObj(test::DataPath("globe.obj"));
    ExpectSameMesh(globe, ThroughFile(globe, "om"), 0.0);
    for (char const* ext : {"off", "ply"}) {
        SCOPED_TRACE(ext);
        ControlMesh back = ThroughFile(globe, ext);
        ExpectSameMesh(globe, back, 6e-8);  // half a float ulp, relative
        EXPECT_GT(MaxDiff(globe.positions, back.positions), 0.0) << "globe.obj has double digits";
    }
}

TEST(ReadMeshFile, VertexUVsThroughOffAndPly) {
    ControlMesh const dome = RoundedToFloat(ReadObj(test::DataPath("dome_uv.obj")));
    PolyMesh om;
    ToOpenMesh(dome, om);
    ASSERT_TRUE(om.has_vertex_texcoords2D()) << "dome_uv.obj has one UV per vertex";
    for (char const* ext : {"off", "ply"}) {
        SCOPED_TRACE(ext);
        ControlMesh back = ThroughFile(dome, ext, OpenMesh::IO::Options::VertexTexCoord);
        ExpectSameMesh(dome, back, 0.0);
        ASSERT_EQ(1u, back.fvarChannels.size());
        EXPECT_EQ(CornerUVs(dome), CornerUVs(back));
    }
}

TEST(ReadMeshFile, OmKeepsCreasesAndUVSeams) {
    ControlMesh creased = test::LoadShape("catmark_cube_creases1.obj");
    ControlMesh back = ThroughFile(creased, "om");
    EXPECT_EQ(Creases(creased), Creases(back));
    EXPECT_TRUE(back.fvarChannels.empty());
    ControlMesh uv = ReadObj(test::DataPath("globe_uv.obj"));
    ControlMesh uvBack = ThroughFile(uv, "om", OpenMesh::IO::Options::FaceTexCoord);
    ASSERT_EQ(1u, uvBack.fvarChannels.size());
    EXPECT_EQ(uv.fvarChannels[0].numValues, uvBack.fvarChannels[0].numValues);
    EXPECT_EQ(CornerUVs(uv), CornerUVs(uvBack));
}

TEST(ReadMeshFile, StlMergesEqualCornersIntoTheTriangleMesh) {
    ControlMesh obj = ReadObj(test::DataPath("globe.obj"));
    TriMesh tri;
    ToOpenMesh(obj, tri);
    ControlMesh triangles = FromOpenMesh(tri);
    std::string const path = TempPath("mesh.stl");
    ASSERT_TRUE(OpenMesh::IO::write_mesh(tri, path, OpenMesh::IO::Options::Default, 17));
    ControlMesh back = ReadMeshFile(path);
    std::remove(path.c_str());
    EXPECT_EQ(triangles.numVertices, back.numVertices);
    ASSERT_EQ(triangles.faceVertices.size(), back.faceVertices.size());
    double worst = 0.0;  // the same triangles, corner by corner (STL numbers vertices anew)
    for (size_t c = 0; c < back.faceVertices.size(); ++c)
        for (int k = 0; k < 3; ++k)
            worst =
                std::max(worst, std::fabs(triangles.positions[3 * triangles.faceVertices[c] + k] -
                                          back.positions[3 * back.faceVertices[c] + k]));
    EXPECT_LE(worst, 1e-6 * MaxAbs(obj.positions));  // STL stores floats
}

void ExpectErrorNamingFile(std::string const& path, std::string const& needle) {
    try {
        ReadMeshFile(path);
        ADD_FAILURE() << path << ": no error";
    } catch (Error const& e) {
        EXPECT_EQ(path, e.GetPath()) << e.what();
        EXPECT_EQ(0u, std::string(e.what()).find(path + ": ")) << e.what();
        EXPECT_NE(std::string::npos, std::string(e.what()).find(needle)) << e.what();
    }
}

TEST(ReadMeshFile, BadFilesAreErrorsNamingTheFile) {
    ExpectErrorNamingFile(TempPath("missing.ply"), "cannot open");
    // Other extensions are OBJ text, as polar_refine always read them.
    std::string const xyz = TempPath("mesh.xyz");
    WriteText(xyz, "v 0 0 0\nv 1 0 0\nbogus\n");
    try {
        ReadMeshFile(xyz);
        ADD_FAILURE() << xyz << ": no error";
    } catch (Error const& e) {
        EXPECT_EQ(xyz, e.GetPath()) << e.what();
        EXPECT_EQ(3, e.GetLine()) << e.what();
    }
    std::string const truncated = TempPath("truncated.off");
    WriteText(truncated, "OFF\n4 2 0\n0 0 0\n1 0 0\n");
    ExpectErrorNamingFile(truncated, "dropped a face");
    std::string const empty = TempPath("empty.off");
    WriteText(empty, "");
    ExpectErrorNamingFile(empty, "cannot read");
    std::string const garbage = TempPath("garbage.ply");
    WriteText(garbage, "this is not a ply file\n");
    ExpectErrorNamingFile(garbage, "cannot read");
    std::string const fins = TempPath("fins.off");  // three triangles on the edge 0-1
    WriteText(fins, "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
    ExpectErrorNamingFile(fins, "non-manifold");
    std::string const repeated = TempPath("repeated.off");
    WriteText(repeated, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 1 3\n");
    ExpectErrorNamingFile(repeated, "dropped a face");
    for (std::string const& p : {truncated, empty, garbage, fins, repeated})
        std::remove(p.c_str());
}

TEST(PolarRefineTool, ReadsOffAsItReadsObj) {
    ControlMesh const globe = RoundedToFloat(ReadObj(test::DataPath("globe.obj")));
    PolyMesh om;
    ToOpenMesh(globe, om);
    std::string const off = TempPath("globe.off"), obj = TempPath("globe.obj");
    std::string const a = TempPath("a.obj"), b = TempPath("b.obj");
    ASSERT_TRUE(OpenMesh::IO::write_mesh(om, off, OpenMesh::IO::Options::Default, 17));
    WriteObj(obj, globe.positions, globe.faceSizes, globe.faceVertices);
    test::ToolRun ra = test::RunTool(off + " --level 2 --out " + a);
    ASSERT_EQ(0, ra.status) << ra.err;
    test::ToolRun rb = test::RunTool(obj + " --level 2 --out " + b);
    ASSERT_EQ(0, rb.status) << rb.err;
    ExpectSameMesh(ReadObj(b), ReadObj(a), 0.0);
    test::ToolRun bad = test::RunTool(TempPath("missing.stl") + " --level 1");
    EXPECT_EQ(2, bad.status);
    EXPECT_NE(std::string::npos, bad.err.find(TempPath("missing.stl"))) << bad.err;
    for (std::string const& p : {off, obj, a, b})
        std::remove(p.c_str());
}

}  // namespace
}  // namespace far_polar
