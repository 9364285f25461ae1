//
// Tests of far_polar/report.h: the report against the refiner it is built
// from (pole jets, candidates, level counts, face-varying channels), other
// control points, and ToJson()'s format.
//
#include "far_polar/report.h"

#include "far_polar/internal/polarLevel.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"

#include "testUtils.h"
#include "uvMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace far_polar;

TEST(Report, ListsThePolesJetsAndTheRejectedCandidates) {
    ControlMesh m = test::LoadShape("catmark_bishop.obj");
    PolarRefiner r(m);
    r.RefineUniform(2);
    PolarReport rep = CreatePolarReport(r, 2);
    std::vector<PoleJet> jets = ComputePoleJets(r, m.positions);
    ASSERT_EQ(rep.poles.size(), jets.size());
    ASSERT_EQ(rep.poles.size(), 3u);
    for (size_t p = 0; p < jets.size(); ++p) {
        EXPECT_EQ(rep.poles[p].vertex, r.GetLevelData(0).poles[p].pole);
        EXPECT_EQ(rep.poles[p].valence, 24);
        EXPECT_EQ(rep.poles[p].limit, jets[p].limit);
        EXPECT_EQ(rep.poles[p].normal, jets[p].normal);
        EXPECT_EQ(rep.poles[p].gaussian, jets[p].gaussian);
        EXPECT_EQ(rep.poles[p].mean, jets[p].mean);
    }
    size_t k = 0;
    for (PoleCandidate const& c : r.GetCandidates())
        if (!c.accepted) {
            ASSERT_LT(k, rep.rejected.size());
            EXPECT_EQ(rep.rejected[k].vertex, c.vertex);
            EXPECT_EQ(rep.rejected[k].reason, c.reason);
            ++k;
        }
    EXPECT_EQ(k, rep.rejected.size());
    EXPECT_EQ(rep.level, 2);
    EXPECT_EQ(rep.vertices, r.GetLevel(2).GetNumVertices());
    int visible = 0;
    for (int f = 0; f < r.GetLevel(2).GetNumFaces(); ++f)
        visible += !r.GetLevel(2).IsFaceHole(f);
    EXPECT_EQ(rep.faces, visible);
    EXPECT_EQ((int)rep.fvarChannels.size(), r.GetNumFVarChannels());
}

TEST(Report, CountsVisibleFacesAndChannelValuesPerLevel) {
    ControlMesh dome = test::UvDome(6, 6);
    dome.sdcOptions.SetFVarLinearInterpolation(SdcOptions::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner r(dome);
    r.RefineUniform(3);
    PolarReport rep = CreatePolarReport(r, 3);
    ASSERT_EQ(rep.fvarChannels.size(), 1u);
    PolarReport::FVarChannel const& ch = rep.fvarChannels[0];
    EXPECT_EQ(ch.name, dome.fvarChannels[0].name);
    EXPECT_EQ(ch.width, 2);
    EXPECT_EQ(ch.fvarInterpolation, SdcOptions::FVAR_LINEAR_CORNERS_ONLY);
    ASSERT_EQ(ch.values.size(), 4u);
    for (int m = 0; m <= 3; ++m)
        EXPECT_EQ(ch.values[(size_t)m], r.GetLevel(m).GetNumFVarValues(0));
    ASSERT_EQ(rep.poles.size(), 1u);
    EXPECT_EQ(ch.continuousPoles, std::vector<int>{rep.poles[0].vertex});
    // A lower level of the same refiner; hole faces are not counted.
    ControlMesh holed = test::LoadShape("catmark_hole_test2.obj");
    PolarRefiner h(holed);
    h.RefineUniform(1);
    PolarReport hr = CreatePolarReport(h, 1);
    int visible = 0;
    for (int f = 0; f < h.GetLevel(1).GetNumFaces(); ++f)
        visible += !h.GetLevel(1).IsFaceHole(f);
    EXPECT_EQ(hr.faces, visible);
    EXPECT_LT(hr.faces, h.GetLevel(1).GetNumFaces());
    EXPECT_EQ(CreatePolarReport(r, 1).fvarChannels[0].values.size(), 2u);
}

// The limit is linear in the control points: doubling them (exact in
// floating point) doubles the pole limits exactly; the curvatures scale by
// 1/4 (Gaussian) and 1/2 (mean), the normals stay.
TEST(Report, OtherControlPointsGiveTheirPoleLimits) {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner r(m);
    r.RefineUniform(1);
    std::vector<double> twice = m.positions;
    for (double& x : twice)
        x *= 2;
    PolarReport a = CreatePolarReport(r, 1), b = CreatePolarReport(r, 1, twice);
    ASSERT_EQ(a.poles.size(), 2u);
    for (size_t p = 0; p < a.poles.size(); ++p) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(b.poles[p].limit[c], 2 * a.poles[p].limit[c]);
            EXPECT_NEAR(b.poles[p].normal[c], a.poles[p].normal[c], 1e-15);
        }
        EXPECT_NEAR(b.poles[p].gaussian, a.poles[p].gaussian / 4,
                    1e-12 * std::abs(a.poles[p].gaussian));
        EXPECT_NEAR(b.poles[p].mean, a.poles[p].mean / 2, 1e-12 * std::abs(a.poles[p].mean));
    }
    EXPECT_THROW(CreatePolarReport(r, 2), Error);
    EXPECT_THROW(CreatePolarReport(r, -1), Error);
}

TEST(Report, ToJsonWritesEveryKeyInOrder) {
    PolarReport rep;
    PolarReport::Pole pole;
    pole.vertex = 7;
    pole.valence = 9;
    pole.limit = {0.1, -2, 1.0 / 3};
    pole.normal = {0, 0, 1};
    pole.gaussian = std::numeric_limits<double>::quiet_NaN();
    pole.mean = std::numeric_limits<double>::infinity();
    rep.poles.push_back(pole);
    rep.rejected.push_back({4, "a \"quoted\"\nreason\\"});
    rep.level = 3;
    rep.vertices = 100;
    rep.faces = 90;
    PolarReport::FVarChannel ch;
    ch.name = "uv";
    ch.width = 2;
    ch.fvarInterpolation = SdcOptions::FVAR_LINEAR_CORNERS_PLUS1;
    ch.values = {10, 20, 40, 80};
    rep.fvarChannels.push_back(ch);
    EXPECT_EQ(
        ToJson(rep),
        "{\"poles\":[{\"vertex\":7,\"valence\":9,"
        "\"limit\":[0.10000000000000001,-2,0.33333333333333331],"
        "\"normal\":[0,0,1],\"gaussian\":null,\"mean\":null}],"
        "\"rejected\":[{\"vertex\":4,\"reason\":\"a \\\"quoted\\\"\\u000areason\\\\\"}],"
        "\"level\":3,\"vertices\":100,\"faces\":90,"
        "\"fvarChannels\":[{\"name\":\"uv\",\"width\":2,\"fvarInterpolation\":\"corners-plus1\","
        "\"values\":[10,20,40,80],\"continuousPoles\":[]}]}");
    EXPECT_EQ(ToJson(PolarReport()),
              "{\"poles\":[],\"rejected\":[],\"level\":0,\"vertices\":0,\"faces\":0,"
              "\"fvarChannels\":[]}");
}
