//
// far_polar tests -- drop-in parity with OpenSubdiv Far (issue 10): every
// catmark_* shape of OpenSubdiv's regression corpus refines as Far's own
// multi-level refinement with the same options (positions to 1e-12 in double,
// the same faces, the same holes), with --scheme catmark always and with
// C2PS where no pole is accepted; non-manifold meshes, Chaikin creasing and
// TRI_SUB_SMOOTH with a pole equal Far away from the pole.
//
// Far numbers the vertices of a multi-level refiner differently from the
// per-level rebuild (docs/far-parity.md), so the comparison goes through a vertex map
// built from the parent-child relations: level 0 is the identity; a child
// vertex of level m+1 maps to Far's child of the mapped face, edge or vertex.
// The rebuild's parent-child relations come from a Far refiner built here,
// independently, from the level's faces, carried sharpness and holes.
//
#include "farReference.h"
#include "far_polar/objIO.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/stencilIO.h"
#include "testUtils.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;
using namespace far_polar;

namespace {

int const kMaxLevel = 3;

/// A Far refiner of one far_polar level (its faces, carried sharpness and
/// holes), refined once: the parent-child relations of the rebuild.
std::unique_ptr<Far::TopologyRefiner> RebuildLevel(internal::PolarLevel const& lv,
                                                   Sdc::Options sdc) {
    std::vector<int> holes;
    for (size_t f = 0; f < lv.faceHole.size(); ++f)
        if (lv.faceHole[f])
            holes.push_back((int)f);
    auto r = test::FarRefinerFromArrays(lv.numVertices, lv.faceSizes, lv.faceVertices,
                                        lv.creaseVertexPairs, lv.creaseSharpness, lv.cornerVertices,
                                        lv.cornerSharpness, holes, sdc);
    if (r)
        r->RefineUniform(Far::TopologyRefiner::UniformOptions(1));
    return r;
}

/// What one comparison found, level by level.
struct ParityResult {
    int comparedVertices = 0;  ///< vertices compared with Far, all levels
    int taintedVertices = 0;   ///< vertices near a pole (C2PS rules), not compared
    double maxError = 0.0;     ///< largest coordinate difference to Far
};

/// Whether far_polar's level equals Far's level as it is: the previous map
/// is the identity and the face lists are identical.
bool IdentityLevel(std::vector<int> const& vmap, std::vector<int> const& fmap,
                   internal::PolarLevel const& next, Far::TopologyLevel const& F1) {
    for (size_t v = 0; v < vmap.size(); ++v)
        if (vmap[v] != (int)v)
            return false;
    for (size_t f = 0; f < fmap.size(); ++f)
        if (fmap[f] != (int)f)
            return false;
    if (next.numVertices != F1.GetNumVertices() || next.GetNumFaces() != F1.GetNumFaces())
        return false;
    size_t at = 0;
    for (int f = 0; f < next.GetNumFaces(); ++f) {
        auto fv = F1.GetFaceVertices(f);
        if (fv.size() != next.faceSizes[f])
            return false;
        for (int i = 0; i < fv.size(); ++i)
            if (fv[i] != next.faceVertices[at + i])
                return false;
        at += (size_t)fv.size();
    }
    return true;
}

/// The vertex and face maps of level m+1 from those of level m, through the
/// parent-child relations of a Far refiner rebuilt from far_polar's level m,
/// and the vertices C2PS taints (its rows, and every vertex depending on one).
bool MapThroughRebuild(ControlMesh const& mesh, internal::PolarLevel const& cur,
                       internal::PolarLevel const& next, Far::TopologyLevel const& F0,
                       std::vector<int> const& vmap, std::vector<int> const& fmap,
                       std::vector<uint8_t> const& tainted, std::vector<int>& vmap1,
                       std::vector<int>& fmap1, std::vector<uint8_t>& tainted1) {
    auto R = RebuildLevel(cur, mesh.sdcOptions);
    if (!R) {
        ADD_FAILURE() << "Far refused a level";
        return false;
    }
    Far::TopologyLevel const& R0 = R->GetLevel(0);
    Far::TopologyLevel const& R1 = R->GetLevel(1);
    if (R1.GetNumVertices() != next.numVertices) {
        ADD_FAILURE() << "the rebuild has " << R1.GetNumVertices() << " vertices, far_polar "
                      << next.numVertices;
        return false;
    }
    vmap1.assign(next.numVertices, -1);
    tainted1.assign(next.numVertices, 0);
    auto faceTainted = [&](int f) {
        if (fmap[f] < 0)
            return true;
        for (int v : R0.GetFaceVertices(f))
            if (tainted[v] || vmap[v] < 0)
                return true;
        return false;
    };
    for (int f = 0; f < R0.GetNumFaces(); ++f) {
        int c = R0.GetFaceChildVertex(f);
        vmap1[c] = fmap[f] >= 0 ? F0.GetFaceChildVertex(fmap[f]) : -1;
        tainted1[c] = faceTainted(f);
    }
    // Edges through the faces' corners (Far may hold two edges between the
    // same two vertices, so no lookup by end vertices).
    std::vector<int> emap(R0.GetNumEdges(), -1);
    for (int f = 0; f < R0.GetNumFaces(); ++f) {
        if (fmap[f] < 0)
            continue;
        auto re = R0.GetFaceEdges(f);
        auto fe = F0.GetFaceEdges(fmap[f]);
        for (int i = 0; i < re.size() && i < fe.size(); ++i)
            if (emap[re[i]] < 0)
                emap[re[i]] = fe[i];
    }
    for (int e = 0; e < R0.GetNumEdges(); ++e) {
        auto ev = R0.GetEdgeVertices(e);
        int c = R0.GetEdgeChildVertex(e);
        int fe = emap[e];
        vmap1[c] = fe >= 0 ? F0.GetEdgeChildVertex(fe) : -1;
        bool t = fe < 0 || tainted[ev[0]] || tainted[ev[1]];
        for (int f : R0.GetEdgeFaces(e))
            t = t || faceTainted(f);
        tainted1[c] = t;
    }
    for (int v = 0; v < R0.GetNumVertices(); ++v) {
        int c = R0.GetVertexChildVertex(v);
        vmap1[c] = vmap[v] >= 0 ? F0.GetVertexChildVertex(vmap[v]) : -1;
        bool t = tainted[v] || vmap[v] < 0;
        for (int f : R0.GetVertexFaces(v))
            t = t || faceTainted(f);
        tainted1[c] = t;
    }
    for (PolarConfig const& cfg : next.poles) {
        tainted1[cfg.pole] = 1;
        for (int q : cfg.link1)
            tainted1[q] = 1;
        for (int q : cfg.link2)
            tainted1[q] = 1;
    }
    // Faces: far_polar's level m+1 lists the rebuild's child faces in
    // order, a split fan-corner quad as two triangles (no Far face).
    fmap1.assign(next.GetNumFaces(), -1);
    int k = 0;
    for (int f = 0; f < R1.GetNumFaces() && k < next.GetNumFaces(); ++f) {
        bool split = next.faceSizes[k] != R1.GetFaceVertices(f).size();
        if (!split) {
            int p = R1.GetFaceParentFace(f);
            auto kids = R0.GetFaceChildFaces(p);
            int i = (int)(std::find(kids.begin(), kids.end(), f) - kids.begin());
            fmap1[k] = fmap[p] >= 0 ? F0.GetFaceChildFaces(fmap[p])[i] : -1;
        }
        k += split ? 2 : 1;
    }
    EXPECT_EQ(k, next.GetNumFaces()) << "face lists differ";

    return true;
}

/// Level m's positions, faces and holes against Far's through the maps.
void CheckLevel(PolarRefiner const& ours, ControlMesh const& mesh, int level,
                Far::TopologyLevel const& F1, std::vector<double> const& fpos,
                std::vector<int> const& vmap1, std::vector<int> const& fmap1,
                std::vector<uint8_t> const& tainted1, double tol, bool expectAll,
                ParityResult& out) {
    int const m = level - 1;
    internal::PolarLevel const& next = ours.GetLevelData(level);
    // Positions of every vertex that C2PS leaves alone.
    std::vector<double> pos = RefinePositions(ours, mesh.positions, m + 1);
    int mismatched = 0;
    for (int v = 0; v < next.numVertices; ++v) {
        if (tainted1[v]) {
            ++out.taintedVertices;
            continue;
        }
        if (vmap1[v] < 0) {
            ++mismatched;
            continue;
        }
        double err = 0.0;
        for (int c = 0; c < 3; ++c)
            err = std::max(err, std::fabs(pos[3 * v + c] - fpos[3 * vmap1[v] + c]));
        out.maxError = std::max(out.maxError, err);
        mismatched += err > tol;
        ++out.comparedVertices;
    }
    EXPECT_EQ(mismatched, 0) << "level " << m + 1 << ": " << mismatched
                             << " vertices differ from Far (largest error " << out.maxError << ")";
    // Faces and holes where Far has the face.
    int faceMismatch = 0, holeMismatch = 0;
    size_t at = 0;
    for (int g = 0; g < next.GetNumFaces(); ++g) {
        int n = next.faceSizes[g];
        if (fmap1[g] >= 0) {
            auto fv = F1.GetFaceVertices(fmap1[g]);
            bool same = fv.size() == n;
            for (int i = 0; same && i < n; ++i)
                same = vmap1[next.faceVertices[at + i]] == fv[i];
            faceMismatch += !same;
            holeMismatch += (next.faceHole[g] != 0) != F1.IsFaceHole(fmap1[g]);
        } else {
            EXPECT_FALSE(expectAll) << "level " << m + 1 << " face " << g << " has no Far face";
        }
        at += (size_t)n;
    }
    EXPECT_EQ(faceMismatch, 0) << "level " << m + 1 << ": faces differ from Far's";
    EXPECT_EQ(holeMismatch, 0) << "level " << m + 1 << ": hole tags differ from Far's";

    if (expectAll) {
        EXPECT_EQ(next.numVertices, F1.GetNumVertices()) << "level " << m + 1;
        EXPECT_EQ(next.GetNumFaces(), F1.GetNumFaces()) << "level " << m + 1;
        EXPECT_EQ(std::count(tainted1.begin(), tainted1.end(), 1), 0);
        std::vector<int> sorted(vmap1);
        std::sort(sorted.begin(), sorted.end());
        EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() &&
                    (sorted.empty() || sorted[0] >= 0))
            << "level " << m + 1 << ": the vertex map is not one-to-one";
        int farVisible = 0;
        for (int f = 0; f < F1.GetNumFaces(); ++f)
            farVisible += !F1.IsFaceHole(f);
        std::vector<int> vs, vv;
        GetVisibleFaces(next, vs, vv);
        EXPECT_EQ((int)vs.size(), farVisible) << "level " << m + 1 << ": visible faces";
    }
}

/// Compares far_polar's refinement of \p mesh with Far's, levels 1..maxLevel.
/// Vertices whose rows C2PS replaced (links 0-2 of a configuration) and every
/// vertex that depends on one ("tainted") are left out; everything else must
/// equal Far. With \p expectAll no vertex may be tainted and the levels must
/// equal Far's completely: same counts, a one-to-one vertex map, the same
/// faces in Far's corner order, the same holes.
ParityResult CompareWithFar(ControlMesh const& mesh, PolarRefiner::Options options, int maxLevel,
                            bool expectAll) {
    ParityResult out;
    test::FarResult far = test::FarRefine(mesh, maxLevel);
    if (!far.refiner) {
        ADD_FAILURE() << "Far refused the mesh";
        return out;
    }
    PolarRefiner ours(mesh, options);
    ours.RefineUniform(maxLevel);
    double scale = 1.0;
    for (double x : mesh.positions)
        scale = std::max(scale, std::fabs(x));
    double const tol = 1e-12 * scale;

    internal::PolarLevel const& base = ours.GetLevelData(0);
    std::vector<int> vmap(base.numVertices), fmap(base.GetNumFaces());
    for (int v = 0; v < base.numVertices; ++v)
        vmap[v] = v;
    for (int f = 0; f < base.GetNumFaces(); ++f) {
        fmap[f] = f;
        EXPECT_EQ(base.faceHole[f] != 0, far.refiner->GetLevel(0).IsFaceHole(f))
            << "level 0 face " << f;
    }
    std::vector<uint8_t> tainted(base.numVertices, 0);

    for (int m = 0; m < maxLevel; ++m) {
        internal::PolarLevel const& cur = ours.GetLevelData(m);
        internal::PolarLevel const& next = ours.GetLevelData(m + 1);
        Far::TopologyLevel const& F1 = far.refiner->GetLevel(m + 1);
        std::vector<int> vmap1, fmap1;
        std::vector<uint8_t> tainted1;
        if (IdentityLevel(vmap, fmap, next, F1)) {
            // far_polar's level is Far's own, numbered alike (a level without
            // configurations is read from Far's multi-level refiner).
            vmap1.resize(next.numVertices);
            fmap1.resize(next.GetNumFaces());
            for (int v = 0; v < next.numVertices; ++v)
                vmap1[v] = v;
            for (int f = 0; f < next.GetNumFaces(); ++f)
                fmap1[f] = f;
            tainted1.assign(next.numVertices, 0);
        } else if (!MapThroughRebuild(mesh, cur, next, far.refiner->GetLevel(m), vmap, fmap,
                                      tainted, vmap1, fmap1, tainted1)) {
            return out;
        }
        CheckLevel(ours, mesh, m + 1, F1, far.positions[m + 1], vmap1, fmap1, tainted1, tol,
                   expectAll, out);
        vmap.swap(vmap1);
        fmap.swap(fmap1);
        tainted.swap(tainted1);
    }
    return out;
}

std::vector<std::string> CorpusShapes() {
    std::vector<std::string> names;
    fs::path dir = fs::path(FAR_POLAR_SOURCE_DIR) / "tests/data/opensubdiv-shapes";
    for (auto const& e : fs::directory_iterator(dir)) {
        std::string name = e.path().filename().string();
        if (name.rfind("catmark_", 0) == 0 && e.path().extension() == ".obj")
            names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string ParamName(std::string s) {
    s = s.substr(0, s.size() - 4);
    for (char& ch : s)
        if (!std::isalnum((unsigned char)ch))
            ch = '_';
    return s;
}

class FarParity : public ::testing::TestWithParam<std::string> {};

TEST_P(FarParity, CatmarkSchemeEqualsFarAtLevels1To3) {
    ControlMesh mesh = test::LoadShape(GetParam());
    PolarRefiner::Options o;
    o.scheme = PolarRefiner::Scheme::Catmark;
    ParityResult r = CompareWithFar(mesh, o, kMaxLevel, true);
    EXPECT_GT(r.comparedVertices, 0);
}

// Without an accepted pole C2PS is Far; with poles, everything outside the
// polar regions (links 0-2 and what depends on them) is Far's.
TEST_P(FarParity, C2psEqualsFarAwayFromPoles) {
    ControlMesh mesh = test::LoadShape(GetParam());
    bool hasPoles = PolarRefiner(mesh).GetNumPoles() > 0;
    ParityResult r = CompareWithFar(mesh, PolarRefiner::Options(), kMaxLevel, !hasPoles);
    EXPECT_GT(r.comparedVertices, 0);
    if (hasPoles) {
        EXPECT_GT(r.taintedVertices, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, FarParity, ::testing::ValuesIn(CorpusShapes()),
                         [](auto const& info) { return ParamName(info.param); });

TEST(FarParityCorpus, HoldsEveryCatmarkShape) {
    EXPECT_EQ(CorpusShapes().size(), 87u);
}

// catmark_edgenone (VTX_BOUNDARY_NONE): Far leaves the faces at the boundary
// out of the surface by tagging them as holes; level 2 shows 208 faces.
TEST(FarParityHoles, BoundaryNoneLeavesBoundaryFacesOut) {
    ControlMesh mesh = test::LoadShape("catmark_edgenone.obj");
    EXPECT_EQ(mesh.sdcOptions.GetVtxBoundaryInterpolation(), Sdc::Options::VTX_BOUNDARY_NONE);
    PolarRefiner r(mesh);
    r.RefineUniform(2);
    std::vector<int> sizes, verts;
    GetVisibleFaces(r.GetLevelData(2), sizes, verts);
    test::FarResult far = test::FarRefine(mesh, 2);
    int farVisible = 0;
    for (int f = 0; f < far.refiner->GetLevel(2).GetNumFaces(); ++f)
        farVisible += !far.refiner->GetLevel(2).IsFaceHole(f);
    EXPECT_EQ((int)sizes.size(), farVisible);
    EXPECT_EQ((int)sizes.size(), 208);
    EXPECT_EQ(r.GetLevelData(2).GetNumFaces(), 576);
}

// t hole: the tagged faces and their children are holes at every level.
TEST(FarParityHoles, HoleTagsAreCarried) {
    ControlMesh mesh = test::LoadShape("catmark_hole_test2.obj");
    ASSERT_FALSE(mesh.holeFaces.empty());
    PolarRefiner r(mesh);
    r.RefineUniform(2);
    int holes = 0;
    for (uint8_t h : r.GetLevelData(2).faceHole)
        holes += h;
    EXPECT_EQ(holes, 16 * (int)mesh.holeFaces.size());
}

// The inputs once refused as bad (tests/data/nonmanifold/): Far's refinement.
TEST(FarParityNonManifold, OnceRefusedInputsEqualFar) {
    fs::path dir = fs::path(FAR_POLAR_SOURCE_DIR) / "tests/data/nonmanifold";
    int files = 0;
    for (auto const& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".obj")
            continue;
        SCOPED_TRACE(e.path().filename().string());
        ControlMesh mesh = ReadObj(e.path().string());
        CompareWithFar(mesh, PolarRefiner::Options(), kMaxLevel, true);
        ++files;
    }
    EXPECT_EQ(files, 5);
}

// Stencil files export the visible faces only (with their pole flags).
TEST(FarParityHoles, StencilFilesLeaveHoleFacesOut) {
    ControlMesh mesh = test::LoadShape("catmark_hole_test3.obj");
    PolarRefiner r(mesh);
    r.RefineUniform(2);
    StencilFileReal<double> file = CreateStencilFile<double>(r, 2);
    std::vector<int> sizes, verts;
    GetVisibleFaces(r.GetLevelData(2), sizes, verts);
    EXPECT_LT(sizes.size(), r.GetLevelData(2).faceSizes.size());
    EXPECT_EQ(file.faceSizes, sizes);
    EXPECT_EQ(file.faceVertices, verts);
    EXPECT_EQ(file.poleTriangle.size(), sizes.size());
    std::string path = testing::TempDir() + "/holes.fps";
    WriteStencils(path, file);  // checks the file as the reader does
    EXPECT_EQ(ReadStencils<double>(path).faceSizes, sizes);
    std::remove(path.c_str());
}

// --- built meshes: non-manifold parts next to a pole ----------------------------

int CountPoles(PolarRefiner const& r) {
    return r.GetNumPoles();
}

// A fin (two quads) glued on one equator edge of a globe: that edge is in
// four faces (non-manifold). The poles stay C2PS, the rest equals Far.
TEST(FarParityNonManifold, GlobeWithAFinKeepsItsPoles) {
    int const n = 12, rings = 7;
    ControlMesh m = test::Globe(n, rings);
    int a = 2 + 3 * n, b = a + 1;  // an edge of the middle ring
    int base = m.numVertices;
    for (int k = 0; k < 4; ++k) {
        double const* p = &m.positions[3 * (k < 2 ? a : b)];
        double s = 1.5 + 0.5 * (k % 2);
        m.positions.insert(m.positions.end(), {p[0] * s, p[1] * s, p[2] + 0.3 * (k % 2)});
    }
    m.numVertices += 4;
    // fin quads (a, b, b', a') on both sides: the edge a-b gets two more faces
    m.faceSizes.insert(m.faceSizes.end(), {4, 4});
    m.faceVertices.insert(m.faceVertices.end(),
                          {a, b, base + 2, base + 0, b, a, base + 1, base + 3});
    PolarRefiner r(m);
    EXPECT_EQ(CountPoles(r), 2);
    EXPECT_NE(DescribeNonManifold(r).find("non-manifold edge"), std::string::npos)
        << DescribeNonManifold(r);
    ParityResult res = CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, false);
    EXPECT_GT(res.comparedVertices, 100);
    EXPECT_GT(res.taintedVertices, 0);
    PolarRefiner::Options cat;
    cat.scheme = PolarRefiner::Scheme::Catmark;
    CompareWithFar(m, cat, kMaxLevel, true);
}

// A second globe touching the first at one equator vertex (the two share it:
// a bowtie vertex). All four poles are C2PS, the rest equals Far.
TEST(FarParityNonManifold, TwoGlobesTouchingAtAVertex) {
    int const n = 10, rings = 7;
    ControlMesh g1 = test::Globe(n, rings), g2 = test::Globe(n, rings, 2.0);
    int touch1 = 2 + 3 * n;          // (1, 0, 0) on the first globe's equator
    int touch2 = 2 + 3 * n + n / 2;  // (1, 0, 0) on the second one (angle pi)
    ControlMesh m = g1;
    std::vector<int> remap(g2.numVertices);
    for (int v = 0; v < g2.numVertices; ++v) {
        if (v == touch2) {
            remap[v] = touch1;
            continue;
        }
        remap[v] = m.numVertices++;
        m.positions.insert(m.positions.end(), g2.positions.begin() + 3 * v,
                           g2.positions.begin() + 3 * v + 3);
    }
    m.faceSizes.insert(m.faceSizes.end(), g2.faceSizes.begin(), g2.faceSizes.end());
    for (int v : g2.faceVertices)
        m.faceVertices.push_back(remap[v]);
    PolarRefiner r(m);
    EXPECT_EQ(CountPoles(r), 4);
    EXPECT_NE(DescribeNonManifold(r).find("1 non-manifold vertex"), std::string::npos)
        << DescribeNonManifold(r);
    ParityResult res = CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, false);
    EXPECT_GT(res.comparedVertices, 100);
    PolarRefiner::Options cat;
    cat.scheme = PolarRefiner::Scheme::Catmark;
    CompareWithFar(m, cat, kMaxLevel, true);
}

/// The verdict on control vertex \p v (empty when it was not examined).
std::string Verdict(PolarRefiner const& r, int v) {
    for (PoleCandidate const& c : r.GetCandidates())
        if (c.vertex == v)
            return c.accepted ? "accepted" : c.reason;
    return std::string();
}

bool EndsWith(std::string const& s, std::string const& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Detection accepts a configuration only where links 0-2 are manifold and no
// hole touches links 0-1; otherwise it says why, and Far refines the pole.
TEST(FarParityNonManifold, DetectionRejectsPolesTouchedByNonManifoldFeaturesOrHoles) {
    int const n = 8, rings = 7;
    auto ring = [n](int i, int j) { return 2 + (i - 1) * n + (j % n); };
    {
        // a fin on a rim edge of the south pole's 1-link (ring 1)
        ControlMesh m = test::Globe(n, rings);
        int a = ring(1, 0), b = ring(1, 1), base = m.numVertices;
        m.positions.insert(m.positions.end(), {0.5, -0.5, -2.0, 0.8, 0.3, -2.0});
        m.numVertices += 2;
        m.faceSizes.push_back(4);
        m.faceVertices.insert(m.faceVertices.end(), {a, b, base + 1, base});
        PolarRefiner r(m);
        std::string v = Verdict(r, 0);
        EXPECT_EQ(v.rfind("1-link vertex ", 0), 0u) << v;
        EXPECT_TRUE(EndsWith(v, " is non-manifold")) << v;
        EXPECT_EQ(Verdict(r, 1), "accepted");
        PolarRefiner::Options cat;
        cat.scheme = PolarRefiner::Scheme::Catmark;
        CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, false);
        CompareWithFar(m, cat, kMaxLevel, true);
    }
    {
        // the same fin on a 2-link edge (ring 2)
        ControlMesh m = test::Globe(n, rings);
        int a = ring(2, 0), b = ring(2, 1), base = m.numVertices;
        m.positions.insert(m.positions.end(), {0.5, -0.5, -2.0, 0.8, 0.3, -2.0});
        m.numVertices += 2;
        m.faceSizes.push_back(4);
        m.faceVertices.insert(m.faceVertices.end(), {a, b, base + 1, base});
        PolarRefiner r(m);
        std::string v = Verdict(r, 0);
        EXPECT_EQ(v.rfind("2-link vertex ", 0), 0u) << v;
        EXPECT_TRUE(EndsWith(v, " is non-manifold")) << v;
        EXPECT_EQ(Verdict(r, 1), "accepted");
    }
    {
        // a hole: a fan triangle of the south pole, a quad at the north 1-link
        ControlMesh m = test::Globe(n, rings);
        m.holeFaces = {0};  // (0, ring(1,1), ring(1,0))
        int northQuad = -1;
        size_t at = 0;
        for (int f = 0; f < m.GetNumFaces() && northQuad < 0; ++f) {
            if (m.faceSizes[f] == 4 && m.faceVertices[at + 2] == ring(rings, 1))
                northQuad = f;  // (ring(R-1,0), ring(R-1,1), ring(R,1), ring(R,0))
            at += (size_t)m.faceSizes[f];
        }
        ASSERT_GE(northQuad, 0);
        m.holeFaces.push_back(northQuad);
        PolarRefiner r(m);
        EXPECT_EQ(Verdict(r, 0), "a hole face is in the fan");
        std::string v = Verdict(r, 1);
        EXPECT_EQ(v.rfind("a hole face touches 1-link vertex ", 0), 0u) << v;
        PolarRefiner::Options cat;
        cat.scheme = PolarRefiner::Scheme::Catmark;
        CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, true);
        CompareWithFar(m, cat, kMaxLevel, true);
    }
}

// Hole faces away from the poles: the poles stay C2PS, the hole tags are
// carried through the per-level rebuild as Far carries them.
TEST(FarParityHoles, HolesAwayFromThePolesAreCarriedThroughTheRebuild) {
    int const n = 8, rings = 7;
    ControlMesh m = test::Globe(n, rings);
    size_t at = 0;
    for (int f = 0; f < m.GetNumFaces(); ++f) {
        if (m.faceSizes[f] == 4 && m.faceVertices[at] == 2 + 3 * n + 2)
            m.holeFaces.push_back(f);  // one quad of the ring-4 band
        at += (size_t)m.faceSizes[f];
    }
    ASSERT_EQ(m.holeFaces.size(), 1u);
    PolarRefiner r(m);
    EXPECT_EQ(r.GetNumPoles(), 2);
    ParityResult res = CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, false);
    EXPECT_GT(res.comparedVertices, 100);
    r.RefineUniform(3);
    int holes = 0;
    for (uint8_t h : r.GetLevelData(3).faceHole)
        holes += h;
    EXPECT_EQ(holes, 64);
}

// Chaikin's rule (child sharpness from the neighbouring edges' sharpness,
// carried by the rebuild) with a pole: equal to Far away from the poles, and
// different from the uniform rule (the option is not ignored).

// Options of the plain Catmull-Clark scheme.
PolarRefiner::Options CatmarkOptions() {
    PolarRefiner::Options o;
    o.scheme = PolarRefiner::Scheme::Catmark;
    return o;
}

// Largest coordinate difference between the level-L C2PS refinements of two
// meshes of the same topology (an option that matters changes it).
double SurfaceDifference(ControlMesh const& a, ControlMesh const& b, int level) {
    PolarRefiner ra(a), rb(b);
    ra.RefineUniform(level);
    rb.RefineUniform(level);
    return test::MaxAbsDiff(RefinePositions(ra, a.positions, level),
                            RefinePositions(rb, b.positions, level));
}

TEST(FarParityOptions, ChaikinWithAPoleEqualsFarAwayFromThePole) {
    int const n = 8, rings = 7;
    ControlMesh m = test::Globe(n, rings);
    // a semi-sharp crease loop along ring 4 with varying sharpness
    for (int j = 0; j < n; ++j) {
        m.creaseVertexPairs.insert(m.creaseVertexPairs.end(),
                                   {2 + 3 * n + j, 2 + 3 * n + (j + 1) % n});
        m.creaseSharpness.push_back(0.5f + 0.4f * j);
    }
    m.sdcOptions.SetCreasingMethod(Sdc::Options::CREASE_CHAIKIN);
    PolarRefiner r(m);
    EXPECT_EQ(CountPoles(r), 2);
    ParityResult res = CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, false);
    EXPECT_GT(res.comparedVertices, 100);
    CompareWithFar(m, CatmarkOptions(), kMaxLevel, true);
    // the creasing method matters here
    ControlMesh u = m;
    u.sdcOptions.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
    EXPECT_GT(SurfaceDifference(m, u, 3), 1e-6)
        << "Chaikin and uniform creasing gave the same surface";
}

// TRI_SUB_SMOOTH with a pole: the polar fans are C2PS, the other triangles
// (here a triangulated band) follow Far's smooth-triangle rule.
TEST(FarParityOptions, SmoothTrianglesWithAPoleEqualFarAwayFromThePole) {
    int const n = 8, rings = 7;
    ControlMesh g = test::Globe(n, rings);
    // split the quads of ring band 4-5 into triangles
    ControlMesh m = g;
    m.faceSizes.clear();
    m.faceVertices.clear();
    size_t at = 0;
    for (int s : g.faceSizes) {
        int const* v = &g.faceVertices[at];
        bool band = s == 4 && v[0] >= 2 + 3 * n && v[0] < 2 + 4 * n;
        if (band) {
            m.faceSizes.insert(m.faceSizes.end(), {3, 3});
            m.faceVertices.insert(m.faceVertices.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
        } else {
            m.faceSizes.push_back(s);
            m.faceVertices.insert(m.faceVertices.end(), v, v + s);
        }
        at += (size_t)s;
    }
    m.sdcOptions.SetTriangleSubdivision(Sdc::Options::TRI_SUB_SMOOTH);
    PolarRefiner r(m);
    EXPECT_EQ(CountPoles(r), 2);
    ParityResult res = CompareWithFar(m, PolarRefiner::Options(), kMaxLevel, false);
    EXPECT_GT(res.comparedVertices, 100);
    CompareWithFar(m, CatmarkOptions(), kMaxLevel, true);
    ControlMesh c = m;
    c.sdcOptions.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    EXPECT_GT(SurfaceDifference(m, c, 1), 1e-6)
        << "TRI_SUB_SMOOTH and TRI_SUB_CATMARK gave the same surface";
}

}  // namespace
