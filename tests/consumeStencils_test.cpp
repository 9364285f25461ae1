//
// far_polar tests -- polar_refine --stencils / --limit-positions and the
// OpenSubdiv-only consumer examples/consume_stencils.
//
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace far_polar {
namespace {

using test::MaxAbsDiff;
using test::ShapePath;

std::string const kBin = std::string(FAR_POLAR_BINARY_DIR) + "/bin/";

std::string Tmp(std::string const& name) {
    return ::testing::TempDir() + "/consume_" + std::to_string(getpid()) + "_" + name;
}

int Shell(std::string const& cmd) {
    std::string err = Tmp("stderr.txt");
    int rc = std::system((cmd + " 2>'" + err + "'").c_str());
    std::remove(err.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

bool Exists(std::string const& path) {
    return access(path.c_str(), F_OK) == 0;
}

struct Obj {
    std::vector<double> v, vn;
    std::vector<std::vector<int>> f;
};
Obj ReadPlainObj(std::string const& path) {
    Obj o;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        double x, y, z;
        if (tag == "v" && ls >> x >> y >> z)
            o.v.insert(o.v.end(), {x, y, z});
        if (tag == "vn" && ls >> x >> y >> z)
            o.vn.insert(o.vn.end(), {x, y, z});
        if (tag == "f") {
            std::vector<int> face;
            for (std::string t; ls >> t;)
                face.push_back(std::stoi(t));  // "i" or "i//n"
            o.f.push_back(face);
        }
    }
    return o;
}

std::string Refine(std::string const& in, int level, std::string const& extra) {
    return kBin + "polar_refine '" + in + "' --level " + std::to_string(level) + " " + extra;
}

// consume_stencils on a polar_refine table reproduces polar_refine --out.
void ExpectConsumerMatches(std::string const& shape, int level, std::string const& flags,
                           double tol) {
    SCOPED_TRACE(shape + " level " + std::to_string(level) + " " + flags);
    std::string in = ShapePath(shape), ref = Tmp("ref.obj"), fps = Tmp("t.fps"),
                out = Tmp("out.obj");
    ASSERT_EQ(0, Shell(Refine(in, level, "--out '" + ref + "'")));
    ASSERT_EQ(0, Shell(Refine(in, level, "--stencils '" + fps + "' " + flags)));
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out + "'"));
    Obj a = ReadPlainObj(ref), b = ReadPlainObj(out);
    ASSERT_FALSE(a.v.empty());
    EXPECT_LT(MaxAbsDiff(a.v, b.v), tol);
    EXPECT_EQ(a.f, b.f);
    std::remove(ref.c_str());
    std::remove(fps.c_str());
    std::remove(out.c_str());
}

TEST(ConsumeStencils, ComposedFloatReproducesPolarRefine) {
    ExpectConsumerMatches("catmark_bishop.obj", 2, "", 1e-6);
}
TEST(ConsumeStencils, PerLevelFloatWithLimitReproducesPolarRefine) {
    ExpectConsumerMatches("catmark_bishop.obj", 2, "--per-level --limit", 1e-6);
}
TEST(ConsumeStencils, DoubleFilesReproducePolarRefine) {
    ExpectConsumerMatches("catmark_bishop.obj", 2, "--precision double", 1e-12);
    ExpectConsumerMatches("catmark_pawn.obj", 1, "--precision double --flatten", 1e-12);
    ExpectConsumerMatches("catmark_cube_creases1.obj", 2, "--per-level --precision double", 1e-12);
}

// A table is a linear map of the control points: feeding moved control points
// gives what polar_refine computes from the moved mesh.
TEST(ConsumeStencils, MovedControlPointsMatchRerun) {
    std::string in = ShapePath("catmark_bishop.obj"), moved = Tmp("moved.obj");
    // Rewrite only the `v` lines, so that crease tags and faces stay as they are.
    ControlMesh mesh = ReadObj(in);
    {
        std::ifstream src(in);
        std::ofstream dst(moved);
        for (std::string line; std::getline(src, line);) {
            std::istringstream ls(line);
            std::string tag;
            double x, y, z;
            if (ls >> tag && tag == "v" && ls >> x >> y >> z) {
                char buf[128];
                std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g", x + 0.2 * std::sin(3 * z),
                              y * (1.0 + 0.3 * z), z + 0.1 * x * y);
                line = buf;
            }
            dst << line << "\n";
        }
    }
    ASSERT_EQ(ReadObj(moved).creaseVertexPairs, mesh.creaseVertexPairs);
    PolarRefiner r(mesh);
    r.RefineUniform(2);
    std::vector<double> orig = RefinePositions(r, mesh.positions, 2);
    for (std::string flags : {"", "--precision double"}) {
        std::string fps = Tmp("t.fps"), ref = Tmp("ref.obj"), out = Tmp("out.obj");
        ASSERT_EQ(0, Shell(Refine(in, 2, "--stencils '" + fps + "' " + flags)));  // original mesh
        ASSERT_EQ(0, Shell(Refine(moved, 2, "--out '" + ref + "'")));
        ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + moved + "' '" + out + "'"));
        Obj a = ReadPlainObj(ref), b = ReadPlainObj(out);
        EXPECT_LT(MaxAbsDiff(a.v, b.v), flags.empty() ? 1e-6 : 1e-12) << flags;
        // ...and the result did move.
        EXPECT_GT(MaxAbsDiff(orig, b.v), 1e-2);
        std::remove(fps.c_str());
        std::remove(ref.c_str());
        std::remove(out.c_str());
    }
    std::remove(moved.c_str());
}

TEST(ConsumeStencils, BadInputExitsTwoWithoutOutput) {
    std::string in = ShapePath("catmark_bishop.obj"), fps = Tmp("t.fps"), out = Tmp("out.obj");
    ASSERT_EQ(0, Shell(Refine(in, 1, "--stencils '" + fps + "'")));
    std::string cut = Tmp("cut.fps");
    ASSERT_EQ(0, Shell("head -c 5000 '" + fps + "' > '" + cut + "'"));
    EXPECT_EQ(2, Shell(kBin + "consume_stencils '" + cut + "' '" + in + "' '" + out + "'"));
    EXPECT_FALSE(Exists(out));
    // Wrong control mesh: the point count does not match.
    EXPECT_EQ(2, Shell(kBin + "consume_stencils '" + fps + "' '" + ShapePath("catmark_pawn.obj") +
                       "' '" + out + "'"));
    EXPECT_FALSE(Exists(out));
    std::remove(fps.c_str());
    std::remove(cut.c_str());
}

TEST(PolarRefineStencils, ErrorsExitTwoAndLeaveNoFile) {
    std::string in = ShapePath("catmark_bishop.obj"), fps = Tmp("e.fps"), out = Tmp("e.obj");
    EXPECT_EQ(2, Shell(Refine(in, 1, "--limit")));            // --limit needs --stencils
    EXPECT_EQ(2, Shell(Refine(in, 1, "--limit-positions")));  // needs --out
    EXPECT_EQ(2, Shell(Refine(in, 1, "--stencils '" + fps + "' --per-level --flatten")));
    EXPECT_EQ(2, Shell(Refine(in, 1, "--stencils '" + fps + "' --precision half")));
    EXPECT_FALSE(Exists(fps));
    // Refinement refused by the memory limit: neither output appears.
    EXPECT_EQ(2,
              Shell(Refine(in, 8, "--max-memory 1 --stencils '" + fps + "' --out '" + out + "'")));
    EXPECT_FALSE(Exists(fps));
    EXPECT_FALSE(Exists(out));
    // Stencils into a missing directory: the OBJ is not written either.
    std::string badDir = Tmp("missing") + "/t.fps";
    EXPECT_EQ(2, Shell(Refine(in, 1, "--stencils '" + badDir + "' --out '" + out + "'")));
    EXPECT_FALSE(Exists(out));
}

// --limit-positions: the level-L vertices on the limit surface, with normals,
// as EvaluateLimits computes them in this process.
TEST(PolarRefineStencils, LimitPositionsWithNormals) {
    std::string in = ShapePath("catmark_bishop.obj"), out = Tmp("lim.obj");
    ASSERT_EQ(0, Shell(Refine(in, 1, "--out '" + out + "' --limit-positions")));
    Obj o = ReadPlainObj(out);
    std::remove(out.c_str());
    ControlMesh mesh = ReadObj(in);
    PolarRefiner r(mesh);
    r.RefineUniform(1);
    VertexLimits lim = EvaluateLimits(CreateLimitRows(r, 1), RefineExtended(r, mesh.positions, 1));
    EXPECT_LT(MaxAbsDiff(o.v, lim.position), 1e-12);
    EXPECT_LT(MaxAbsDiff(o.vn, lim.normal), 1e-12);
    EXPECT_EQ(o.f.size(), r.GetLevel(1).faceSizes.size());
    // Limit positions differ from the refined ones, but not by much.
    double d = MaxAbsDiff(o.v, RefinePositions(r, mesh.positions, 1));
    EXPECT_GT(d, 1e-4);
    EXPECT_LT(d, 0.1);
    // Normals are unit (or zero where undefined) and mostly defined.
    int unit = 0;
    for (size_t i = 0; i < o.vn.size(); i += 3)
        unit += std::fabs(std::hypot(o.vn[i], o.vn[i + 1], o.vn[i + 2]) - 1.0) < 1e-9;
    EXPECT_GT(unit, (int)(0.99 * o.vn.size() / 3));
}

// The consumer must stay independent of far_polar.
TEST(ConsumeStencils, SourceIncludesNoFarPolarHeader) {
    std::ifstream src(std::string(FAR_POLAR_SOURCE_DIR) + "/examples/consume_stencils/main.cpp");
    ASSERT_TRUE(src.good());
    int includes = 0;
    for (std::string line; std::getline(src, line);) {
        if (line.rfind("#include", 0) != 0)
            continue;
        ++includes;
        EXPECT_EQ(line.find("far_polar"), std::string::npos) << line;
    }
    EXPECT_GT(includes, 0);
}

}  // namespace
}  // namespace far_polar
