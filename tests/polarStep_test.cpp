//
// far_polar tests -- one refinement step (far_polar/src/polarStep.*): the
// sharpness it carries to the next level is the sharpness Far's own refined
// level holds (read there through Far's full topology), for both creasing
// methods, level after level.
//
#include "polarStep.h"
#include "farLevel.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace {

using namespace far_polar;
using namespace far_polar::test;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

using EdgeTags = std::map<std::pair<int, int>, float>;
using VertexTags = std::map<int, float>;

EdgeTags edgeTags(internal::PolarLevel const& L) {
    EdgeTags t;
    for (size_t i = 0; i < L.creaseSharpness.size(); ++i) {
        int a = L.creaseVertexPairs[2 * i], b = L.creaseVertexPairs[2 * i + 1];
        EXPECT_TRUE(t.emplace(std::minmax(a, b), L.creaseSharpness[i]).second)
            << "edge " << a << "-" << b << " carried twice";
    }
    return t;
}

VertexTags vertexTags(internal::PolarLevel const& L) {
    VertexTags t;
    for (size_t i = 0; i < L.cornerSharpness.size(); ++i)
        t.emplace(L.cornerVertices[i], L.cornerSharpness[i]);
    return t;
}

// The sharpness of Far's refined level 1, read from its full topology.
void farTags(Far::TopologyLevel const& L1, EdgeTags& edges, VertexTags& vertices) {
    for (int e = 0; e < L1.GetNumEdges(); ++e)
        if (L1.GetEdgeSharpness(e) > 0.0f) {
            auto ev = L1.GetEdgeVertices(e);
            edges.emplace(std::minmax(ev[0], ev[1]), L1.GetEdgeSharpness(e));
        }
    for (int v = 0; v < L1.GetNumVertices(); ++v)
        if (L1.GetVertexSharpness(v) > 0.0f)
            vertices.emplace(v, L1.GetVertexSharpness(v));
}

internal::PolarLevel baseLevel(ControlMesh const& m) {
    internal::PolarLevel L;
    L.numVertices = m.numVertices;
    L.faceSizes = m.faceSizes;
    L.faceVertices = m.faceVertices;
    L.poleTriangle.assign(m.faceSizes.size(), 0);
    L.creaseVertexPairs = m.creaseVertexPairs;
    L.creaseSharpness = m.creaseSharpness;
    L.cornerVertices = m.cornerVertices;
    L.cornerSharpness = m.cornerSharpness;
    return L;
}

// A 6x6 grid of quads with one chain of semi-sharp edges whose sharpness
// varies along it (Chaikin averages neighbours) and a semi-sharp corner.
ControlMesh CreaseChainGrid() {
    ControlMesh m;
    m.name = "crease chain grid";
    int n = 7;
    m.numVertices = n * n;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m.positions.insert(m.positions.end(), {double(i), double(j), 0.1 * ((i * j) % 3)});
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            m.faceSizes.push_back(4);
            int v = j * n + i;
            m.faceVertices.insert(m.faceVertices.end(), {v, v + 1, v + 1 + n, v + n});
        }
    const float s[6] = {0.5f, 1.0f, 2.5f, 3.0f, 1.5f, 4.0f};
    for (int i = 0; i + 1 < n; ++i) {
        m.creaseVertexPairs.insert(m.creaseVertexPairs.end(), {3 * n + i, 3 * n + i + 1});
        m.creaseSharpness.push_back(s[i]);
    }
    m.cornerVertices.push_back(2 * n + 2);
    m.cornerSharpness.push_back(2.5f);
    return m;
}

void expectTagsMatchFar(ControlMesh const& mesh, Sdc::Options::CreasingMethod method,
                        std::string const& name) {
    Sdc::Options sdc = mesh.sdcOptions;
    sdc.SetCreasingMethod(method);
    internal::PolarLevel cur = baseLevel(mesh);
    for (int level = 0; level < 3; ++level) {
        internal::StepOptions carried;
        carried.carryTags = true;
        internal::StepResult mine = internal::StepLevel(cur, sdc, name, carried);
        internal::StepOptions full;
        full.fullTopology = true;
        internal::StepResult far = internal::StepLevel(cur, sdc, name, full);
        EdgeTags farEdges;
        VertexTags farVertices;
        farTags(far.refiner->GetLevel(1), farEdges, farVertices);
        EXPECT_EQ(edgeTags(mine.next), farEdges) << name << " level " << level + 1;
        EXPECT_EQ(vertexTags(mine.next), farVertices) << name << " level " << level + 1;
        EXPECT_EQ(mine.op.weights, far.op.weights) << name << " level " << level + 1;
        cur = std::move(mine.next);
    }
}

}  // namespace

TEST(PolarStep, CarriedSharpnessIsFarsRefinedSharpness) {
    std::vector<std::pair<std::string, ControlMesh>> meshes = {
        {"catmark_bishop", LoadShape("catmark_bishop.obj")},
        {"catmark_car", LoadShape("catmark_car.obj")},
        {"catmark_cube_creases1", LoadShape("catmark_cube_creases1.obj")},
        {"catmark_torus_creases0", LoadShape("catmark_torus_creases0.obj")},
        {"crease chain grid", CreaseChainGrid()},
        {"crease chain grid, corners sharp", CreaseChainGrid()}};
    meshes.back().second.sdcOptions.SetVtxBoundaryInterpolation(
        Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    for (auto const& [name, mesh] : meshes) {
        expectTagsMatchFar(mesh, Sdc::Options::CREASE_UNIFORM, name + " (uniform creasing)");
        expectTagsMatchFar(mesh, Sdc::Options::CREASE_CHAIKIN, name + " (Chaikin creasing)");
    }
}

TEST(PolarStep, ChaikinChangesTheCarriedSharpnessOfAVaryingCrease) {
    // The test above would pass vacuously if Chaikin's rule did nothing here.
    ControlMesh m = CreaseChainGrid();
    internal::PolarLevel base = baseLevel(m);
    internal::StepOptions o;
    o.carryTags = true;
    Sdc::Options uniform = m.sdcOptions, chaikin = m.sdcOptions;
    uniform.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
    chaikin.SetCreasingMethod(Sdc::Options::CREASE_CHAIKIN);
    EXPECT_NE(edgeTags(internal::StepLevel(base, uniform, "u", o).next),
              edgeTags(internal::StepLevel(base, chaikin, "c", o).next));
}
