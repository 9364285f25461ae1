//
// far_polar tests -- each refined level reaches Far with its full topology,
// derived from its parent's Far level (far_polar/src/farTopology.*):
//
// - where a face-list rebuild was right, the derived topology is the one Far
//   rebuilds from the face list, relation by relation and in the same order
//   (so every level is numbered and summed as before);
// - under a face that repeats a vertex, Far keeps two child edges between the
//   same two vertices that a face list merges: with the derived topology a
//   mesh with a pole and such a face equals Far's own multi-level refinement
//   away from the pole.
//
#include "farTopology.h"
#include "farLevel.h"
#include "farReference.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace far_polar;
using namespace far_polar::test;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

template <class A, class B>
bool sameArray(A const& a, B const& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

/// Every relation, local index, tag and face-varying value of two Far base
/// levels; the first difference, or "".
std::string compareLevels(Far::TopologyLevel const& a, Far::TopologyLevel const& b) {
    if (a.GetNumVertices() != b.GetNumVertices() || a.GetNumFaces() != b.GetNumFaces() ||
        a.GetNumEdges() != b.GetNumEdges())
        return "counts differ: edges " + std::to_string(a.GetNumEdges()) + " and " +
               std::to_string(b.GetNumEdges());
    for (int f = 0; f < a.GetNumFaces(); ++f) {
        if (!sameArray(a.GetFaceVertices(f), b.GetFaceVertices(f)) ||
            !sameArray(a.GetFaceEdges(f), b.GetFaceEdges(f)))
            return "face " + std::to_string(f);
        if (a.IsFaceHole(f) != b.IsFaceHole(f))
            return "hole of face " + std::to_string(f);
        for (int c = 0; c < a.GetNumFVarChannels(); ++c)
            if (!sameArray(a.GetFaceFVarValues(f, c), b.GetFaceFVarValues(f, c)))
                return "face-varying values of face " + std::to_string(f);
    }
    for (int e = 0; e < a.GetNumEdges(); ++e)
        if (!sameArray(a.GetEdgeVertices(e), b.GetEdgeVertices(e)) ||
            !sameArray(a.GetEdgeFaces(e), b.GetEdgeFaces(e)) ||
            !sameArray(a.GetEdgeFaceLocalIndices(e), b.GetEdgeFaceLocalIndices(e)) ||
            a.GetEdgeSharpness(e) != b.GetEdgeSharpness(e) ||
            a.IsEdgeNonManifold(e) != b.IsEdgeNonManifold(e) ||
            a.IsEdgeBoundary(e) != b.IsEdgeBoundary(e))
            return "edge " + std::to_string(e);
    for (int v = 0; v < a.GetNumVertices(); ++v)
        if (!sameArray(a.GetVertexFaces(v), b.GetVertexFaces(v)) ||
            !sameArray(a.GetVertexEdges(v), b.GetVertexEdges(v)) ||
            !sameArray(a.GetVertexFaceLocalIndices(v), b.GetVertexFaceLocalIndices(v)) ||
            !sameArray(a.GetVertexEdgeLocalIndices(v), b.GetVertexEdgeLocalIndices(v)) ||
            a.GetVertexSharpness(v) != b.GetVertexSharpness(v) ||
            a.GetVertexRule(v) != b.GetVertexRule(v) ||
            a.IsVertexNonManifold(v) != b.IsVertexNonManifold(v))
            return "vertex " + std::to_string(v);
    if (a.GetNumFVarChannels() != b.GetNumFVarChannels())
        return "face-varying channels";
    for (int c = 0; c < a.GetNumFVarChannels(); ++c)
        if (a.GetNumFVarValues(c) != b.GetNumFVarValues(c))
            return "face-varying value count";
    return "";
}

/// The tests' globe (testUtils.h), named for the messages.
ControlMesh globe(int n, int rings) {
    ControlMesh m = Globe(n, rings);
    m.name = "globe";
    return m;
}

/// Levels 1..L of \p mesh: each level's derived Far topology against Far's
/// own rebuild of its face list.
void expectDerivedEqualsRebuild(ControlMesh const& mesh, int L) {
    PolarRefiner r(mesh);
    ASSERT_GT(r.GetNumPoles(), 0) << mesh.name;
    for (int m = 1; m <= L; ++m) {
        r.RefineUniform(m);  // level m, then its own Far refiner below
        internal::PolarLevel const& level = r.GetLevelData(m);
        ASSERT_TRUE(level.farEdges) << mesh.name << " level " << m << ": no edges derived";
        std::string why;
        auto derived = internal::CreateFarRefinerFromEdges(level, mesh.sdcOptions, &why);
        ASSERT_TRUE(derived) << mesh.name << " level " << m << ": " << why;
        internal::PolarLevel faces = level;
        faces.farEdges.reset();
        auto rebuilt = internal::CreateFarRefiner(faces, mesh.sdcOptions, mesh.name);
        EXPECT_EQ(compareLevels(derived->GetLevel(0), rebuilt->GetLevel(0)), "")
            << mesh.name << " level " << m;
    }
}

TEST(FarTopology, DerivedLevelsEqualFarsFaceListRebuild) {
    for (char const* name :
         {"globe.obj", "catmark_pole64.obj", "finger_tips.obj", "cylinder_uv.obj", "globe_uv.obj",
          "dome_uv.obj", "mushroom.obj", "polar_cap_convex.obj", "cap_valence20.obj"})
        expectDerivedEqualsRebuild(ReadObj(DataPath(name)), 3);
}

TEST(FarTopology, DerivedLevelsEqualFarsFaceListRebuildWithCreasesAndHoles) {
    // The bishop: semi-sharp and sharp creases, three valence-24 poles.
    expectDerivedEqualsRebuild(ReadObj(DataPath("catmark_bishop.obj")), 2);
    // A globe with two hole faces and a corner between its poles.
    ControlMesh g = globe(12, 5);
    g.holeFaces = {2, 15};
    g.cornerVertices = {20};
    g.cornerSharpness = {2.5f};
    g.creaseVertexPairs = {30, 31};
    g.creaseSharpness = {1.5f};
    expectDerivedEqualsRebuild(g, 3);
}

/// \p b's faces (and vertices) appended to \p a's, moved by \p dx.
ControlMesh append(ControlMesh a, ControlMesh const& b, double dx) {
    int base = a.numVertices;
    for (int v = 0; v < b.numVertices; ++v)
        a.positions.insert(a.positions.end(), {b.positions[3 * v] + dx, b.positions[3 * v + 1],
                                               b.positions[3 * v + 2]});
    a.numVertices += b.numVertices;
    a.faceSizes.insert(a.faceSizes.end(), b.faceSizes.begin(), b.faceSizes.end());
    for (int v : b.faceVertices)
        a.faceVertices.push_back(base + v);
    for (int v : b.creaseVertexPairs)
        a.creaseVertexPairs.push_back(base + v);
    a.creaseSharpness.insert(a.creaseSharpness.end(), b.creaseSharpness.begin(),
                             b.creaseSharpness.end());
    a.sdcOptions = b.sdcOptions;
    return a;
}

/// The points of \p pos with x above \p x0.
std::vector<double> pointsRightOf(std::vector<double> const& pos, double x0) {
    std::vector<double> out;
    for (size_t i = 0; i + 2 < pos.size(); i += 3)
        if (pos[i] > x0)
            out.insert(out.end(), pos.begin() + i, pos.begin() + i + 3);
    return out;
}

// A globe (two valence-10 poles) beside OpenSubdiv's catmark_nonman_edges,
// whose faces repeat a vertex (f 41 42 52 52: an edge from vertex 52 to
// itself). Far keeps the two child edges of such an edge, which join the same
// two vertices; a level rebuilt from its face list merges them (the vertex
// counts differ from level 2 on). Away from the poles -- on the second part --
// every level must be Far's own multi-level refinement.
TEST(FarTopology, PoleBesideAFaceThatRepeatsAVertexEqualsFarAtLevels1To3) {
    ControlMesh shape = LoadShape("catmark_nonman_edges.obj");
    ControlMesh mesh = append(globe(10, 6), shape, 100.0);
    mesh.name = "globe + catmark_nonman_edges";
    PolarRefiner ours(mesh);
    ASSERT_EQ(ours.GetNumPoles(), 2);
    ours.RefineUniform(3);
    FarResult far = FarRefine(mesh, 3);
    ASSERT_TRUE(far.refiner);
    // Far's refinement of the shape alone, as a check of the selection below.
    FarResult alone = FarRefine(shape, 3);
    ASSERT_TRUE(alone.refiner);
    double scale = 0.0;
    for (double x : mesh.positions)
        scale = std::max(scale, std::fabs(x));
    double const tol = 1e-12 * scale;
    for (int L = 1; L <= 3; ++L) {
        std::vector<double> mine = pointsRightOf(RefinePositions(ours, mesh.positions, L), 50.0);
        std::vector<double> theirs = pointsRightOf(far.positions[L], 50.0);
        EXPECT_EQ(theirs.size(), alone.positions[L].size()) << "level " << L;
        EXPECT_EQ(mine.size(), theirs.size()) << "level " << L << ": vertices of the second part";
        EXPECT_LE(PointSetDistance(mine, theirs), tol) << "level " << L;
        EXPECT_LE(PointSetDistance(theirs, mine), tol) << "level " << L;
    }
}

}  // namespace
