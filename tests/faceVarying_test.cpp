//
// far_polar tests -- face-varying data: OBJ texture coordinates, Far's
// face-varying rules away from the poles (against Far's own refiner), the
// C^2PS rules on a channel that is continuous at a pole.
//
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"

#include <gtest/gtest.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace far_polar;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

using FVarMode = Sdc::Options::FVarLinearInterpolation;

std::vector<FVarMode> AllModes() {
    return {Sdc::Options::FVAR_LINEAR_NONE,          Sdc::Options::FVAR_LINEAR_CORNERS_ONLY,
            Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1, Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2,
            Sdc::Options::FVAR_LINEAR_BOUNDARIES,    Sdc::Options::FVAR_LINEAR_ALL};
}

struct UV {
    double v[2];
    void Clear() { v[0] = v[1] = 0.0; }
    void AddWithWeight(UV const& s, double w) {
        v[0] += w * s.v[0];
        v[1] += w * s.v[1];
    }
};

// Far's own refiner with channel 0 of \p m, refined uniformly to \p level.
std::unique_ptr<Far::TopologyRefiner> FarWithUVs(ControlMesh const& m, int level) {
    Far::TopologyDescriptor d;
    d.numVertices = m.numVertices;
    d.numFaces = m.GetNumFaces();
    d.numVertsPerFace = m.faceSizes.data();
    d.vertIndicesPerFace = m.faceVertices.data();
    d.numCreases = (int)m.creaseSharpness.size();
    d.creaseVertexIndexPairs = m.creaseVertexPairs.data();
    d.creaseWeights = m.creaseSharpness.data();
    d.numCorners = (int)m.cornerSharpness.size();
    d.cornerVertexIndices = m.cornerVertices.data();
    d.cornerWeights = m.cornerSharpness.data();
    Far::TopologyDescriptor::FVarChannel ch;
    ch.numValues = m.fvarChannels[0].numValues;
    ch.valueIndices = m.fvarChannels[0].valueIndices.data();
    d.numFVarChannels = 1;
    d.fvarChannels = &ch;
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::unique_ptr<Far::TopologyRefiner> r(
        Factory::Create(d, Factory::Options(Sdc::SCHEME_CATMARK, m.sdcOptions)));
    if (r)
        r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
    return r;
}

// Far's values of channel 0 at \p level.
std::vector<double> FarValues(Far::TopologyRefiner const& r, ControlMesh const& m, int level) {
    std::vector<UV> cur(m.fvarChannels[0].numValues);
    for (size_t i = 0; i < cur.size(); ++i)
        for (int c = 0; c < 2; ++c)
            cur[i].v[c] = m.fvarChannels[0].values[2 * i + c];
    Far::PrimvarRefinerReal<double> pr(r);
    for (int l = 1; l <= level; ++l) {
        std::vector<UV> next(r.GetLevel(l).GetNumFVarValues(0));
        pr.InterpolateFaceVarying(l, cur, next, 0);
        cur.swap(next);
    }
    std::vector<double> flat(2 * cur.size());
    for (size_t i = 0; i < cur.size(); ++i)
        for (int c = 0; c < 2; ++c)
            flat[2 * i + c] = cur[i].v[c];
    return flat;
}

double MaxDiff(std::vector<double> const& a, std::vector<double> const& b) {
    if (a.size() != b.size())
        return INFINITY;
    double d = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
}

std::vector<std::string> FVarShapes() {
    return {"catmark_fvar_bound0.obj", "catmark_fvar_bound1.obj", "catmark_fvar_bound2.obj",
            "catmark_fvar_bound3.obj", "catmark_fvar_bound4.obj", "catmark_fvar_project0.obj"};
}

// A dome: a pole of valence n, \p rings rings of quads (ring k at radius k,
// height 2 - 0.05 k^2, angles twisted so that no ring is planar-symmetric),
// its UVs the (x, y) of the control points.
ControlMesh Dome(int n, int rings) {
    ControlMesh m;
    m.name = "dome" + std::to_string(n);
    auto vid = [n](int k, int h) { return k == 0 ? 0 : 1 + (k - 1) * n + ((h % n) + n) % n; };
    m.numVertices = 1 + rings * n;
    m.positions = {0.0, 0.0, 2.0};
    for (int k = 1; k <= rings; ++k)
        for (int h = 0; h < n; ++h) {
            double a = 2.0 * M_PI * (h + 0.1 * k) / n, r = k * (1.0 + 0.03 * std::sin(3.0 * a));
            m.positions.insert(m.positions.end(),
                               {r * std::cos(a), r * std::sin(a), 2.0 - 0.05 * k * k});
        }
    for (int h = 0; h < n; ++h) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {vid(0, 0), vid(1, h), vid(1, h + 1)});
    }
    for (int k = 1; k < rings; ++k)
        for (int h = 0; h < n; ++h) {
            m.faceSizes.push_back(4);
            m.faceVertices.insert(m.faceVertices.end(),
                                  {vid(k, h), vid(k + 1, h), vid(k + 1, h + 1), vid(k, h + 1)});
        }
    FVarChannel uv;
    uv.numValues = m.numVertices;
    uv.valueIndices = m.faceVertices;
    for (int v = 0; v < m.numVertices; ++v)
        uv.values.insert(uv.values.end(), {m.positions[3 * v], m.positions[3 * v + 1]});
    m.fvarChannels.push_back(uv);
    return m;
}

}  // namespace

TEST(ObjTexCoords, VtAndFaceFormsFillChannelZero) {
    ControlMesh m = ReadObjFromString(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1 0.5\nvt 0 1\n"
        "f 1/1 2/2 3/3/1 4/-1\n",
        "uv.obj");
    ASSERT_EQ(m.fvarChannels.size(), 1u);
    EXPECT_EQ(m.fvarChannels[0].numValues, 4);
    EXPECT_EQ(m.fvarChannels[0].valueIndices, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(m.fvarChannels[0].values[5], 1.0);
}

TEST(ObjTexCoords, MalformedTexCoordsAreErrorsWithTheLine) {
    auto expectError = [](std::string const& text, std::string const& what) {
        try {
            ReadObjFromString(text, "bad.obj");
            ADD_FAILURE() << "no error for " << what;
        } catch (Error const& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n";
    expectError(quad + "f 1/1 2/2 3/1 4/1\n", "bad.obj:6: texture coordinate index");
    expectError(quad + "f 1/1 2 3/1 4/1\n", "bad.obj:6: face gives texture coordinates for some");
    expectError(quad + "vt nan 0\nf 1/1 2/1 3/1 4/1\n", "bad.obj:6: texture coordinate 'nan'");
    expectError(quad + "vt 1 2 3 4\nf 1/1 2/1 3/1 4/1\n", "bad.obj:6: 'vt' needs 1 to 3");
}

TEST(ObjTexCoords, WriteObjRoundTripsTheChannel) {
    ControlMesh m = Dome(5, 2);
    std::string path = ::testing::TempDir() + "/dome_uv.obj";
    WriteObj(path, m.positions, m.faceSizes, m.faceVertices, nullptr, "", &m.fvarChannels[0]);
    ControlMesh back = ReadObj(path);
    ASSERT_EQ(back.fvarChannels.size(), 1u);
    EXPECT_EQ(back.fvarChannels[0].valueIndices, m.fvarChannels[0].valueIndices);
    EXPECT_EQ(back.fvarChannels[0].values, m.fvarChannels[0].values);
}

TEST(FaceVarying, RegressionShapesEqualFarInEveryModeAtLevels1To3) {
    for (std::string const& name : FVarShapes()) {
        ControlMesh base = test::LoadShape(name);
        ASSERT_EQ(base.fvarChannels.size(), 1u) << name;
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner ours(m);
            ours.RefineUniform(3);
            auto far = FarWithUVs(m, 3);
            ASSERT_TRUE(far) << name;
            for (int level = 1; level <= 3; ++level) {
                std::vector<double> mine = RefineFaceVarying(ours, 0, level);
                std::vector<double> theirs = FarValues(*far, m, level);
                EXPECT_LE(MaxDiff(mine, theirs), 1e-12)
                    << name << " mode " << (int)mode << " level " << level;
                // The face topology of the values is Far's too.
                Far::TopologyLevel const& FL = far->GetLevel(level);
                std::vector<int> farIndices;
                for (int f = 0; f < FL.GetNumFaces(); ++f)
                    for (int v : FL.GetFaceFVarValues(f, 0))
                        farIndices.push_back(v);
                EXPECT_EQ(ours.GetLevel(level).fvar[0].valueIndices, farIndices) << name;
            }
        }
    }
}

TEST(FaceVarying, ContinuousDomeChannelFollowsThePositionsNearThePole) {
    for (int n : {5, 8, 20}) {
        for (FVarMode mode : AllModes()) {
            if (mode == Sdc::Options::FVAR_LINEAR_ALL)
                continue;
            ControlMesh m = Dome(n, 7);
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            ASSERT_EQ(r.GetNumPoles(), 1) << m.name;
            ASSERT_EQ(r.GetLevel(0).fvar[0].configs.size(), 1u) << "channel not continuous";
            r.RefineUniform(3);
            for (int level = 1; level <= 3; ++level) {
                std::vector<double> pos = RefinePositions(r, m.positions, level);
                std::vector<double> uv = RefineFaceVarying(r, 0, level);
                PolarLevel const& L = r.GetLevel(level);
                double worst = 0.0;
                int compared = 0;
                for (size_t i = 0; i < L.faceVertices.size(); ++i) {
                    int v = L.faceVertices[i], t = L.fvar[0].valueIndices[i];
                    double x = pos[3 * v], y = pos[3 * v + 1];
                    if (std::hypot(x, y) > 2.05)
                        continue;  // within two control rings of the pole
                    ++compared;
                    worst = std::max(
                        worst, std::max(std::fabs(uv[2 * t] - x), std::fabs(uv[2 * t + 1] - y)));
                }
                EXPECT_GT(compared, 0);
                EXPECT_LE(worst, 1e-12) << m.name << " mode " << (int)mode << " level " << level;
            }
        }
    }
}

TEST(FaceVarying, ContinuousChannelLimitAtThePoleIsTheXYOfEq27) {
    ControlMesh m = Dome(7, 6);
    // Far's default (FVAR_LINEAR_ALL) is linear everywhere: no configuration.
    EXPECT_TRUE(PolarRefiner(m).GetLevel(0).fvar[0].configs.empty());
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_NONE);
    PolarRefiner r(m);
    r.RefineUniform(2);
    FourierRow p0 = PoleJet::DerivativeRow(0);
    for (int level = 0; level <= 2; ++level) {
        PolarLevel const& L = r.GetLevel(level);
        std::vector<double> ext = RefineExtended(r, m.positions, level);
        std::vector<double> uvx = RefineFaceVaryingExtended(r, 0, level);
        PolarFVarLevel const& F = L.fvar[0];
        ASSERT_EQ(F.configs.size(), 1u);
        for (int c = 0; c < 2; ++c) {
            double pos = p0.pole * ext[3 * L.poles[0].pole + c];
            double val = p0.pole * uvx[2 * F.configs[0].pole + c];
            for (int k = 0; k < kNumMoments; ++k) {
                pos += p0.moment[k] * ext[3 * L.GetMomentIndex(0, k) + c];
                val += p0.moment[k] * uvx[2 * F.GetMomentIndex(0, k) + c];
            }
            EXPECT_NEAR(val, pos, 1e-12) << "level " << level << " component " << c;
        }
    }
    // The eq. (27) limit itself: from the level-0 control points' 1-link.
    std::vector<double> link1;
    for (int v : r.GetLevel(0).poles[0].link1)
        link1.insert(link1.end(), m.positions.begin() + 3 * v, m.positions.begin() + 3 * v + 3);
    PoleJet jet = PoleJet::FromLink({m.positions[0], m.positions[1], m.positions[2]}, link1);
    std::vector<double> uvx = RefineFaceVaryingExtended(r, 0, 0);
    PolarFVarLevel const& F = r.GetLevel(0).fvar[0];
    for (int c = 0; c < 2; ++c) {
        double val = p0.pole * uvx[2 * F.configs[0].pole + c];
        for (int k = 0; k < kNumMoments; ++k)
            val += p0.moment[k] * uvx[2 * F.GetMomentIndex(0, k) + c];
        EXPECT_NEAR(val, jet.limit[c], 1e-12) << "component " << c;
    }
}
