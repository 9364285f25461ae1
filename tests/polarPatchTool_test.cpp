//
// Tests of polar_refine's patch options: --tessellate N (the welded limit
// tessellation, as the library's TessellateSurfaces) and --limit-positions
// --limit-from patches (equal to the limit stencils), and their failures
// (exit 2, one line, no file).
//
#include "far_polar/polarLimit.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/surfaceTessellation.h"

#include "testUtils.h"
#include "toolRun.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

using namespace far_polar;

namespace {

using test::Exists;
using test::RunTool;
using test::ToolRun;

// The vn lines of an OBJ file, 3 doubles each.
std::vector<double> ReadNormals(std::string const& path) {
    std::ifstream f(path);
    std::string line;
    std::vector<double> n;
    while (std::getline(f, line))
        if (line.rfind("vn ", 0) == 0) {
            std::istringstream is(line.substr(3));
            double x, y, z;
            is >> x >> y >> z;
            n.insert(n.end(), {x, y, z});
        }
    return n;
}

}  // namespace

TEST(PolarPatchTool, TessellateWritesTheWeldedLimitTessellation) {
    std::string in = test::DataPath("globe.obj");
    std::string out = testing::TempDir() + "/globe_tess.obj";
    std::remove(out.c_str());
    ToolRun r = RunTool(in + " --tessellate 6 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    ControlMesh written = ReadObj(out);  // validates: manifold, consistently oriented
    ControlMesh m = ReadObj(in);
    PolarRefiner ref(m);
    SurfaceTessellationOptions so;
    so.rate = 6;
    SurfaceTessellation t = TessellateSurfaces(ref, m.positions, so);
    EXPECT_EQ(written.positions, t.positions);  // %.17g: exact
    EXPECT_EQ(written.faceVertices, t.faceVertices);
    EXPECT_EQ(written.faceSizes, std::vector<int>(t.faceSizes.size(), 4));
    EXPECT_EQ(ReadNormals(out), t.normals);
    // The former TessellateLimit's sample counts for the same N.
    auto T = PolarPatchTableFactory::Create(ref);
    LimitTessellation former = TessellateLimit(ref, *T, T->ComputePoints(m.positions), 6);
    EXPECT_EQ(written.positions.size(), former.positions.size());
    EXPECT_EQ(written.faceVertices.size(), former.quads.size());
    // Watertight: every edge in two faces.
    std::map<std::pair<int, int>, int> edges;
    for (size_t q = 0; q < written.faceVertices.size(); q += 4)
        for (int k = 0; k < 4; ++k) {
            int a = written.faceVertices[q + k], b = written.faceVertices[q + (k + 1) % 4];
            edges[{std::min(a, b), std::max(a, b)}] += 1;
        }
    int boundary = 0;
    for (auto const& e : edges)
        boundary += e.second != 2;
    EXPECT_EQ(boundary, 0);
    // The limit surface of a near-sphere: every sample close to radius 1.
    for (int v = 0; v < written.numVertices; ++v) {
        double const* p = &written.positions[3 * v];
        EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 0.05);
    }
}

// The bishop's pole 838 has an irregular 2-link (vertex 111 has valence 5):
// its 1-2 quads are Far's patches over the C^2PS level-1 points, and the
// tessellation is watertight: every edge in two quads but the 4 segments of
// each of the control mesh's 24 open base edges, and the control mesh's Euler
// characteristic (917 - 1882 + 968 = 3).
TEST(PolarPatchTool, TessellateOfTheBishopIsWatertight) {
    std::string in = test::DataPath("catmark_bishop.obj");
    std::string out = testing::TempDir() + "/bishop_tess.obj";
    std::remove(out.c_str());
    ToolRun r = RunTool(in + " --tessellate 4 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    ControlMesh written = ReadObj(out);
    ControlMesh m = ReadObj(in);
    PolarRefiner ref(m);
    SurfaceTessellationOptions so;
    so.rate = 4;
    SurfaceTessellation t = TessellateSurfaces(ref, m.positions, so);
    EXPECT_EQ(written.positions, t.positions);
    EXPECT_EQ(written.faceVertices, t.faceVertices);
    std::map<std::pair<int, int>, int> edges;
    for (size_t q = 0; q < written.faceVertices.size(); q += 4)
        for (int k = 0; k < 4; ++k) {
            int a = written.faceVertices[q + k], b = written.faceVertices[q + (k + 1) % 4];
            edges[{std::min(a, b), std::max(a, b)}] += 1;
        }
    int open = 0;
    for (auto const& e : edges)
        open += e.second != 2;
    int V = written.numVertices, F = (int)written.faceVertices.size() / 4, E = (int)edges.size();
    std::printf(
        "bishop --tessellate 4: %d vertices, %d quads, %d edges not in two quads, Euler "
        "characteristic %d\n",
        V, F, open, V - E + F);
    std::map<std::pair<int, int>, int> control;
    size_t o = 0;
    for (int s : m.faceSizes) {
        for (int k = 0; k < s; ++k) {
            int a = m.faceVertices[o + k], b = m.faceVertices[o + (k + 1) % s];
            control[{std::min(a, b), std::max(a, b)}] += 1;
        }
        o += s;
    }
    int controlOpen = 0;
    for (auto const& e : control)
        controlOpen += e.second == 1;
    for (auto const& e : edges)
        EXPECT_LE(e.second, 2) << "non-manifold edge";
    EXPECT_EQ(controlOpen, 24);
    EXPECT_EQ(open, 4 * controlOpen);
    EXPECT_EQ(V - E + F, m.numVertices - (int)control.size() + (int)m.faceSizes.size());
}

TEST(PolarPatchTool, LimitFromPatchesEqualsLimitFromStencils) {
    std::string in = test::DataPath("cap_valence20.obj");
    std::string a = testing::TempDir() + "/cap_patches.obj", b = testing::TempDir() + "/cap_st.obj";
    ToolRun r1 = RunTool(in + " --level 3 --out " + a + " --limit-positions --limit-from patches");
    ToolRun r2 = RunTool(in + " --level 3 --out " + b + " --limit-positions");
    ASSERT_EQ(r1.status, 0) << r1.err;
    ASSERT_EQ(r2.status, 0) << r2.err;
    ControlMesh pa = ReadObj(a), pb = ReadObj(b);
    ASSERT_EQ(pa.positions.size(), pb.positions.size());
    EXPECT_EQ(pa.faceVertices, pb.faceVertices);
    double worst = 0.0, worstN = 0.0;
    for (size_t i = 0; i < pa.positions.size(); ++i)
        worst = std::max(worst, std::fabs(pa.positions[i] - pb.positions[i]));
    std::vector<double> na = ReadNormals(a), nb = ReadNormals(b);
    ASSERT_EQ(na.size(), nb.size());
    // Catmull-Clark limit normals near the boundary come from Far's tangent
    // masks; both paths are exact there too.
    for (size_t i = 0; i < na.size(); ++i)
        worstN = std::max(worstN, std::fabs(na[i] - nb[i]));
    std::printf("level 3 of cap_valence20: patches vs stencils: position %.1e, normal %.1e\n",
                worst, worstN);
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worstN, 1e-7);
}

TEST(PolarPatchTool, BadPatchOptionsFailWithExit2AndNoOutput) {
    std::string out = testing::TempDir() + "/patch_should_not_exist.obj";
    std::remove(out.c_str());
    std::string globe = test::DataPath("globe.obj");
    struct Case {
        std::string args, expect;
    };
    std::vector<Case> cases = {
        {globe + " --tessellate 4", "--tessellate needs --out OUT.obj"},
        {globe + " --tessellate 0 --out " + out, "--tessellate must be in 1..1024"},
        {globe + " --tessellate 4 --limit-positions --out " + out, "exclude each other"},
        {globe + " --level 2 --limit-from patches --out " + out,
         "--limit-from needs --limit-positions"},
        {globe + " --level 2 --limit-positions --limit-from nurbs --out " + out,
         "unknown --limit-from 'nurbs'"},
    };
    for (Case const& c : cases)
        test::ExpectRefused(c.args, c.expect, out);
}
