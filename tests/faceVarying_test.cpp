//
// far_polar tests -- face-varying data: OBJ texture coordinates, Far's
// face-varying rules away from the poles (against Far's own refiner), the
// C^2PS rules on a channel that is continuous at a pole, seams through and
// around poles (a UV sphere in Blender's layout, a cylinder with UV-island
// caps, the globe with projected UVs), and the face-varying and varying
// stencil tables.
//
#include "farReference.h"
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <gtest/gtest.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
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

using test::UV;

// Far's own refiner with the channels of \p m, refined uniformly to \p level.
std::unique_ptr<Far::TopologyRefiner> FarWithUVs(ControlMesh const& m, int level) {
    return test::FarRefiner(m, level, true);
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

// A dome with a pole of valence n and \p rings rings of quads, radii wobbling
// by 3 % (no ring is a circle), its UVs the (x, y) of its control points.
ControlMesh Dome(int n, int rings) {
    ControlMesh m = test::UvDome(n, rings, 0.03);
    m.name = "dome" + std::to_string(n);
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
                EXPECT_EQ(ours.GetLevelData(level).fvar[0].valueIndices, farIndices) << name;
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
            ASSERT_EQ(r.GetLevelData(0).fvar[0].configs.size(), 1u) << "channel not continuous";
            r.RefineUniform(3);
            for (int level = 1; level <= 3; ++level) {
                std::vector<double> pos = RefinePositions(r, m.positions, level);
                std::vector<double> uv = RefineFaceVarying(r, 0, level);
                internal::PolarLevel const& L = r.GetLevelData(level);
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
    EXPECT_TRUE(PolarRefiner(m).GetLevelData(0).fvar[0].configs.empty());
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_NONE);
    PolarRefiner r(m);
    r.RefineUniform(2);
    FourierRow p0 = PoleJet::DerivativeRow(0);
    for (int level = 0; level <= 2; ++level) {
        internal::PolarLevel const& L = r.GetLevelData(level);
        std::vector<double> ext = RefineExtended(r, m.positions, level);
        std::vector<double> uvx = RefineFaceVaryingExtended(r, 0, level);
        internal::PolarFVarLevel const& F = L.fvar[0];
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
    for (int v : r.GetLevelData(0).poles[0].link1)
        link1.insert(link1.end(), m.positions.begin() + 3 * v, m.positions.begin() + 3 * v + 3);
    PoleJet jet = PoleJet::FromLink({m.positions[0], m.positions[1], m.positions[2]}, link1);
    std::vector<double> uvx = RefineFaceVaryingExtended(r, 0, 0);
    internal::PolarFVarLevel const& F = r.GetLevelData(0).fvar[0];
    for (int c = 0; c < 2; ++c) {
        double val = p0.pole * uvx[2 * F.configs[0].pole + c];
        for (int k = 0; k < kNumMoments; ++k)
            val += p0.moment[k] * uvx[2 * F.GetMomentIndex(0, k) + c];
        EXPECT_NEAR(val, jet.limit[c], 1e-12) << "component " << c;
    }
}

// ---------------------------------------------------------------------------
// Seams: a UV sphere in Blender's layout and a cylinder with UV-island caps.
// ---------------------------------------------------------------------------

namespace {

using test::Point3;
using test::UvSphere;

/// A closed cylinder of radius 1: vertex rings k = 0 .. \p height at z = k
/// (n vertices each), capped by triangle fans around a bottom pole (vertex 0)
/// and a top pole (the last vertex). UVs: the side is a strip, ring k column
/// j at (j / n, 0.5 k / height), j = 0 .. n (a u-seam); each cap is a disc
/// island of its own (radius 0.2 around (0.25, 0.75) and (0.75, 0.75)), so
/// the caps' rims are seams.
ControlMesh UvCylinder(int n, int height) {
    ControlMesh m;
    m.name = "uvcylinder" + std::to_string(n) + "x" + std::to_string(height);
    int top = 1 + (height + 1) * n;
    m.numVertices = top + 1;
    auto vid = [n](int k, int j) { return 1 + k * n + ((j % n) + n) % n; };
    m.positions = {0.0, 0.0, 0.0};
    for (int k = 0; k <= height; ++k)
        for (int j = 0; j < n; ++j) {
            double p = 2.0 * M_PI * j / n;
            m.positions.insert(m.positions.end(), {std::cos(p), std::sin(p), double(k)});
        }
    m.positions.insert(m.positions.end(), {0.0, 0.0, double(height)});
    FVarChannel uv;
    auto sid = [n](int k, int j) { return k * (n + 1) + j; };
    for (int k = 0; k <= height; ++k)
        for (int j = 0; j <= n; ++j)
            uv.values.insert(uv.values.end(), {double(j) / n, 0.5 * k / height});
    int bottomCap = (int)uv.values.size() / 2;  // centre, then n rim values
    uv.values.insert(uv.values.end(), {0.75, 0.75});
    for (int j = 0; j < n; ++j) {
        double p = 2.0 * M_PI * j / n;
        uv.values.insert(uv.values.end(), {0.75 + 0.2 * std::cos(p), 0.75 - 0.2 * std::sin(p)});
    }
    int topCap = (int)uv.values.size() / 2;
    uv.values.insert(uv.values.end(), {0.25, 0.75});
    for (int j = 0; j < n; ++j) {
        double p = 2.0 * M_PI * j / n;
        uv.values.insert(uv.values.end(), {0.25 + 0.2 * std::cos(p), 0.75 + 0.2 * std::sin(p)});
    }
    uv.numValues = (int)uv.values.size() / 2;
    for (int j = 0; j < n; ++j) {  // bottom fan, seen from below
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {0, vid(0, j + 1), vid(0, j)});
        uv.valueIndices.insert(uv.valueIndices.end(),
                               {bottomCap, bottomCap + 1 + (j + 1) % n, bottomCap + 1 + j});
    }
    for (int k = 0; k < height; ++k)
        for (int j = 0; j < n; ++j) {
            m.faceSizes.push_back(4);
            m.faceVertices.insert(m.faceVertices.end(),
                                  {vid(k, j), vid(k, j + 1), vid(k + 1, j + 1), vid(k + 1, j)});
            uv.valueIndices.insert(uv.valueIndices.end(),
                                   {sid(k, j), sid(k, j + 1), sid(k + 1, j + 1), sid(k + 1, j)});
        }
    for (int j = 0; j < n; ++j) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {top, vid(height, j), vid(height, j + 1)});
        uv.valueIndices.insert(uv.valueIndices.end(),
                               {topCap, topCap + 1 + j, topCap + 1 + (j + 1) % n});
    }
    m.fvarChannels.push_back(uv);
    return m;
}

/// data/globe.obj (no UVs) with a spherical projection added: u = the
/// longitude / 2 pi in [0, 1] with a u-seam where it wraps, v = the latitude
/// from the y axis; a pole corner takes the u of its triangle's centroid, so
/// every spoke is a seam (Blender's layout).
ControlMesh GlobeWithUVs() {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    m.name = "globe_uv";
    FVarChannel uv;
    std::map<std::pair<int, long long>, int> valueOf;  // (vertex, u key) -> value
    auto add = [&](int v, double u, double w) {
        auto key = std::make_pair(v, std::llround(u * 1e9));
        auto it = valueOf.find(key);
        if (it != valueOf.end())
            return it->second;
        uv.values.insert(uv.values.end(), {u, w});
        return valueOf[key] = (int)uv.values.size() / 2 - 1;
    };
    size_t at = 0;
    for (int f = 0; f < m.GetNumFaces(); ++f) {
        int sz = m.faceSizes[f];
        std::vector<double> us(sz), vs(sz);
        std::vector<bool> pole(sz);
        double cx = 0.0, cz = 0.0;
        for (int k = 0; k < sz; ++k) {
            double const* p = &m.positions[3 * m.faceVertices[at + k]];
            cx += p[0];
            cz += p[2];
        }
        double centre = std::atan2(-cz, cx);  // longitude of the face's centroid
        for (int k = 0; k < sz; ++k) {
            double const* p = &m.positions[3 * m.faceVertices[at + k]];
            double r = std::hypot(p[0], p[2]);
            pole[k] = r < 1e-9;
            double lon = pole[k] ? centre : std::atan2(-p[2], p[0]);
            // Unwrap next to the face's centroid, so one face never spans the seam.
            while (lon - centre > M_PI)
                lon -= 2.0 * M_PI;
            while (centre - lon > M_PI)
                lon += 2.0 * M_PI;
            us[k] = lon;
            vs[k] = std::atan2(p[1], r) / M_PI + 0.5;
        }
        // Faces whose centroid is past the seam take the u + 1 copies.
        double shift = centre < 0.0 ? 2.0 * M_PI : 0.0;
        for (int k = 0; k < sz; ++k)
            uv.valueIndices.push_back(
                add(m.faceVertices[at + k], (us[k] + shift) / (2.0 * M_PI), vs[k]));
        at += (size_t)sz;
    }
    uv.numValues = (int)uv.values.size() / 2;
    m.fvarChannels.push_back(uv);
    return m;
}

/// \p m with every value of channel 0 moved by a fixed pseudo-random offset
/// of at most \p amount per component (islands and seams unchanged), so
/// that no check passes by the layout's symmetry.
ControlMesh Jittered(ControlMesh m, double amount) {
    std::vector<double>& x = m.fvarChannels[0].values;
    for (size_t i = 0; i < x.size(); ++i) {
        double r = std::sin(12.9898 * (double)i + 4.1414) * 43758.5453;
        x[i] += amount * (2.0 * (r - std::floor(r)) - 1.0);
    }
    m.name += "_jitter";
    return m;
}

long long EdgeKey(int a, int b) {
    return a < b ? ((long long)a << 32) | (unsigned)b : ((long long)b << 32) | (unsigned)a;
}

/// One use of an edge by a face: the face, its first corner (the edge runs
/// from corner i to corner i+1) and where its corners start in faceVertices.
struct EdgeUse {
    int face, corner, first, size;
};

std::unordered_map<long long, std::vector<EdgeUse>> EdgeUses(internal::PolarLevel const& L) {
    std::unordered_map<long long, std::vector<EdgeUse>> uses;
    int at = 0;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        int n = L.faceSizes[f];
        for (int i = 0; i < n; ++i)
            uses[EdgeKey(L.faceVertices[at + i], L.faceVertices[at + (i + 1) % n])].push_back(
                {f, i, at, n});
        at += n;
    }
    return uses;
}

/// Far's refiner of one far_polar level (faces, carried sharpness, holes and
/// channel 0's value indices), refined once: the rebuild whose child
/// numbering far_polar's next level has.
std::unique_ptr<Far::TopologyRefiner> RebuildWithValues(internal::PolarLevel const& L,
                                                        Sdc::Options sdc) {
    std::vector<int> holes;
    for (size_t f = 0; f < L.faceHole.size(); ++f)
        if (L.faceHole[f])
            holes.push_back((int)f);
    Far::TopologyDescriptor d;
    d.numVertices = L.numVertices;
    d.numFaces = L.GetNumFaces();
    d.numVertsPerFace = L.faceSizes.data();
    d.vertIndicesPerFace = L.faceVertices.data();
    d.numCreases = (int)L.creaseSharpness.size();
    d.creaseVertexIndexPairs = L.creaseVertexPairs.data();
    d.creaseWeights = L.creaseSharpness.data();
    d.numCorners = (int)L.cornerSharpness.size();
    d.cornerVertexIndices = L.cornerVertices.data();
    d.cornerWeights = L.cornerSharpness.data();
    d.numHoles = (int)holes.size();
    d.holeIndices = holes.data();
    Far::TopologyDescriptor::FVarChannel ch;
    if (!L.fvar.empty()) {
        ch.numValues = L.fvar[0].numValues;
        ch.valueIndices = L.fvar[0].valueIndices.data();
        d.numFVarChannels = 1;
        d.fvarChannels = &ch;
    }
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::unique_ptr<Far::TopologyRefiner> r(
        Factory::Create(d, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
    if (r)
        r->RefineUniform(Far::TopologyRefiner::UniformOptions(1));
    return r;
}

/// What is known about each face of one far_polar level: its control
/// ancestor, the face of Far's own multi-level refiner it is (-1: none, a
/// split fan-corner triangle or a child of such), whether the C^2PS rules or
/// the polar topology may reach its values ("tainted"), and the level's seam
/// edges (children of the control mesh's seams).
struct LevelTrack {
    std::vector<int> ancestor;     // control face
    std::vector<int> farFace;      // Far's face at the same level, or -1
    std::vector<uint8_t> tainted;  // per face
    std::unordered_set<long long> seams;
};

/// Value of channel 0 at corner \p k of the face whose corners start at \p first.
inline double const* CornerValue(std::vector<double> const& values, internal::PolarLevel const& L,
                                 int first, int k) {
    return &values[2 * L.fvar[0].valueIndices[first + k]];
}

/// Tracks levels 0 .. \p maxLevel of \p ours. Level 0: faces are their own
/// ancestors and Far's faces; a face is tainted when one of its vertices is in
/// links 0-2 of a pole; a seam is an edge whose two faces have different value
/// indices at one of its ends. Level m+1 through the rebuild of level m: a
/// child face is tainted when any face sharing a vertex with its parent is
/// (Far's face-varying and vertex rules read no further), when it has no Far
/// face, or when it touches links 0-2 of a pole of level m+1; seams are the
/// two halves of each seam edge.
std::vector<LevelTrack> TrackLevels(PolarRefiner const& ours, Far::TopologyRefiner const* far,
                                    int maxLevel) {
    std::vector<LevelTrack> tracks(maxLevel + 1);
    internal::PolarLevel const& L0 = ours.GetLevelData(0);
    LevelTrack& t0 = tracks[0];
    std::vector<uint8_t> polar(L0.numVertices, 0);
    for (PolarConfig const& c : L0.poles) {
        polar[c.pole] = 1;
        for (int v : c.link1)
            polar[v] = 1;
        for (int v : c.link2)
            polar[v] = 1;
    }
    int at = 0;
    for (int f = 0; f < L0.GetNumFaces(); ++f) {
        t0.ancestor.push_back(f);
        t0.farFace.push_back(far ? f : -1);
        bool t = false;
        for (int k = 0; k < L0.faceSizes[f]; ++k)
            t = t || polar[L0.faceVertices[at + k]];
        t0.tainted.push_back(t);
        at += L0.faceSizes[f];
    }
    for (auto const& e : EdgeUses(L0)) {
        if (e.second.size() != 2)
            continue;
        EdgeUse a = e.second[0], b = e.second[1];
        auto const& vi = L0.fvar[0].valueIndices;
        // a runs p -> q at corners (i, i+1); b runs q -> p.
        bool seam = vi[a.first + a.corner] != vi[b.first + (b.corner + 1) % b.size] ||
                    vi[a.first + (a.corner + 1) % a.size] != vi[b.first + b.corner];
        if (seam)
            t0.seams.insert(e.first);
    }
    for (int m = 0; m < maxLevel; ++m) {
        internal::PolarLevel const& cur = ours.GetLevelData(m);
        internal::PolarLevel const& next = ours.GetLevelData(m + 1);
        LevelTrack const& tc = tracks[m];
        LevelTrack& tn = tracks[m + 1];
        auto R = RebuildWithValues(cur, ours.GetControlMesh().sdcOptions);
        EXPECT_TRUE(R) << "Far refused level " << m;
        if (!R)
            return tracks;
        Far::TopologyLevel const& R0 = R->GetLevel(0);
        Far::TopologyLevel const& R1 = R->GetLevel(1);
        EXPECT_EQ(R1.GetNumVertices(), next.numVertices) << "level " << m + 1;
        for (int e = 0; e < R0.GetNumEdges(); ++e) {
            auto ev = R0.GetEdgeVertices(e);
            if (!tc.seams.count(EdgeKey(ev[0], ev[1])))
                continue;
            int mid = R0.GetEdgeChildVertex(e);
            tn.seams.insert(EdgeKey(R0.GetVertexChildVertex(ev[0]), mid));
            tn.seams.insert(EdgeKey(mid, R0.GetVertexChildVertex(ev[1])));
        }
        std::vector<uint8_t> nearTaint(cur.GetNumFaces(), 0);
        for (int f = 0; f < cur.GetNumFaces(); ++f) {
            bool t = tc.tainted[f] || tc.farFace[f] < 0;
            for (int v : R0.GetFaceVertices(f))
                for (int g : R0.GetVertexFaces(v))
                    t = t || tc.tainted[g] || tc.farFace[g] < 0;
            nearTaint[f] = t;
        }
        std::vector<uint8_t> polarNext(next.numVertices, 0);
        for (PolarConfig const& c : next.poles) {
            polarNext[c.pole] = 1;
            for (int v : c.link1)
                polarNext[v] = 1;
            for (int v : c.link2)
                polarNext[v] = 1;
        }
        int k = 0, at1 = 0;
        for (int f = 0; f < R1.GetNumFaces() && k < next.GetNumFaces(); ++f) {
            int p = R1.GetFaceParentFace(f);
            bool split = next.faceSizes[k] != R1.GetFaceVertices(f).size();
            int farFace = -1;
            if (!split && far && tc.farFace[p] >= 0) {
                auto kids = R0.GetFaceChildFaces(p);
                int i = (int)(std::find(kids.begin(), kids.end(), f) - kids.begin());
                farFace = far->GetLevel(m).GetFaceChildFaces(tc.farFace[p])[i];
            }
            for (int s = 0; s < (split ? 2 : 1); ++s, ++k) {
                bool t = nearTaint[p] || farFace < 0;
                for (int c = 0; c < next.faceSizes[k]; ++c)
                    t = t || polarNext[next.faceVertices[at1 + c]];
                tn.ancestor.push_back(tc.ancestor[p]);
                tn.farFace.push_back(farFace);
                tn.tainted.push_back(t);
                at1 += next.faceSizes[k];
            }
        }
        EXPECT_EQ(k, next.GetNumFaces()) << "face lists differ at level " << m + 1;
    }
    return tracks;
}

/// Islands of channel 0: control faces joined across edges that are no seam.
std::vector<int> Islands(ControlMesh const& m, std::unordered_set<long long> const& seams) {
    std::vector<int> parent(m.GetNumFaces());
    for (int f = 0; f < m.GetNumFaces(); ++f)
        parent[f] = f;
    std::function<int(int)> find = [&](int f) {
        return parent[f] == f ? f : parent[f] = find(parent[f]);
    };
    std::unordered_map<long long, int> firstFace;
    int at = 0;
    for (int f = 0; f < m.GetNumFaces(); ++f) {
        int n = m.faceSizes[f];
        for (int i = 0; i < n; ++i) {
            long long key = EdgeKey(m.faceVertices[at + i], m.faceVertices[at + (i + 1) % n]);
            if (seams.count(key))
                continue;
            auto it = firstFace.find(key);
            if (it == firstFace.end())
                firstFace[key] = f;
            else
                parent[find(f)] = find(it->second);
        }
        at += n;
    }
    for (int f = 0; f < m.GetNumFaces(); ++f)
        parent[f] = find(f);
    return parent;
}

/// Counter-clockwise convex hull (Andrew's monotone chain) of 2D points.
std::vector<std::array<double, 2>> ConvexHull(std::vector<std::array<double, 2>> pts) {
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3)
        return pts;
    auto cross = [](std::array<double, 2> const& o, std::array<double, 2> const& a,
                    std::array<double, 2> const& b) {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    std::vector<std::array<double, 2>> h(2 * pts.size());
    size_t k = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0)
            --k;
        h[k++] = pts[i];
    }
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0)
            --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h;
}

/// How far \p p lies outside the convex polygon \p hull (0 inside).
double OutsideHull(std::vector<std::array<double, 2>> const& hull, double const* p) {
    double worst = 0.0;
    for (size_t i = 0; i < hull.size(); ++i) {
        auto const& a = hull[i];
        auto const& b = hull[(i + 1) % hull.size()];
        double ex = b[0] - a[0], ey = b[1] - a[1], len = std::hypot(ex, ey);
        double side = (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / len;  // > 0: inside
        worst = std::max(worst, -side);
    }
    return worst;
}

/// What the seam checks of one level found.
struct SeamResult {
    int seamEdges = 0, smoothEdges = 0;
    int brokenSeams = 0;      // seam edges whose two sides have equal values at both ends
    int discontinuities = 0;  // non-seam edges whose two sides differ
    double worstJump = 0.0;   // the largest such difference
    double outside = 0.0;     // the farthest a value lies outside its island's hull
};

SeamResult CheckSeams(internal::PolarLevel const& L, LevelTrack const& t,
                      std::vector<double> const& values, std::vector<int> const& island,
                      std::map<int, std::vector<std::array<double, 2>>> const& hulls) {
    SeamResult r;
    auto differ = [&](EdgeUse const& a, int ka, EdgeUse const& b, int kb) {
        double const* x = CornerValue(values, L, a.first, ka % a.size);
        double const* y = CornerValue(values, L, b.first, kb % b.size);
        return std::max(std::fabs(x[0] - y[0]), std::fabs(x[1] - y[1]));
    };
    for (auto const& e : EdgeUses(L)) {
        if (e.second.size() != 2)
            continue;
        EdgeUse a = e.second[0], b = e.second[1];
        double d0 = differ(a, a.corner, b, b.corner + 1);  // at a's first end
        double d1 = differ(a, a.corner + 1, b, b.corner);  // at the other
        if (t.seams.count(e.first)) {
            ++r.seamEdges;
            r.brokenSeams += std::max(d0, d1) <= 1e-12;
        } else {
            ++r.smoothEdges;
            r.discontinuities += std::max(d0, d1) > 1e-12;
            r.worstJump = std::max(r.worstJump, std::max(d0, d1));
        }
    }
    int at = 0;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        auto const& hull = hulls.at(island[t.ancestor[f]]);
        for (int k = 0; k < L.faceSizes[f]; ++k)
            r.outside = std::max(r.outside, OutsideHull(hull, CornerValue(values, L, at, k)));
        at += L.faceSizes[f];
    }
    return r;
}

/// Control values of each island, as convex hulls.
std::map<int, std::vector<std::array<double, 2>>> IslandHulls(ControlMesh const& m,
                                                              std::vector<int> const& island) {
    std::map<int, std::vector<std::array<double, 2>>> pts;
    FVarChannel const& ch = m.fvarChannels[0];
    int at = 0;
    for (int f = 0; f < m.GetNumFaces(); ++f) {
        for (int k = 0; k < m.faceSizes[f]; ++k) {
            int v = ch.valueIndices[at + k];
            pts[island[f]].push_back({ch.values[2 * v], ch.values[2 * v + 1]});
        }
        at += m.faceSizes[f];
    }
    for (auto& p : pts)
        p.second = ConvexHull(p.second);
    return pts;
}

/// Far's positions and channel-0 values, levels 0 .. level, of Far's own
/// multi-level refiner \p r of \p m.
void FarLevels(Far::TopologyRefiner const& r, ControlMesh const& m, int level,
               std::vector<std::vector<double>>& pos, std::vector<std::vector<double>>& uv) {
    pos.assign(1, m.positions);
    uv.assign(1, m.fvarChannels[0].values);
    std::vector<Point3> p(m.numVertices);
    for (int v = 0; v < m.numVertices; ++v)
        for (int c = 0; c < 3; ++c)
            p[v].p[c] = m.positions[3 * v + c];
    Far::PrimvarRefinerReal<double> pr(r);
    for (int l = 1; l <= level; ++l) {
        std::vector<Point3> q(r.GetLevel(l).GetNumVertices());
        pr.Interpolate(l, p, q);
        p.swap(q);
        std::vector<double> flat(3 * p.size());
        for (size_t v = 0; v < p.size(); ++v)
            for (int c = 0; c < 3; ++c)
                flat[3 * v + c] = p[v].p[c];
        pos.push_back(std::move(flat));
        uv.push_back(FarValues(r, m, l));
    }
}

/// What the comparison with Far away from the poles found at one level.
struct AwayResult {
    int comparedFaces = 0, taintedFaces = 0;
    int cornerMismatch = 0;  // compared corners whose positions differ (a bad map)
    double maxValueError = 0.0, maxPositionError = 0.0;
};

/// Level \p level of \p ours against Far's own refinement on the untainted faces.
AwayResult CompareAway(PolarRefiner const& ours, ControlMesh const& m, LevelTrack const& t,
                       int level, Far::TopologyRefiner const& far,
                       std::vector<double> const& farPos, std::vector<double> const& farUV) {
    AwayResult r;
    internal::PolarLevel const& L = ours.GetLevelData(level);
    std::vector<double> pos = RefinePositions(ours, m.positions, level);
    std::vector<double> uv = RefineFaceVarying(ours, 0, level);
    Far::TopologyLevel const& FL = far.GetLevel(level);
    int at = 0;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        int n = L.faceSizes[f];
        if (t.tainted[f]) {
            ++r.taintedFaces;
            at += n;
            continue;
        }
        ++r.comparedFaces;
        auto fv = FL.GetFaceVertices(t.farFace[f]);
        auto fval = FL.GetFaceFVarValues(t.farFace[f], 0);
        for (int k = 0; k < n; ++k) {
            double pe = 0.0, ue = 0.0;
            for (int c = 0; c < 3; ++c)
                pe = std::max(
                    pe, std::fabs(pos[3 * L.faceVertices[at + k] + c] - farPos[3 * fv[k] + c]));
            for (int c = 0; c < 2; ++c)
                ue = std::max(ue, std::fabs(uv[2 * L.fvar[0].valueIndices[at + k] + c] -
                                            farUV[2 * fval[k] + c]));
            r.cornerMismatch += pe > 1e-9;
            r.maxPositionError = std::max(r.maxPositionError, pe);
            r.maxValueError = std::max(r.maxValueError, ue);
        }
        at += n;
    }
    return r;
}

/// The values at vertex \p pole of Far's level \p L (sorted (u, v)).
std::vector<std::array<double, 2>> PoleValuesFar(Far::TopologyLevel const& L,
                                                 std::vector<double> const& uv, int pole) {
    std::set<int> ids;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        auto fv = L.GetFaceVertices(f);
        auto fval = L.GetFaceFVarValues(f, 0);
        for (int k = 0; k < fv.size(); ++k)
            if (fv[k] == pole)
                ids.insert(fval[k]);
    }
    std::vector<std::array<double, 2>> out;
    for (int i : ids)
        out.push_back({uv[2 * i], uv[2 * i + 1]});
    std::sort(out.begin(), out.end());
    return out;
}
/// The values at vertex \p pole of far_polar's level \p L (sorted (u, v)).
std::vector<std::array<double, 2>> PoleValuesOurs(internal::PolarLevel const& L,
                                                  std::vector<double> const& uv, int pole) {
    std::set<int> ids;
    for (size_t i = 0; i < L.faceVertices.size(); ++i)
        if (L.faceVertices[i] == pole)
            ids.insert(L.fvar[0].valueIndices[i]);
    std::vector<std::array<double, 2>> out;
    for (int i : ids)
        out.push_back({uv[2 * i], uv[2 * i + 1]});
    std::sort(out.begin(), out.end());
    return out;
}

/// \p x in %.3g, for RecordProperty.
std::string Fmt(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", x);
    return b;
}

char const* ModeName(FVarMode mode) {
    switch (mode) {
        case Sdc::Options::FVAR_LINEAR_NONE:
            return "NONE";
        case Sdc::Options::FVAR_LINEAR_CORNERS_ONLY:
            return "CORNERS_ONLY";
        case Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1:
            return "CORNERS_PLUS1";
        case Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2:
            return "CORNERS_PLUS2";
        case Sdc::Options::FVAR_LINEAR_BOUNDARIES:
            return "BOUNDARIES";
        default:
            return "ALL";
    }
}

}  // namespace

TEST(FaceVaryingSeams, GeneratedLayoutsHaveTheirIslandsAndSeamPoles) {
    struct Case {
        ControlMesh mesh;
        size_t islands;
    };
    for (Case const& c :
         {Case{UvSphere(8, 6), 1}, Case{UvCylinder(8, 4), 3}, Case{GlobeWithUVs(), 1}}) {
        ControlMesh m = c.mesh;
        m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_NONE);
        ASSERT_NO_THROW(ValidateControlMesh(m)) << m.name;
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 2) << m.name;
        EXPECT_TRUE(r.GetLevelData(0).fvar[0].configs.empty())
            << m.name << ": a seam at every pole";
        std::vector<LevelTrack> t = TrackLevels(r, nullptr, 0);
        std::vector<int> island = Islands(m, t[0].seams);
        EXPECT_EQ(std::set<int>(island.begin(), island.end()).size(), c.islands) << m.name;
        for (double x : m.fvarChannels[0].values) {
            EXPECT_GE(x, 0.0) << m.name;
            EXPECT_LE(x, 1.0) << m.name;
        }
    }
    // The sphere: n spokes at each pole, and the u-seam's bands - 2 quad edges
    // plus its two spokes already counted.
    ControlMesh s = UvSphere(8, 6);
    PolarRefiner r(s);
    EXPECT_EQ(TrackLevels(r, nullptr, 0)[0].seams.size(), 2u * 8 + 4);
}

// Every level 1..4 in every mode: the seams of the control mesh stay seams
// (their two sides keep different values), every other edge is continuous,
// and every value lies in the convex hull of its own island's control values.
TEST(FaceVaryingSeams, UvSphereAndCylinderKeepSeamsContinuityAndHullsAtLevels1To4) {
    for (ControlMesh const& base :
         {UvSphere(8, 6), UvCylinder(8, 4), Jittered(UvSphere(8, 6), 0.01),
          Jittered(UvCylinder(8, 4), 0.01)}) {
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            ASSERT_EQ(r.GetNumPoles(), 2) << m.name;
            r.RefineUniform(4);
            std::vector<LevelTrack> t = TrackLevels(r, nullptr, 4);
            std::vector<int> island = Islands(m, t[0].seams);
            auto hulls = IslandHulls(m, island);
            SeamResult worst;
            for (int level = 1; level <= 4; ++level) {
                SCOPED_TRACE(m.name + " mode " + ModeName(mode) + " level " +
                             std::to_string(level));
                SeamResult s = CheckSeams(r.GetLevelData(level), t[level],
                                          RefineFaceVarying(r, 0, level), island, hulls);
                EXPECT_EQ(s.seamEdges, (1 << level) * (int)t[0].seams.size());
                EXPECT_EQ(s.brokenSeams, 0);
                EXPECT_GT(s.smoothEdges, 0);
                EXPECT_EQ(s.discontinuities, 0) << "largest jump " << s.worstJump;
                EXPECT_LE(s.outside, 1e-12);
                worst.worstJump = std::max(worst.worstJump, s.worstJump);
                worst.outside = std::max(worst.outside, s.outside);
            }
            RecordProperty(m.name + "_" + ModeName(mode) + "_jump", Fmt(worst.worstJump));
            RecordProperty(m.name + "_" + ModeName(mode) + "_outside", Fmt(worst.outside));
        }
    }
}

namespace {

/// In \p expected (level m+1 values from Far's rules on the rebuild \p R of
/// level \p m): the values of every seam pole's fan as docs/face-varying.md states the
/// rule -- each fan triangle's own values P (pole), A, B (its 1-link corners)
/// give the child pole P, the spoke children (P + A) / 2 and (P + B) / 2, the
/// face child (2 P + A + B) / 4 -- except in FVAR_LINEAR_ALL. Returns how many
/// values were set.
int LinearSeamFans(internal::PolarLevel const& cur, Far::TopologyRefiner const& R, FVarMode mode,
                   std::vector<double> const& here, std::vector<double>& expected) {
    if (mode == Sdc::Options::FVAR_LINEAR_ALL)
        return 0;
    Far::TopologyLevel const& R0 = R.GetLevel(0);
    Far::TopologyLevel const& R1 = R.GetLevel(1);
    std::set<int> done;
    for (PolarConfig const& c : cur.poles) {
        int n = c.GetValence();
        for (int h = 0; h < n; ++h) {
            int f = c.fanFaces[h];
            auto fv = R0.GetFaceVertices(f);
            auto fval = R0.GetFaceFVarValues(f, 0);
            auto at = [&](int v) {
                return fval[(int)(std::find(fv.begin(), fv.end(), v) - fv.begin())];
            };
            int P = at(c.pole), A = at(c.link1[h]), B = at(c.link1[(h + 1) % n]);
            int eA = R0.GetEdgeChildVertex(R0.FindEdge(c.pole, c.link1[h]));
            int eB = R0.GetEdgeChildVertex(R0.FindEdge(c.pole, c.link1[(h + 1) % n]));
            int pole1 = R0.GetVertexChildVertex(c.pole), face1 = R0.GetFaceChildVertex(f);
            for (int g : R0.GetFaceChildFaces(f)) {
                auto gv = R1.GetFaceVertices(g);
                auto gval = R1.GetFaceFVarValues(g, 0);
                for (int k = 0; k < gv.size(); ++k) {
                    double wp, wa, wb;
                    if (gv[k] == pole1)
                        wp = 1.0, wa = 0.0, wb = 0.0;
                    else if (gv[k] == eA)
                        wp = 0.5, wa = 0.5, wb = 0.0;
                    else if (gv[k] == eB)
                        wp = 0.5, wa = 0.0, wb = 0.5;
                    else if (gv[k] == face1)
                        wp = 0.5, wa = 0.25, wb = 0.25;
                    else
                        continue;
                    int t = gval[k];
                    done.insert(t);
                    for (int d = 0; d < 2; ++d)
                        expected[2 * t + d] =
                            wp * here[2 * P + d] + wa * here[2 * A + d] + wb * here[2 * B + d];
                }
            }
        }
    }
    return (int)done.size();
}

}  // namespace

// The rule at a seam pole and at a cap whose rim is a seam, as docs/face-varying.md
// states it: each level is Far's own face-varying refinement of the level
// before on the C^2PS topology (split fan triangles, doubled valence), values
// and value topology alike -- except the values of every seam pole's fan,
// which its triangles refine linearly from their own values (not in ALL).
TEST(FaceVaryingSeams, SeamPoleFansAreLinearAndTheRestFarsRulesOnThePolarTopology) {
    for (ControlMesh const& base : {UvSphere(8, 6), UvCylinder(8, 4), GlobeWithUVs()}) {
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            r.RefineUniform(4);
            double worst = 0.0;
            for (int level = 0; level < 4; ++level) {
                SCOPED_TRACE(m.name + " mode " + ModeName(mode) + " level " +
                             std::to_string(level + 1));
                internal::PolarLevel const& cur = r.GetLevelData(level);
                internal::PolarLevel const& next = r.GetLevelData(level + 1);
                ASSERT_TRUE(cur.fvar[0].configs.empty());
                auto R = RebuildWithValues(cur, m.sdcOptions);
                ASSERT_TRUE(R);
                ASSERT_EQ(R->GetLevel(1).GetNumFVarValues(0), next.fvar[0].numValues);
                std::vector<double> here = RefineFaceVarying(r, 0, level);
                std::vector<UV> src(cur.fvar[0].numValues), dst(next.fvar[0].numValues);
                for (size_t i = 0; i < src.size(); ++i)
                    src[i] = UV{{here[2 * i], here[2 * i + 1]}};
                Far::PrimvarRefinerReal<double> pr(*R);
                pr.InterpolateFaceVarying(1, src, dst, 0);
                std::vector<double> farNext(2 * dst.size());
                for (size_t i = 0; i < dst.size(); ++i)
                    for (int c = 0; c < 2; ++c)
                        farNext[2 * i + c] = dst[i].v[c];
                // The seam poles' fans: linear in their own triangles.
                int linear = LinearSeamFans(cur, *R, mode, here, farNext);
                if (mode == Sdc::Options::FVAR_LINEAR_ALL)
                    EXPECT_EQ(linear, 0);
                else
                    EXPECT_GE(linear, 4 * cur.poles[0].GetValence());
                double d = MaxDiff(RefineFaceVarying(r, 0, level + 1), farNext);
                EXPECT_LE(d, 1e-12);
                worst = std::max(worst, d);
                // Faces Far did not split have Far's value indices.
                Far::TopologyLevel const& R1 = R->GetLevel(1);
                int k = 0, at = 0, mismatched = 0;
                for (int f = 0; f < R1.GetNumFaces(); ++f) {
                    auto fval = R1.GetFaceFVarValues(f, 0);
                    if (next.faceSizes[k] != fval.size()) {
                        at += next.faceSizes[k] + next.faceSizes[k + 1];
                        k += 2;
                        continue;
                    }
                    for (int i = 0; i < fval.size(); ++i)
                        mismatched += next.fvar[0].valueIndices[at + i] != fval[i];
                    at += next.faceSizes[k++];
                }
                EXPECT_EQ(mismatched, 0);
            }
            RecordProperty(m.name + "_" + ModeName(mode), Fmt(worst));
        }
    }
}

// At a UV sphere's (and the globe's) seam poles every fan triangle keeps a
// value of its own, and it stays the control value at every level in every
// mode: equal to Far's own multi-level refinement (where the sector stays one
// face) in every mode but NONE, where Far's own moves it by the smooth
// boundary rule (3/4 P + 1/8 (L_h + L_h+1): v = 1 - 1 / (4 bands) at level 1).
TEST(FaceVaryingSeams, SeamPoleValuesStayTheControlValuesInEveryMode) {
    for (ControlMesh const& base :
         {UvSphere(8, 6), GlobeWithUVs(), Jittered(UvSphere(8, 6), 0.01)}) {
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            r.RefineUniform(4);
            auto far = FarWithUVs(m, 4);
            ASSERT_TRUE(far);
            std::vector<std::array<double, 2>> control = PoleValuesOurs(
                r.GetLevelData(0), m.fvarChannels[0].values, r.GetLevelData(0).poles[0].pole);
            int farPole = r.GetLevelData(0).poles[0].pole;
            double worst = 0.0, moved = 0.0;
            for (int level = 1; level <= 4; ++level) {
                SCOPED_TRACE(m.name + " mode " + ModeName(mode) + " level " +
                             std::to_string(level));
                farPole = far->GetLevel(level - 1).GetVertexChildVertex(farPole);
                auto theirs =
                    PoleValuesFar(far->GetLevel(level), FarValues(*far, m, level), farPole);
                auto mine = PoleValuesOurs(r.GetLevelData(level), RefineFaceVarying(r, 0, level),
                                           r.GetLevelData(level).poles[0].pole);
                ASSERT_EQ(mine.size(), control.size());
                ASSERT_EQ(theirs.size(), control.size());
                for (size_t i = 0; i < mine.size(); ++i)
                    for (int c = 0; c < 2; ++c) {
                        worst = std::max(worst, std::fabs(mine[i][c] - theirs[i][c]));
                        moved = std::max(moved, std::fabs(mine[i][c] - control[i][c]));
                        if (mode != Sdc::Options::FVAR_LINEAR_NONE) {
                            EXPECT_NEAR(mine[i][c], theirs[i][c], 1e-12);
                        }
                    }
                if (m.name == "uvsphere8x6" && level == 1 &&
                    mode == Sdc::Options::FVAR_LINEAR_NONE) {
                    for (auto const& v : theirs) {
                        EXPECT_NEAR(v[1], 1.0 - 1.0 / 24.0, 1e-12);
                    }
                }
            }
            EXPECT_EQ(moved, 0.0);
            RecordProperty(m.name + "_" + ModeName(mode), Fmt(worst) + " moved " + Fmt(moved));
        }
    }
}

// A pole with two values: the dome's first fan triangle has a pole value of
// its own (a corner: one face), the other n-1 triangles share one. In every
// mode both values stay the control values at levels 1-4 (each fan triangle
// keeps its own pole value); Far's own multi-level refinement keeps them too
// where it makes them corners (CORNERS_PLUS2: both, as its
// sharpenBothIfOneCorner; BOUNDARIES, ALL), not in NONE.
TEST(FaceVaryingSeams, TwoValuedSeamPoleValuesStayTheControlValuesInEveryMode) {
    ControlMesh base = Dome(7, 6);
    base.name = "dome7_slice";
    FVarChannel& uv = base.fvarChannels[0];
    uv.values.insert(uv.values.end(), {0.1, 0.05});
    int corner = uv.numValues++;
    ASSERT_EQ(base.faceVertices[0], 0);  // fan triangle 0's first corner is the pole
    uv.valueIndices[0] = corner;
    for (FVarMode mode : AllModes()) {
        ControlMesh m = base;
        m.sdcOptions.SetFVarLinearInterpolation(mode);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 1);
        EXPECT_TRUE(r.GetLevelData(0).fvar[0].configs.empty());
        r.RefineUniform(4);
        auto far = FarWithUVs(m, 4);
        ASSERT_TRUE(far);
        int farPole = 0;
        double worst = 0.0, cornerMoved = 0.0, otherMoved = 0.0;
        for (int level = 1; level <= 4; ++level) {
            SCOPED_TRACE(std::string("mode ") + ModeName(mode) + " level " + std::to_string(level));
            farPole = far->GetLevel(level - 1).GetVertexChildVertex(farPole);
            auto theirs = PoleValuesFar(far->GetLevel(level), FarValues(*far, m, level), farPole);
            std::vector<double> values = RefineFaceVarying(r, 0, level);
            internal::PolarLevel const& L = r.GetLevelData(level);
            auto mine = PoleValuesOurs(L, values, L.poles[0].pole);
            ASSERT_EQ(mine.size(), 2u);
            ASSERT_EQ(theirs.size(), 2u);
            for (size_t i = 0; i < 2; ++i)
                for (int c = 0; c < 2; ++c)
                    worst = std::max(worst, std::fabs(mine[i][c] - theirs[i][c]));
            // The corner value: face 0 is the child of fan triangle 0 at its
            // pole corner (Far lists a face's children in corner order).
            ASSERT_EQ(L.faceVertices[0], L.poles[0].pole);
            int t = L.fvar[0].valueIndices[0];
            cornerMoved =
                std::max(cornerMoved, std::hypot(values[2 * t] - 0.1, values[2 * t + 1] - 0.05));
            // The shared value: the dome's pole at (x, y) = (0, 0).
            for (auto const& v : mine)
                if (std::hypot(v[0] - 0.1, v[1] - 0.05) > 1e-9)
                    otherMoved = std::max(otherMoved, std::hypot(v[0], v[1]));
        }
        EXPECT_EQ(cornerMoved, 0.0) << ModeName(mode);
        EXPECT_EQ(otherMoved, 0.0) << ModeName(mode);
        if (mode == Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2 ||
            mode == Sdc::Options::FVAR_LINEAR_BOUNDARIES || mode == Sdc::Options::FVAR_LINEAR_ALL) {
            EXPECT_LE(worst, 1e-12) << ModeName(mode);
        }
        RecordProperty(ModeName(mode), Fmt(worst) + " corner moved " + Fmt(cornerMoved));
    }
}

namespace {

/// Sorted values of channel 0 at each (vertex, island) of a level, from its
/// faces' corners; \p island gives each face's island.
using SideValues = std::map<std::pair<int, int>, std::vector<std::array<double, 2>>>;

void AddSide(SideValues& out, int v, int island, double const* uv) {
    auto& list = out[{v, island}];
    std::array<double, 2> x = {uv[0], uv[1]};
    for (auto const& y : list)
        if (y == x)
            return;
    list.push_back(x);
    std::sort(list.begin(), list.end());
}

}  // namespace

// The cylinder's seams are closed curves bounding its islands (the caps' rims,
// the strip's rims and u-seam), refined by Far's boundary rules in value space:
// every value on them, on either side, equals Far's own multi-level
// refinement in every mode, though C^2PS moves the rims' positions. In NONE to
// CORNERS_PLUS2 the caps' rim values are pulled inwards as a B-spline
// boundary, in BOUNDARIES and ALL they stay on the control rim polygon.
TEST(FaceVaryingSeams, CylinderSeamValuesEqualFarsOwnRefinementInEveryMode) {
    for (ControlMesh const& base : {UvCylinder(8, 4), Jittered(UvCylinder(8, 4), 0.01)})
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            r.RefineUniform(4);
            auto far = FarWithUVs(m, 4);
            ASSERT_TRUE(far);
            std::vector<LevelTrack> t = TrackLevels(r, nullptr, 4);
            std::vector<int> island = Islands(m, t[0].seams);
            std::unordered_map<int, int> vmap;  // our seam vertex -> Far's vertex
            for (long long key : t[0].seams) {
                vmap[(int)(key >> 32)] = (int)(key >> 32);
                vmap[(int)(key & 0xffffffff)] = (int)(key & 0xffffffff);
            }
            std::vector<int> farAncestor(m.GetNumFaces());
            for (int f = 0; f < m.GetNumFaces(); ++f)
                farAncestor[f] = f;
            double worst = 0.0, rimMoved = 0.0;
            int compared = 0;
            for (int level = 1; level <= 4; ++level) {
                SCOPED_TRACE(m.name + " mode " + ModeName(mode) + " level " +
                             std::to_string(level));
                auto R = RebuildWithValues(r.GetLevelData(level - 1), m.sdcOptions);
                ASSERT_TRUE(R);
                Far::TopologyLevel const& R0 = R->GetLevel(0);
                Far::TopologyLevel const& F0 = far->GetLevel(level - 1);
                Far::TopologyLevel const& F1 = far->GetLevel(level);
                std::unordered_map<int, int> vmap1;
                for (long long key : t[level - 1].seams) {
                    int a = (int)(key >> 32), b = (int)(key & 0xffffffff);
                    int e = R0.FindEdge(a, b), fe = F0.FindEdge(vmap.at(a), vmap.at(b));
                    ASSERT_TRUE(e >= 0 && fe >= 0);
                    vmap1[R0.GetEdgeChildVertex(e)] = F0.GetEdgeChildVertex(fe);
                    vmap1[R0.GetVertexChildVertex(a)] = F0.GetVertexChildVertex(vmap.at(a));
                    vmap1[R0.GetVertexChildVertex(b)] = F0.GetVertexChildVertex(vmap.at(b));
                }
                vmap.swap(vmap1);
                std::vector<int> farAncestor1(F1.GetNumFaces());
                for (int f = 0; f < F1.GetNumFaces(); ++f)
                    farAncestor1[f] = farAncestor[F1.GetFaceParentFace(f)];
                farAncestor.swap(farAncestor1);
                // Far's values at the mapped vertices, per island.
                std::unordered_map<int, int> farToOurs;
                for (auto const& p : vmap)
                    farToOurs[p.second] = p.first;
                std::vector<double> farUV = FarValues(*far, m, level);
                SideValues theirs, mine;
                for (int f = 0; f < F1.GetNumFaces(); ++f) {
                    auto fv = F1.GetFaceVertices(f);
                    auto fval = F1.GetFaceFVarValues(f, 0);
                    for (int k = 0; k < fv.size(); ++k) {
                        auto it = farToOurs.find(fv[k]);
                        if (it != farToOurs.end())
                            AddSide(theirs, it->second, island[farAncestor[f]],
                                    &farUV[2 * fval[k]]);
                    }
                }
                internal::PolarLevel const& L = r.GetLevelData(level);
                std::vector<double> uv = RefineFaceVarying(r, 0, level);
                int at = 0;
                for (int f = 0; f < L.GetNumFaces(); ++f) {
                    for (int k = 0; k < L.faceSizes[f]; ++k)
                        if (vmap.count(L.faceVertices[at + k]))
                            AddSide(mine, L.faceVertices[at + k], island[t[level].ancestor[f]],
                                    CornerValue(uv, L, at, k));
                    at += L.faceSizes[f];
                }
                ASSERT_EQ(mine.size(), theirs.size());
                for (auto const& side : mine) {
                    auto const& other = theirs.at(side.first);
                    ASSERT_EQ(side.second.size(), other.size());
                    for (size_t i = 0; i < other.size(); ++i)
                        for (int c = 0; c < 2; ++c)
                            worst = std::max(worst, std::fabs(side.second[i][c] - other[i][c]));
                    ++compared;
                    // A cap's rim: how far its values left the control rim circle
                    // (radius 0.2 about the cap's centre).
                    double cx = side.second[0][0] < 0.5 ? 0.25 : 0.75;
                    if (side.second[0][1] > 0.5)
                        for (auto const& x : side.second)
                            rimMoved = std::max(rimMoved, 0.2 * std::cos(M_PI / 8) -
                                                              std::hypot(x[0] - cx, x[1] - 0.75));
                }
            }
            EXPECT_LE(worst, 1e-12);
            EXPECT_GT(compared, 0);
            // Inside the rim polygon (apothem 0.2 cos(pi / 8)) or on it (the
            // layout without jitter).
            bool exactRim = m.name == "uvcylinder8x4";
            if (exactRim && (mode == Sdc::Options::FVAR_LINEAR_BOUNDARIES ||
                             mode == Sdc::Options::FVAR_LINEAR_ALL)) {
                EXPECT_LE(rimMoved, 1e-12);
            } else if (exactRim) {
                EXPECT_GT(rimMoved, 1e-3);
            }
            RecordProperty(m.name + "_" + ModeName(mode), Fmt(worst) + " sides " +
                                                              std::to_string(compared) +
                                                              " rim inwards " + Fmt(rimMoved));
        }
}

// Away from the poles (faces no C^2PS row and no polar topology reaches, see
// TrackLevels) the values are those of Far's own multi-level refinement of
// the same mesh, where the poles are plain Catmull-Clark vertices.
TEST(FaceVaryingSeams, UvSphereAndCylinderEqualFarAwayFromThePolesAtLevels1To4) {
    for (ControlMesh const& base : {UvSphere(8, 14), UvCylinder(8, 12)}) {
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            r.RefineUniform(4);
            auto far = FarWithUVs(m, 4);
            ASSERT_TRUE(far);
            std::vector<std::vector<double>> farPos, farUV;
            FarLevels(*far, m, 4, farPos, farUV);
            std::vector<LevelTrack> t = TrackLevels(r, far.get(), 4);
            double worst = 0.0;
            std::string counts;
            for (int level = 1; level <= 4; ++level) {
                SCOPED_TRACE(m.name + " mode " + ModeName(mode) + " level " +
                             std::to_string(level));
                AwayResult a =
                    CompareAway(r, m, t[level], level, *far, farPos[level], farUV[level]);
                EXPECT_GT(a.comparedFaces, 0);
                EXPECT_GT(a.taintedFaces, 0);
                EXPECT_EQ(a.cornerMismatch, 0) << "positions differ: " << a.maxPositionError;
                EXPECT_LE(a.maxValueError, 1e-12);
                worst = std::max(worst, a.maxValueError);
                counts += " " + std::to_string(a.comparedFaces) + "/" +
                          std::to_string(a.comparedFaces + a.taintedFaces);
            }
            RecordProperty(m.name + "_" + ModeName(mode), Fmt(worst) + " faces" + counts);
        }
    }
}

// The globe (data/globe.obj, UVs by spherical projection with a u-seam and a
// seam on every spoke) and the continuous dome: Far's values away from the poles.
TEST(FaceVaryingParity, GlobeAndDomeEqualFarAwayFromThePolesAtLevels1To3) {
    for (ControlMesh const& base : {GlobeWithUVs(), Dome(7, 9)}) {
        for (FVarMode mode : AllModes()) {
            ControlMesh m = base;
            m.sdcOptions.SetFVarLinearInterpolation(mode);
            PolarRefiner r(m);
            ASSERT_GE(r.GetNumPoles(), 1) << m.name;
            bool continuous = m.name.rfind("dome", 0) == 0 && mode != Sdc::Options::FVAR_LINEAR_ALL;
            EXPECT_EQ(r.GetLevelData(0).fvar[0].configs.size(), continuous ? 1u : 0u) << m.name;
            r.RefineUniform(3);
            auto far = FarWithUVs(m, 3);
            ASSERT_TRUE(far);
            std::vector<std::vector<double>> farPos, farUV;
            FarLevels(*far, m, 3, farPos, farUV);
            std::vector<LevelTrack> t = TrackLevels(r, far.get(), 3);
            double worst = 0.0;
            std::string counts;
            for (int level = 1; level <= 3; ++level) {
                SCOPED_TRACE(m.name + " mode " + ModeName(mode) + " level " +
                             std::to_string(level));
                AwayResult a =
                    CompareAway(r, m, t[level], level, *far, farPos[level], farUV[level]);
                EXPECT_GT(a.comparedFaces, 0);
                EXPECT_EQ(a.cornerMismatch, 0) << "positions differ: " << a.maxPositionError;
                EXPECT_LE(a.maxValueError, 1e-12);
                worst = std::max(worst, a.maxValueError);
                counts += " " + std::to_string(a.comparedFaces) + "/" +
                          std::to_string(a.comparedFaces + a.taintedFaces);
            }
            RecordProperty(m.name + "_" + ModeName(mode), Fmt(worst) + " faces" + counts);
        }
    }
}

// ---------------------------------------------------------------------------
// Face-varying and varying stencil tables.
// ---------------------------------------------------------------------------

namespace {

template <typename REAL>
struct Value {
    REAL v[3];
    void Clear() { v[0] = v[1] = v[2] = 0; }
    void AddWithWeight(Value const& s, REAL w) {
        for (int c = 0; c < 3; ++c)
            v[c] += w * s.v[c];
    }
};

/// A chain applied stage by stage with Far's own StencilTable::UpdateValues
/// on \p stride components per element (at most 3); returns the output range.
template <typename REAL>
std::vector<double> ApplyChainWithFar(PolarStencilChainReal<REAL> const& chain,
                                      std::vector<double> const& control, int stride) {
    std::vector<Value<REAL>> buffer(chain.bufferSize, Value<REAL>{{0, 0, 0}});
    for (int i = 0; i < chain.numControlVertices; ++i)
        for (int c = 0; c < stride; ++c)
            buffer[i].v[c] = (REAL)control[(size_t)stride * i + c];
    for (auto const& s : chain.stages)
        s.table->UpdateValues(buffer.data() + s.srcOffset, buffer.data() + s.dstOffset);
    std::vector<double> out;
    for (int i = 0; i < chain.numOutputVertices; ++i)
        for (int c = 0; c < stride; ++c)
            out.push_back(buffer[chain.outputOffset + i].v[c]);
    return out;
}

std::vector<StencilLayout> AllLayouts() {
    return {StencilLayout::Composed, StencilLayout::PerLevel, StencilLayout::Flattened};
}

char const* LayoutName(StencilLayout l) {
    return l == StencilLayout::Composed   ? "composed"
           : l == StencilLayout::PerLevel ? "per-level"
                                          : "flattened";
}

template <typename REAL>
double FaceVaryingChainError(PolarRefiner const& r, StencilLayout layout, int level) {
    typename PolarStencilTableFactoryReal<REAL>::Options o;
    o.layout = layout;
    o.interpolationMode = decltype(o)::Mode::INTERPOLATE_FACE_VARYING;
    o.fvarChannel = 0;
    o.level = level;
    auto chain = PolarStencilTableFactoryReal<REAL>::Create(r, o);
    EXPECT_EQ(chain.interpolationMode, decltype(o)::Mode::INTERPOLATE_FACE_VARYING);
    EXPECT_EQ(chain.numControlVertices, r.GetControlMesh().fvarChannels[0].numValues);
    EXPECT_EQ(chain.numOutputVertices, r.GetLevelData(level).fvar[0].numValues);
    std::vector<double> mine =
        ApplyChainWithFar(chain, r.GetControlMesh().fvarChannels[0].values, 2);
    double d = MaxDiff(mine, RefineFaceVarying(r, 0, level));
    // The chain's own Evaluate agrees with Far's UpdateValues.
    std::vector<REAL> control(r.GetControlMesh().fvarChannels[0].values.begin(),
                              r.GetControlMesh().fvarChannels[0].values.end());
    std::vector<REAL> own = chain.EvaluateOutput(control, 2);
    EXPECT_LE(MaxDiff(std::vector<double>(own.begin(), own.end()), mine),
              (std::is_same<REAL, float>::value ? 1e-5 : 1e-12));
    return d;
}

}  // namespace

// A continuous pole (the dome in FVAR_LINEAR_NONE: the channel's moments) and
// seam poles (the UV sphere in two modes): every layout reproduces
// RefineFaceVarying, in double and in float.
TEST(FaceVaryingStencils, EveryLayoutReproducesRefineFaceVaryingInDoubleAndFloat) {
    struct Case {
        ControlMesh mesh;
        FVarMode mode;
        bool continuous;
    };
    for (Case c : {Case{Dome(7, 5), Sdc::Options::FVAR_LINEAR_NONE, true},
                   Case{UvSphere(8, 6), Sdc::Options::FVAR_LINEAR_NONE, false},
                   Case{UvSphere(8, 6), Sdc::Options::FVAR_LINEAR_CORNERS_ONLY, false}}) {
        c.mesh.sdcOptions.SetFVarLinearInterpolation(c.mode);
        PolarRefiner r(c.mesh);
        ASSERT_EQ(r.GetLevelData(0).fvar[0].configs.empty(), !c.continuous) << c.mesh.name;
        r.RefineUniform(3);
        for (StencilLayout layout : AllLayouts()) {
            for (int level = 1; level <= 3; ++level) {
                SCOPED_TRACE(c.mesh.name + " " + LayoutName(layout) + " mode " + ModeName(c.mode) +
                             " level " + std::to_string(level));
                double d = FaceVaryingChainError<double>(r, layout, level);
                double f = FaceVaryingChainError<float>(r, layout, level);
                EXPECT_LE(d, 1e-12);
                EXPECT_LE(f, 1e-5);
                if (level == 3) {
                    RecordProperty(
                        c.mesh.name + "_" + ModeName(c.mode) + "_" + LayoutName(layout) + "_double",
                        Fmt(d));
                    RecordProperty(
                        c.mesh.name + "_" + ModeName(c.mode) + "_" + LayoutName(layout) + "_float",
                        Fmt(f));
                }
            }
        }
    }
}

// Without poles our levels are Far's own (numbered alike): the varying chain
// equals Far's StencilTableFactory INTERPOLATE_VARYING table on the same data.
TEST(FaceVaryingStencils, VaryingChainEqualsFarsVaryingTableWithoutPoles) {
    for (std::string name : {"catmark_edgecorner.obj", "catmark_nonquads.obj", "catmark_car.obj"}) {
        ControlMesh m = test::LoadShape(name);
        PolarRefiner::Options ro;
        ro.varying = true;
        PolarRefiner r(m, ro);
        ASSERT_EQ(r.GetNumPoles(), 0) << name;
        r.RefineUniform(3);
        auto far = test::FarRefiner(m, 3);
        ASSERT_TRUE(far);
        Far::StencilTableFactoryReal<double>::Options fo;
        fo.interpolationMode = Far::StencilTableFactoryReal<double>::INTERPOLATE_VARYING;
        fo.generateIntermediateLevels = false;
        fo.generateOffsets = true;
        fo.maxLevel = 3;
        std::unique_ptr<Far::StencilTableReal<double> const> ft(
            Far::StencilTableFactoryReal<double>::Create(*far, fo));
        ASSERT_EQ(ft->GetNumStencils(), r.GetLevelData(3).numVertices) << name;
        std::vector<double> theirs = test::ApplyTable(*ft, m.positions);
        // The positions as varying data.
        EXPECT_LE(MaxDiff(RefineVarying(r, m.positions, 3, 3), theirs), 1e-12) << name;
        for (StencilLayout layout : AllLayouts()) {
            PolarStencilTableFactoryReal<double>::Options o;
            o.layout = layout;
            o.interpolationMode = decltype(o)::Mode::INTERPOLATE_VARYING;
            auto chain = PolarStencilTableFactoryReal<double>::Create(r, o);
            double d = MaxDiff(ApplyChainWithFar(chain, m.positions, 3), theirs);
            EXPECT_LE(d, 1e-12) << name << " " << LayoutName(layout);
            PolarStencilTableFactory::Options of;
            of.layout = layout;
            of.interpolationMode = decltype(of)::Mode::INTERPOLATE_VARYING;
            auto fchain = PolarStencilTableFactory::Create(r, of);
            double scale = 1.0;
            for (double x : m.positions)
                scale = std::max(scale, std::fabs(x));
            double f = MaxDiff(ApplyChainWithFar(fchain, m.positions, 3), theirs);
            EXPECT_LE(f, 1e-5 * scale) << name << " " << LayoutName(layout);
            RecordProperty(name + "_" + LayoutName(layout), Fmt(d) + " " + Fmt(f));
        }
        // The varying table is not the vertex table (the check can fail).
        EXPECT_GT(MaxDiff(RefinePositions(r, m.positions, 3), theirs), 1e-3) << name;
    }
}

// With poles: Far's varying rule everywhere, the poles included. Every
// level-(m+1) vertex is the average of its parent face's vertices, the
// midpoint of its parent edge or its parent vertex (through the rebuild's
// parent-child relations); so a planar mesh's varying positions stay planar.
TEST(FaceVaryingStencils, VaryingOnPoledMeshesIsFarsLinearRule) {
    for (ControlMesh m : {UvSphere(8, 6), Dome(7, 5), test::PolarCap(6, 4, [](double r, double t) {
                              return 0.3 * r * std::cos(t) - 0.2 * r * std::sin(t) + 1.0;
                          })}) {
        PolarRefiner::Options ro;
        ro.varying = true;
        PolarRefiner r(m, ro);
        ASSERT_GE(r.GetNumPoles(), 1) << m.name;
        r.RefineUniform(3);
        // Data unlike any position: a fixed pseudo-random field.
        std::vector<double> data(3 * m.numVertices);
        for (size_t i = 0; i < data.size(); ++i)
            data[i] = std::sin(12.9898 * i + 78.233) * 43758.5453 -
                      std::floor(std::sin(12.9898 * i + 78.233) * 43758.5453);
        double worst = 0.0;
        for (int level = 0; level < 3; ++level) {
            std::vector<double> cur = RefineVarying(r, data, 3, level);
            std::vector<double> next = RefineVarying(r, data, 3, level + 1);
            auto R = RebuildWithValues(r.GetLevelData(level), m.sdcOptions);
            ASSERT_TRUE(R);
            Far::TopologyLevel const& R0 = R->GetLevel(0);
            ASSERT_EQ(R->GetLevel(1).GetNumVertices(), r.GetLevel(level + 1).GetNumVertices());
            auto check = [&](int child, std::vector<int> const& parents) {
                for (int c = 0; c < 3; ++c) {
                    double avg = 0.0;
                    for (int p : parents)
                        avg += cur[3 * p + c] / parents.size();
                    worst = std::max(worst, std::fabs(next[3 * child + c] - avg));
                }
            };
            for (int f = 0; f < R0.GetNumFaces(); ++f) {
                auto fv = R0.GetFaceVertices(f);
                check(R0.GetFaceChildVertex(f), std::vector<int>(fv.begin(), fv.end()));
            }
            for (int e = 0; e < R0.GetNumEdges(); ++e) {
                auto ev = R0.GetEdgeVertices(e);
                check(R0.GetEdgeChildVertex(e), {ev[0], ev[1]});
            }
            for (int v = 0; v < R0.GetNumVertices(); ++v)
                check(R0.GetVertexChildVertex(v), {v});
        }
        EXPECT_LE(worst, 1e-12) << m.name;
        RecordProperty(m.name + "_linear", Fmt(worst));
        // Every layout's varying chain equals RefineVarying.
        for (StencilLayout layout : AllLayouts()) {
            PolarStencilTableFactoryReal<double>::Options o;
            o.layout = layout;
            o.interpolationMode = decltype(o)::Mode::INTERPOLATE_VARYING;
            auto chain = PolarStencilTableFactoryReal<double>::Create(r, o);
            EXPECT_LE(MaxDiff(ApplyChainWithFar(chain, data, 3), RefineVarying(r, data, 3, 3)),
                      1e-12)
                << m.name << " " << LayoutName(layout);
        }
        // The tilted flat cap's varying positions stay on its plane, while
        // the C^2PS positions need not be linear there.
        if (m.name.rfind("cap", 0) == 0) {
            std::vector<double> p = RefineVarying(r, m.positions, 3, 3);
            double off = 0.0;
            for (size_t v = 0; v < p.size() / 3; ++v)
                off = std::max(
                    off, std::fabs(p[3 * v + 2] - (0.3 * p[3 * v] - 0.2 * p[3 * v + 1] + 1.0)));
            EXPECT_LE(off, 1e-12);
            RecordProperty("cap_plane", Fmt(off));
        }
    }
}

TEST(FaceVaryingStencils, BadRequestsAreErrorsNamingTheProblem) {
    ControlMesh m = UvSphere(8, 6);
    PolarRefiner r(m);
    r.RefineUniform(2);
    auto expectError = [&](PolarStencilTableFactoryReal<double>::Options const& o,
                           std::string const& what) {
        try {
            PolarStencilTableFactoryReal<double>::Create(r, o);
            ADD_FAILURE() << "no error for " << what;
        } catch (Error const& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    using Options = PolarStencilTableFactoryReal<double>::Options;
    Options o;
    o.interpolationMode = Options::Mode::INTERPOLATE_FACE_VARYING;
    o.fvarChannel = 1;
    expectError(o, "face-varying channel 1 does not exist (the mesh has 1)");
    o.fvarChannel = -1;
    expectError(o, "face-varying channel -1 does not exist");
    o.fvarChannel = 0;
    o.limitStencils = true;
    expectError(o, "limit stencils are made for vertex data only");
    o.interpolationMode = Options::Mode::INTERPOLATE_VARYING;
    o.limitStencils = false;
    expectError(o, "Options::varying");
    EXPECT_THROW(r.GetVaryingLevelOperator(0), Error);
    EXPECT_THROW(RefineVarying(r, m.positions, 3, 1), Error);
    // The same requests that are valid do build.
    o.interpolationMode = Options::Mode::INTERPOLATE_FACE_VARYING;
    EXPECT_NO_THROW(PolarStencilTableFactoryReal<double>::Create(r, o));
}
