//
// Tests of the polar_refine tool: --report against the library's closed form,
// --out against RefinePositions, and failures (exit 2, one line, no file).
//
#include "far_polar/fvarLimits.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/surfaceTessellation.h"

#include "testUtils.h"
#include "toolRun.h"
#include "uvMeshes.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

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
        R"(^\{"poles":\[.*\],"rejected":\[.*\],"level":2,"vertices":[0-9]+,"faces":[0-9]+,"fvarChannels":\[.*\]\}\n$)");
    EXPECT_TRUE(std::regex_match(r.out, shape)) << r.out.substr(0, 300);
    for (size_t p = 0; p < jets.size(); ++p) {
        std::string key =
            "{\"vertex\":" + std::to_string(ref.GetLevelData(0).poles[p].pole) + ",\"valence\":24,";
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
    EXPECT_NE(r.out.find("\"vertices\":" + std::to_string(ref.GetLevelData(2).numVertices)),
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
        EXPECT_EQ(written.faceSizes, ref.GetLevelData(3).faceSizes);
        EXPECT_EQ(written.faceVertices, ref.GetLevelData(3).faceVertices);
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
        internal::PolarLevel const& L = ref.GetLevelData(2);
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
        EXPECT_NE(r.out.find("\"faces\":" + std::to_string(sizes.size()) + ","), std::string::npos)
            << r.out;
        std::remove(out.c_str());
    }
    // catmark_edgenone: Far shows 208 faces at level 2
    ToolRun r = RunTool(test::ShapePath("catmark_edgenone.obj") + " --level 2 --report");
    EXPECT_NE(r.out.find("\"faces\":208,"), std::string::npos) << r.out;
}

// --- Texture coordinates (face-varying channel 0) --------------------------

namespace {

using FVar = OpenSubdiv::Sdc::Options;

std::string Tmp(std::string const& name) {
    return testing::TempDir() + "/polarRefineTool_" + std::to_string(getpid()) + "_" + name;
}

// The level-L values of channel 0 and the value indices of the visible faces,
// from far_polar's refiner in this process (with \p mode, or the file's).
struct LevelUVs {
    std::vector<double> values;
    std::vector<int> indices;
};
LevelUVs ExpectedUVs(std::string const& in, int level, int mode = -1) {
    ControlMesh m = ReadObj(in);
    if (mode >= 0)
        m.sdcOptions.SetFVarLinearInterpolation(FVar::FVarLinearInterpolation(mode));
    PolarRefiner r(m);
    r.RefineUniform(level);
    LevelUVs uv;
    uv.values = RefineFaceVarying(r, 0, level);
    GetVisibleFaceValues(r.GetLevelData(level), 0, uv.indices);
    return uv;
}

// Inputs with texture coordinates: the dome (UVs its (x, y), corners-only:
// continuous at the pole), the UV sphere (seams through both poles),
// OpenSubdiv's catmark_fvar_bound1 and, with hole faces, catmark_hole_test2.
std::vector<std::string> UvInputs() {
    std::string dome = Tmp("dome.obj"), sphere = Tmp("sphere.obj");
    test::WriteUvObj(dome, test::UvDome(6, 6), 1);
    test::WriteUvObj(sphere, test::UvSphere(8, 6), 1);
    return {dome, sphere, test::ShapePath("catmark_fvar_bound1.obj"),
            test::ShapePath("catmark_hole_test2.obj")};
}

std::string ReadText(std::string const& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

}  // namespace

// --out writes vt (the level-L values of RefineFaceVarying, %.17g: exact) and
// f v/vt (GetVisibleFaceValues: hole faces left out), read back by ReadObj.
TEST(PolarRefineToolUVs, OutWritesTheLevelTextureCoordinates) {
    std::vector<std::string> inputs = UvInputs();
    std::string out = Tmp("uv_out.obj");
    for (std::string const& in : inputs)
        for (int level : {1, 3}) {
            SCOPED_TRACE(in + " level " + std::to_string(level));
            ToolRun r = RunTool(in + " --level " + std::to_string(level) + " --out " + out);
            ASSERT_EQ(r.status, 0) << r.err;
            ControlMesh written = ReadObj(out);
            ASSERT_EQ(written.fvarChannels.size(), 1u);
            LevelUVs uv = ExpectedUVs(in, level);
            EXPECT_EQ(written.fvarChannels[0].values, uv.values);
            EXPECT_EQ(written.fvarChannels[0].valueIndices, uv.indices);
            EXPECT_EQ(written.faceVertices.size(), uv.indices.size());
            std::remove(out.c_str());
        }
    std::remove(inputs[0].c_str());
    std::remove(inputs[1].c_str());
}

// With --limit-positions the faces are f v/t/n: limit positions and normals,
// and the limits of the texture coordinates (LimitFaceVarying in this process:
// one per level-L value, %.17g, the value indices of --out), which differ
// from the level-L values --out writes without it on the dome (continuous at
// its pole) and the UV sphere (a seam through each pole), both corners-only,
// and equal them on catmark_fvar_bound1 and catmark_hole_test2 (untagged:
// mode all, linear UVs, whose limits are the values).
TEST(PolarRefineToolUVs, LimitPositionsWriteLimitVtAndVn) {
    std::vector<std::string> inputs = UvInputs();
    std::string out = Tmp("limit_out.obj"), refinedOut = Tmp("limit_refined.obj");
    for (std::string const& in : inputs)
        for (char const* from : {"stencils", "patches"}) {
            SCOPED_TRACE(in + " --limit-from " + from);
            ToolRun r =
                RunTool(in + " --level 2 --limit-positions --limit-from " + from + " --out " + out);
            ASSERT_EQ(r.status, 0) << r.err;
            ASSERT_EQ(RunTool(in + " --level 2 --out " + refinedOut).status, 0);
            std::string text = ReadText(out);
            EXPECT_TRUE(std::regex_search(text, std::regex(R"(\nf [0-9]+/[0-9]+/[0-9]+ )")))
                << text.substr(0, 200);
            EXPECT_NE(text.find("\nvn "), std::string::npos);
            ControlMesh written = ReadObj(out), refined = ReadObj(refinedOut);
            ASSERT_EQ(written.fvarChannels.size(), 1u);
            PolarRefiner pr(ReadObj(in));
            pr.RefineUniform(2);
            PolarPatchTableOptions po;
            po.generateFVarTables = true;
            auto table = PolarPatchTableFactory::Create(pr, po);
            EXPECT_EQ(written.fvarChannels[0].values, LimitFaceVarying(pr, *table, 2, 0));
            EXPECT_EQ(written.fvarChannels[0].numValues, refined.fvarChannels[0].numValues);
            EXPECT_EQ(written.fvarChannels[0].valueIndices, refined.fvarChannels[0].valueIndices);
            double moved =
                test::MaxAbsDiff(written.fvarChannels[0].values, refined.fvarChannels[0].values);
            if (pr.GetControlMesh().sdcOptions.GetFVarLinearInterpolation() ==
                FVar::FVAR_LINEAR_ALL)
                EXPECT_LE(moved, 1e-12);  // untagged: Far's default, linear UVs
            else
                EXPECT_GT(moved, 1e-3);
        }
    for (std::string const& p : {inputs[0], inputs[1], out, refinedOut})
        std::remove(p.c_str());
}

// --fvar-interpolation overrides the file's t facevaryinginterpolateboundary;
// without it the file's mode applies, and without the tag Far's default (all).
TEST(PolarRefineToolUVs, FVarInterpolationFlagOverridesTheFile) {
    std::string in = Tmp("dome_modes.obj"), untagged = Tmp("dome_untagged.obj"),
                out = Tmp("dome_modes_out.obj");
    test::WriteUvObj(in, test::UvDome(6, 6), 1);  // corners-only
    test::WriteUvObj(untagged, test::UvDome(6, 6), -1);
    char const* names[] = {"none",          "corners-only", "corners-plus1",
                           "corners-plus2", "boundaries",   "all"};
    std::vector<std::vector<double>> byMode;
    for (int mode = 0; mode < 6; ++mode) {
        SCOPED_TRACE(names[mode]);
        ToolRun r = RunTool(in + " --level 2 --report --fvar-interpolation " + names[mode] +
                            " --out " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find(std::string("\"fvarInterpolation\":\"") + names[mode] + "\""),
                  std::string::npos)
            << r.out;
        LevelUVs uv = ExpectedUVs(in, 2, mode);
        EXPECT_EQ(ReadObj(out).fvarChannels.at(0).values, uv.values);
        byMode.push_back(uv.values);
    }
    // The modes differ on this dome (its rim is a UV boundary): the flag acts.
    EXPECT_GT(test::MaxAbsDiff(byMode[1], byMode[5]), 1e-3);
    EXPECT_GT(test::MaxAbsDiff(byMode[0], byMode[4]), 1e-3);
    ToolRun file = RunTool(in + " --level 2 --report --out " + out);
    EXPECT_NE(file.out.find("\"fvarInterpolation\":\"corners-only\""), std::string::npos)
        << file.out;
    EXPECT_EQ(ReadObj(out).fvarChannels.at(0).values, byMode[1]);
    ToolRun dflt = RunTool(untagged + " --level 2 --report --out " + out);
    EXPECT_NE(dflt.out.find("\"fvarInterpolation\":\"all\""), std::string::npos) << dflt.out;
    EXPECT_EQ(ReadObj(out).fvarChannels.at(0).values, byMode[5]);
    for (std::string const& p : {in, untagged, out})
        std::remove(p.c_str());
}

TEST(PolarRefineToolUVs, BadFVarInterpolationIsRefused) {
    std::string in = test::ShapePath("catmark_fvar_bound1.obj"), out = Tmp("never.obj");
    test::ExpectRefused(in + " --level 1 --fvar-interpolation linear --out " + out,
                        "unknown --fvar-interpolation 'linear' (none, corners-only, "
                        "corners-plus1, corners-plus2, boundaries or all)",
                        out);
    test::ExpectRefused(in + " --level 1 --fvar-interpolation ALL --out " + out,
                        "unknown --fvar-interpolation 'ALL'", out);
    test::ExpectRefused(in + " --level 1 --out " + out + " --fvar-interpolation",
                        "--fvar-interpolation needs a value", out);
}

// --report's fvarChannels: values per level (the refiner's), and the poles
// where the channel is continuous (C^2PS rules on it): the dome's pole with
// corners-only, none with linear-all, none on the sphere (seams at the poles).
TEST(PolarRefineToolUVs, ReportListsChannelsAndContinuousPoles) {
    std::string dome = Tmp("dome_report.obj"), sphere = Tmp("sphere_report.obj");
    test::WriteUvObj(dome, test::UvDome(6, 6), 1);
    test::WriteUvObj(sphere, test::UvSphere(8, 6), 1);
    auto values = [](std::string const& in, int level) {
        ControlMesh m = ReadObj(in);
        PolarRefiner r(m);
        r.RefineUniform(level);
        std::string s;
        for (int l = 0; l <= level; ++l)
            s += (l ? "," : "") + std::to_string(r.GetLevelData(l).fvar[0].numValues);
        return s;
    };
    ToolRun r = RunTool(dome + " --level 2 --report");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"fvarChannels\":[{\"name\":\"uv\",\"width\":2,\"fvarInterpolation\":"
                         "\"corners-only\",\"values\":[" +
                         values(dome, 2) + "],\"continuousPoles\":[0]}]}"),
              std::string::npos)
        << r.out;
    r = RunTool(dome + " --level 2 --report --fvar-interpolation all");
    EXPECT_NE(r.out.find("\"continuousPoles\":[]"), std::string::npos) << r.out;
    r = RunTool(sphere + " --level 3 --report");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("{\"vertex\":0,\"valence\":8,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("{\"vertex\":41,\"valence\":8,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"values\":[" + values(sphere, 3) + "],\"continuousPoles\":[]"),
              std::string::npos)
        << r.out;
    r = RunTool(test::ShapePath("catmark_pole8.obj") + " --level 1 --report");
    EXPECT_NE(r.out.find(",\"fvarChannels\":[]}\n"), std::string::npos) << r.out;
    for (std::string const& p : {dome, sphere})
        std::remove(p.c_str());
}

// --tessellate writes the limit texture coordinates (vt, f v/vt/vn), those
// of TessellateSurfaces (the polar faces' from the face-varying patches),
// and no warning.
TEST(PolarRefineToolUVs, TessellateWritesTheLimitVt) {
    std::string in = Tmp("dome_tess.obj"), out = Tmp("dome_tess_out.obj");
    test::WriteUvObj(in, test::UvDome(6, 6), 1);
    ToolRun r = RunTool(in + " --tessellate 4 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    PolarRefiner refiner(ReadObj(in));
    SurfaceTessellationOptions so;
    so.rate = 4;
    SurfaceTessellation t = TessellateSurfaces(refiner, refiner.GetControlMesh().positions, so);
    EXPECT_GT(t.numPolarUVFaces, 0);
    ControlMesh written = ReadObj(out);
    ASSERT_EQ(written.fvarChannels.size(), 1u);
    EXPECT_EQ(written.fvarChannels[0].values, t.uvs);
    EXPECT_EQ(written.fvarChannels[0].valueIndices, t.faceUVs);
    std::string text = ReadText(out);
    EXPECT_NE(text.find("\nvn "), std::string::npos);
    for (std::string const& p : {in, out})
        std::remove(p.c_str());
}

// The polar_refine binary is RunPolarRefine() behind a ten-line main(): the
// same exit status, stdout and stderr, for a run that succeeds, one that is
// refused on its command line, one whose input is bad, and --help.
TEST(PolarRefineTool, BinaryIsRunPolarRefine) {
    std::string pole = test::ShapePath("catmark_pole8.obj");
    std::string bad = std::string(FAR_POLAR_SOURCE_DIR) + "/tests/data/bad/index_past_end.obj";
    for (std::string const& args : {pole + " --level 2 --report", pole + " --level 1 --scheme loop",
                                    bad + " --level 1", std::string("--help")}) {
        SCOPED_TRACE(args);
        ToolRun inProcess = RunTool(args), binary = test::RunToolProcess(args);
        EXPECT_EQ(inProcess.status, binary.status);
        EXPECT_EQ(inProcess.out, binary.out);
        EXPECT_EQ(inProcess.err, binary.err);
    }
    EXPECT_EQ(RunTool(pole + " --level 1 --scheme loop").status, 2);
    EXPECT_EQ(RunTool("--help").status, 0);
    EXPECT_EQ(RunTool("--help").out.rfind("usage: polar_refine IN.obj", 0), 0u);
}

// RunPolarRefine() keeps no state between calls: a refused call leaves the
// next one as it would be alone, and calls on several threads at once (each
// writing its own file) print and write what one call alone does.
TEST(PolarRefineTool, RunPolarRefineCallsAreIndependent) {
    std::string in = test::ShapePath("catmark_pole8.obj");
    std::string alone = Tmp("alone.obj");
    ToolRun first = RunTool(in + " --level 2 --report --out " + alone);
    ASSERT_EQ(first.status, 0) << first.err;
    std::string expected = ReadText(alone);
    EXPECT_EQ(RunTool(in + " --level 99").status, 2);
    ToolRun again = RunTool(in + " --level 2 --report --out " + alone);
    EXPECT_EQ(again.out, first.out);
    EXPECT_EQ(ReadText(alone), expected);
    int const n = 4;
    std::vector<ToolRun> runs(n);
    std::vector<std::thread> threads;
    for (int t = 0; t < n; ++t)
        threads.emplace_back([&, t] {
            runs[t] = RunTool(in + " --level 2 --report --out " +
                              Tmp("thread" + std::to_string(t) + ".obj"));
        });
    for (std::thread& t : threads)
        t.join();
    for (int t = 0; t < n; ++t) {
        EXPECT_EQ(runs[t].status, 0) << runs[t].err;
        EXPECT_EQ(runs[t].out, first.out);
        EXPECT_EQ(runs[t].err, "");
        std::string path = Tmp("thread" + std::to_string(t) + ".obj");
        EXPECT_EQ(ReadText(path), expected);
        std::remove(path.c_str());
    }
    std::remove(alone.c_str());
}
