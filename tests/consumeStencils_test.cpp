//
// far_polar tests -- polar_refine --stencils / --limit-positions and the
// OpenSubdiv-only consumer examples/consume_stencils.
//
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "stencilFileBytes.h"
#include "testUtils.h"
#include "uvMeshes.h"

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
    std::vector<double> v, vn, vt;
    std::vector<std::vector<int>> f;
    std::vector<std::vector<int>> ft;  // vt index of each face corner ("i/t", "i/t/n"), 0 if none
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
        if (tag == "vt" && ls >> x >> y)
            o.vt.insert(o.vt.end(), {x, y});
        if (tag == "f") {
            std::vector<int> face, tex;
            for (std::string t; ls >> t;) {
                face.push_back(std::stoi(t));  // "i", "i//n", "i/t" or "i/t/n"
                size_t slash = t.find('/');
                bool hasTex =
                    slash != std::string::npos && slash + 1 < t.size() && t[slash + 1] != '/';
                tex.push_back(hasTex ? std::stoi(t.substr(slash + 1)) : 0);
            }
            o.f.push_back(face);
            o.ft.push_back(tex);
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
    // The shapes' texture coordinates (channel 0) too.
    EXPECT_EQ(a.vt.empty(), b.vt.empty());
    EXPECT_LT(MaxAbsDiff(a.vt, b.vt), tol);
    EXPECT_EQ(a.ft, b.ft);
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

// Files whose CRC is right but whose meaning is not (the same edits
// stencilIO_test feeds far_polar's reader): the consumer exits 2, writes nothing.
TEST(ConsumeStencils, SealedFilesWithWrongMeaningExitTwoWithoutOutput) {
    std::string in = ShapePath("catmark_bishop.obj"), fps = Tmp("good.fps"), bad = Tmp("bad.fps"),
                out = Tmp("out.obj");
    ASSERT_EQ(0, Shell(Refine(in, 1, "--stencils '" + fps + "' --limit")));
    std::vector<unsigned char> good = test::Slurp(fps);
    ASSERT_EQ(test::Get32(good, test::kNumTablesAt), 2u);  // composed: Fourier + composed
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out + "'"));
    ASSERT_TRUE(Exists(out));
    std::remove(out.c_str());
    std::vector<test::BadStencilFile> files = test::SemanticCorruptions(good);
    ASSERT_EQ(files.size(), 13u);
    // The precision field is sealed too (version 2).
    std::vector<unsigned char> b = good;
    test::Put32(b, test::kPrecisionAt, 8);
    files.push_back({"precision changed, not resealed", "CRC", b});
    for (test::BadStencilFile const& f : files) {
        SCOPED_TRACE(f.name);
        test::Spit(bad, f.bytes);
        EXPECT_EQ(2, Shell(kBin + "consume_stencils '" + bad + "' '" + in + "' '" + out + "'"));
        EXPECT_FALSE(Exists(out));
        std::remove(out.c_str());
    }
    std::remove(fps.c_str());
    std::remove(bad.c_str());
}

// Version-1 files (CRC of bytes [28, end), no channels) are read as the
// document says: the bishop's version-3 file without its channel (its OBJ has
// vt) gives the same positions and faces, without vt.
TEST(ConsumeStencils, Version1FilesAreRead) {
    std::string in = ShapePath("catmark_bishop.obj"), fps = Tmp("v.fps"), out2 = Tmp("v2.obj"),
                out1 = Tmp("v1.obj");
    ASSERT_EQ(0, Shell(Refine(in, 1, "--stencils '" + fps + "'")));
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out2 + "'"));
    std::vector<unsigned char> b = test::Slurp(fps);
    ASSERT_EQ(test::Get32(b, test::kVersionAt), 3u);
    ASSERT_EQ(test::Get32(b, test::kNumFVarChannelsAt), 1u);  // the bishop's vt
    b = test::AsOldVersion(b, 1);
    test::Spit(fps, b);
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out1 + "'"));
    Obj a = ReadPlainObj(out2), c = ReadPlainObj(out1);
    ASSERT_FALSE(a.v.empty());
    EXPECT_EQ(a.v, c.v);
    EXPECT_EQ(a.f, c.f);
    EXPECT_FALSE(a.vt.empty());
    EXPECT_TRUE(c.vt.empty());
    // A version-2 file sealed the version-1 way is corrupt.
    test::Put32(b, test::kVersionAt, 2);
    test::ResealVersion1(b);
    test::Spit(fps, b);
    EXPECT_EQ(2,
              Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + Tmp("x.obj") + "'"));
    EXPECT_FALSE(Exists(Tmp("x.obj")));
    for (std::string const& p : {fps, out1, out2})
        std::remove(p.c_str());
}

// Version-2 files (version 3 without channels, field 68 reserved) are read.
TEST(ConsumeStencils, Version2FilesAreRead) {
    std::string in = ShapePath("catmark_bishop.obj"), fps = Tmp("v2.fps"), out3 = Tmp("v3.obj"),
                out2 = Tmp("v2.obj");
    ASSERT_EQ(0, Shell(Refine(in, 1, "--stencils '" + fps + "'")));
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out3 + "'"));
    std::vector<unsigned char> b = test::AsOldVersion(test::Slurp(fps), 2);
    test::Spit(fps, b);
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out2 + "'"));
    Obj a = ReadPlainObj(out3), c = ReadPlainObj(out2);
    ASSERT_FALSE(a.v.empty());
    EXPECT_EQ(a.v, c.v);
    EXPECT_EQ(a.f, c.f);
    EXPECT_TRUE(c.vt.empty());
    test::Put32(b, test::kReservedAt, 1);
    test::Reseal(b);
    test::Spit(fps, b);
    EXPECT_EQ(2,
              Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + Tmp("x.obj") + "'"));
    EXPECT_FALSE(Exists(Tmp("x.obj")));
    for (std::string const& p : {fps, out2, out3})
        std::remove(p.c_str());
}

// --- Texture coordinates (face-varying channel 0) --------------------------

// consume_stencils evaluates channel 0's chain with Osd / Far alone and its
// vt (and the f v/vt references) equal polar_refine --out's.
void ExpectConsumerUVsMatch(std::string const& in, int level, std::string const& flags,
                            double tol) {
    SCOPED_TRACE(in + " level " + std::to_string(level) + " " + flags);
    std::string ref = Tmp("uvref.obj"), fps = Tmp("uv.fps"), out = Tmp("uvout.obj");
    ASSERT_EQ(0, Shell(Refine(in, level, "--out '" + ref + "'")));
    ASSERT_EQ(0, Shell(Refine(in, level, "--stencils '" + fps + "' " + flags)));
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + in + "' '" + out + "'"));
    Obj a = ReadPlainObj(ref), b = ReadPlainObj(out);
    ASSERT_FALSE(a.vt.empty());
    ASSERT_EQ(a.vt.size(), b.vt.size());
    double d = MaxAbsDiff(a.vt, b.vt);
    EXPECT_LT(d, tol);
    std::printf("%s level %d %s: %zu vt, max |vt - polar_refine vt| = %.2e\n", in.c_str(), level,
                flags.c_str(), a.vt.size() / 2, d);
    EXPECT_LT(MaxAbsDiff(a.v, b.v), tol);
    EXPECT_EQ(a.f, b.f);
    EXPECT_EQ(a.ft, b.ft);
    for (std::vector<int> const& face : b.ft)
        for (int t : face)
            ASSERT_GT(t, 0);  // every corner has its texture coordinate
    std::remove(ref.c_str());
    std::remove(fps.c_str());
    std::remove(out.c_str());
}

// A dome whose UVs are its (x, y), corners-only (t facevaryinginterpolateboundary
// 1/0/0 1): the channel is continuous at the pole, so its chain holds its own
// Fourier table; a UV sphere with a seam through both poles and a u-seam;
// OpenSubdiv's catmark_fvar_bound1 (no pole).
std::vector<std::string> UvInputs() {
    std::string dome = Tmp("uvdome.obj"), sphere = Tmp("uvsphere.obj");
    test::WriteUvObj(dome, test::UvDome(6, 6), 1);
    test::WriteUvObj(sphere, test::UvSphere(8, 6), 1);
    return {dome, sphere, ShapePath("catmark_fvar_bound1.obj")};
}

TEST(ConsumeStencilsUVs, FloatFilesReproducePolarRefineVt) {
    std::vector<std::string> inputs = UvInputs();
    for (std::string const& in : inputs) {
        ExpectConsumerUVsMatch(in, 2, "", 1e-6);
        ExpectConsumerUVsMatch(in, 2, "--per-level --limit", 1e-6);
        ExpectConsumerUVsMatch(in, 2, "--flatten", 1e-6);
    }
    std::remove(inputs[0].c_str());
    std::remove(inputs[1].c_str());
}

TEST(ConsumeStencilsUVs, DoubleFilesReproducePolarRefineVt) {
    std::vector<std::string> inputs = UvInputs();
    for (std::string const& in : inputs) {
        ExpectConsumerUVsMatch(in, 3, "--precision double", 1e-12);
        ExpectConsumerUVsMatch(in, 2, "--precision double --per-level", 1e-12);
        ExpectConsumerUVsMatch(in, 2, "--precision double --flatten", 1e-12);
    }
    std::remove(inputs[0].c_str());
    std::remove(inputs[1].c_str());
}

// The polar_refine run is what the file's channel depends on: the dome's vt
// differ between corners-only (C^2PS rules on the channel at the pole) and
// Far's linear-all, and the consumer follows the file it is given.
TEST(ConsumeStencilsUVs, FollowsTheFileInterpolation) {
    std::string dome = Tmp("uvdome_modes.obj"), fps = Tmp("modes.fps"), out = Tmp("modes.obj"),
                ref = Tmp("modes_ref.obj");
    test::WriteUvObj(dome, test::UvDome(6, 6), 1);
    ASSERT_EQ(0, Shell(Refine(dome, 2, "--stencils '" + fps + "' --fvar-interpolation all")));
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + dome + "' '" + out + "'"));
    ASSERT_EQ(0, Shell(Refine(dome, 2, "--out '" + ref + "'")));  // the file's corners-only
    Obj all = ReadPlainObj(out), cornersOnly = ReadPlainObj(ref);
    ASSERT_EQ(all.vt.size(), cornersOnly.vt.size());
    EXPECT_GT(MaxAbsDiff(all.vt, cornersOnly.vt), 1e-3);
    ASSERT_EQ(0, Shell(Refine(dome, 2, "--out '" + ref + "' --fvar-interpolation all")));
    EXPECT_LT(MaxAbsDiff(all.vt, ReadPlainObj(ref).vt), 1e-6);
    for (std::string const& p : {dome, fps, out, ref})
        std::remove(p.c_str());
}

// Channel sections whose CRC is right but whose meaning is not (the edits
// stencilIO_test feeds far_polar's reader): the consumer exits 2, writes nothing.
TEST(ConsumeStencilsUVs, SealedChannelsWithWrongMeaningExitTwoWithoutOutput) {
    std::string dome = Tmp("uvdome_bad.obj"), fps = Tmp("uvgood.fps"), bad = Tmp("uvbad.fps"),
                out = Tmp("uvbad.obj");
    test::WriteUvObj(dome, test::UvDome(5, 4), 1);
    ASSERT_EQ(0, Shell(Refine(dome, 1, "--stencils '" + fps + "'")));
    std::vector<unsigned char> good = test::Slurp(fps);
    ASSERT_EQ(0, Shell(kBin + "consume_stencils '" + fps + "' '" + dome + "' '" + out + "'"));
    ASSERT_TRUE(Exists(out));
    std::remove(out.c_str());
    std::vector<test::BadStencilFile> files = test::ChannelCorruptions(good);
    ASSERT_EQ(files.size(), 10u);
    std::vector<unsigned char> b = good;
    test::Put32(b, test::kNumFVarChannelsAt, 2);
    test::Reseal(b);
    files.push_back({"a second channel that is not there", "", b});
    b = good;
    b.push_back(0);
    test::Put64(b, test::kFileSizeAt, b.size());
    test::Reseal(b);
    files.push_back({"a byte after the last channel", "", b});
    for (test::BadStencilFile const& f : files) {
        SCOPED_TRACE(f.name);
        test::Spit(bad, f.bytes);
        EXPECT_EQ(2, Shell(kBin + "consume_stencils '" + bad + "' '" + dome + "' '" + out + "'"));
        EXPECT_FALSE(Exists(out));
        std::remove(out.c_str());
    }
    for (std::string const& p : {dome, fps, bad})
        std::remove(p.c_str());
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
    EXPECT_EQ(o.f.size(), r.GetLevelData(1).faceSizes.size());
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
