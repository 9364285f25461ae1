//
// far_polar tests -- pole preparation (issue 19): n-gon caps, quad poles,
// short cylinders, cones and creased rims made polar by local, exact edits.
//
#include "far_polar/polePreparation.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/limitStencilTableFactory.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/ptexLimitEvaluator.h"
#include "testUtils.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/sdc/crease.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;

enum class Cap { Fan, Ngon };

void addFace(ControlMesh& m, std::vector<int> const& f) {
    m.faceSizes.push_back((int)f.size());
    m.faceVertices.insert(m.faceVertices.end(), f.begin(), f.end());
}

void addRim(ControlMesh& m, int n, double r, double z) {
    for (int j = 0; j < n; ++j) {
        double a = 2.0 * M_PI * j / n;
        m.positions.insert(m.positions.end(), {r * std::cos(a), r * std::sin(a), z});
    }
    m.numVertices += n;
}

int addPoint(ControlMesh& m, double x, double y, double z) {
    m.positions.insert(m.positions.end(), {x, y, z});
    return m.numVertices++;
}

/// A cylinder of one row of side quads (radius 1, height \p h): bottom rim
/// 0..n-1 at z = 0, top rim n..2n-1; caps as triangle fans around a centre
/// or as n-gons; rim edges creased with \p sharpness when positive.
ControlMesh Cylinder(int n, Cap caps, double h = 2.0, float sharpness = 0.0f) {
    ControlMesh m;
    m.name = "cylinder";
    addRim(m, n, 1.0, 0.0);
    addRim(m, n, 1.0, h);
    for (int j = 0; j < n; ++j)
        addFace(m, {j, (j + 1) % n, n + (j + 1) % n, n + j});
    if (caps == Cap::Fan) {
        int T = addPoint(m, 0, 0, h), B = addPoint(m, 0, 0, 0);
        for (int j = 0; j < n; ++j) {
            addFace(m, {T, n + j, n + (j + 1) % n});
            addFace(m, {B, (j + 1) % n, j});
        }
    } else {
        std::vector<int> top, bottom;
        for (int j = 0; j < n; ++j) {
            top.push_back(n + j);
            bottom.push_back(n - 1 - j);
        }
        addFace(m, top);
        addFace(m, bottom);
    }
    if (sharpness > 0.0f)
        for (int j = 0; j < n; ++j)
            for (int o : {0, n}) {
                m.creaseVertexPairs.insert(m.creaseVertexPairs.end(), {o + j, o + (j + 1) % n});
                m.creaseSharpness.push_back(sharpness);
            }
    return m;
}

/// A cylinder with texture coordinates: the side an (n+1) x 2 strip with a
/// u-seam at vertex 0, each cap its own disc island.
ControlMesh UvCylinder(int n, Cap caps) {
    ControlMesh m = Cylinder(n, caps);
    FVarChannel uv;
    auto value = [&uv](double u, double v) {
        uv.values.insert(uv.values.end(), {u, v});
        return uv.numValues++;
    };
    std::vector<int> side0, side1, topRim, botRim;
    for (int j = 0; j <= n; ++j) {
        side0.push_back(value(double(j) / n, 0.0));
        side1.push_back(value(double(j) / n, 0.4));
    }
    for (int j = 0; j < n; ++j) {
        double a = 2.0 * M_PI * j / n;
        topRim.push_back(value(0.25 + 0.2 * std::cos(a), 0.7 + 0.2 * std::sin(a)));
        botRim.push_back(value(0.75 + 0.2 * std::cos(a), 0.7 + 0.2 * std::sin(a)));
    }
    int topC = value(0.25, 0.7), botC = value(0.75, 0.7);
    for (int j = 0; j < n; ++j)
        uv.valueIndices.insert(uv.valueIndices.end(),
                               {side0[j], side0[j + 1], side1[j + 1], side1[j]});
    if (caps == Cap::Fan) {
        for (int j = 0; j < n; ++j) {
            uv.valueIndices.insert(uv.valueIndices.end(), {topC, topRim[j], topRim[(j + 1) % n]});
            uv.valueIndices.insert(uv.valueIndices.end(), {botC, botRim[(j + 1) % n], botRim[j]});
        }
    } else {
        for (int j = 0; j < n; ++j)
            uv.valueIndices.push_back(topRim[j]);
        for (int j = 0; j < n; ++j)
            uv.valueIndices.push_back(botRim[n - 1 - j]);
    }
    m.fvarChannels.push_back(uv);
    m.name = "uvcylinder";
    return m;
}

/// A cone: rim 0..n-1 (radius 1, z = 0), apex n at z = 1.5, base an n-gon
/// or a fan; no side cuts.
ControlMesh Cone(int n, Cap base) {
    ControlMesh m;
    m.name = "cone";
    addRim(m, n, 1.0, 0.0);
    int A = addPoint(m, 0, 0, 1.5);
    for (int j = 0; j < n; ++j)
        addFace(m, {A, j, (j + 1) % n});
    if (base == Cap::Ngon) {
        std::vector<int> b;
        for (int j = 0; j < n; ++j)
            b.push_back(n - 1 - j);
        addFace(m, b);
    } else {
        int B = addPoint(m, 0, 0, 0);
        for (int j = 0; j < n; ++j)
            addFace(m, {B, (j + 1) % n, j});
    }
    return m;
}

/// Two cones sharing their rim (apexes at z = +-1): no quad anywhere.
ControlMesh DoubleCone(int n) {
    ControlMesh m = Cone(n, Cap::Fan);
    m.positions[3 * (n + 1) + 2] = -1.0;
    m.name = "doublecone";
    return m;
}

/// What Catmull-Clark makes of a cylinder with n-gon caps: its level 1, whose
/// cap centres are quad poles of valence \p n.
ControlMesh QuadPoleCylinder(int n) {
    ControlMesh src = Cylinder(n, Cap::Ngon);
    PolarRefiner::Options o;
    o.scheme = SubdivisionScheme::Catmark;
    PolarRefiner r(src, o);
    r.RefineUniform(1);
    ControlMesh m;
    m.name = "quadpole";
    m.numVertices = r.GetLevelData(1).numVertices;
    m.faceSizes = r.GetLevelData(1).faceSizes;
    m.faceVertices = r.GetLevelData(1).faceVertices;
    m.positions = RefinePositions(r, src.positions, 1);
    return m;
}

PolarRefiner::Options Prepared() {
    PolarRefiner::Options o;
    o.preparePoles = true;
    return o;
}

struct Case {
    char const* name;
    ControlMesh mesh;
    int polesBefore;  // accepted without preparation
};

std::vector<Case> Cases() {
    return {
        {"cylinder fans", Cylinder(16, Cap::Fan), 1},
        {"cylinder n-gons", Cylinder(16, Cap::Ngon), 0},
        {"cylinder fans crease 2", Cylinder(16, Cap::Fan, 2.0, 2.0f), 0},
        {"cylinder n-gons crease inf", Cylinder(16, Cap::Ngon, 2.0, 10.0f), 0},
        {"cone n-gon base", Cone(16, Cap::Ngon), 0},
        {"coin", Cylinder(24, Cap::Fan, 0.15), 1},
        {"double cone", DoubleCone(12), 0},
        {"quad pole 12", QuadPoleCylinder(12), 0},
    };
}

TEST(PolePreparation, EveryPoleOfThePrimitivesBecomesC2PS) {
    int before = 0, after = 0;
    for (Case const& c : Cases()) {
        SCOPED_TRACE(c.name);
        PolarRefiner plain(c.mesh);
        EXPECT_EQ(plain.GetNumPoles(), c.polesBefore);
        PolarRefiner prep(c.mesh, Prepared());
        ASSERT_NE(prep.GetPreparation(), nullptr);
        EXPECT_EQ(prep.GetNumPoles(), 2);
        std::vector<PoleSpot> spots = ReportPoleSpots(prep);
        EXPECT_FALSE(spots.empty());
        for (PoleSpot const& s : spots) {
            EXPECT_TRUE(s.polar) << PoleSpotKindName(s.kind) << " " << s.reason << ": "
                                 << s.remaining;
            EXPECT_FALSE(s.edits.empty() && s.remedy != "the edits of its neighbours");
        }
        // The report of the prepared refiner: every accepted pole is a spot's or was accepted.
        int accepted = 0;
        for (PoleCandidate const& k : prep.GetCandidates())
            accepted += k.accepted;
        EXPECT_EQ(accepted, 2);
        before += plain.GetNumPoles();
        after += prep.GetNumPoles();
    }
    std::printf("poles accepted on the generated primitives: %d before, %d after preparation\n",
                before, after);
}

TEST(PolePreparation, ReportListsNgonCapsQuadPolesAndFansWithoutTheOption) {
    auto kinds = [](ControlMesh const& m) {
        std::map<PoleSpotKind, int> k;
        PolarRefiner r(m);
        EXPECT_EQ(r.GetPreparation(), nullptr);
        for (PoleSpot const& s : ReportPoleSpots(r)) {
            ++k[s.kind];
            EXPECT_FALSE(s.reason.empty());
            EXPECT_FALSE(s.remedy.empty());
            EXPECT_TRUE(s.edits.empty());
            EXPECT_TRUE(s.remaining.empty()) << s.remaining;  // preparation would fix it
        }
        return k;
    };
    auto ngon = kinds(Cylinder(16, Cap::Ngon));
    EXPECT_EQ(ngon[PoleSpotKind::NgonCap], 2);
    EXPECT_EQ(ngon.size(), 1u);
    auto quad = kinds(QuadPoleCylinder(12));
    EXPECT_EQ(quad[PoleSpotKind::QuadPole], 2);
    EXPECT_EQ(quad.size(), 1u);
    auto fans = kinds(Cylinder(16, Cap::Fan));  // one cap overlaps the other
    EXPECT_EQ(fans[PoleSpotKind::TriangleFan], 1);
    auto cone = kinds(Cone(16, Cap::Ngon));
    EXPECT_EQ(cone[PoleSpotKind::NgonCap], 1);
    EXPECT_EQ(cone[PoleSpotKind::TriangleFan], 1);
    // A valence-5 extraordinary vertex surrounded by quads is not a quad pole.
    auto five = kinds(QuadPoleCylinder(5));
    EXPECT_EQ(five.count(PoleSpotKind::QuadPole), 0u);
    // A triangle mesh's vertices are not pole-like: an icosahedron (valence 5,
    // each 1-link vertex also in a triangle off the rim) has no spot.
    ControlMesh ico;
    addPoint(ico, 0, 0, 1);
    addRim(ico, 5, 0.9, 0.45);
    for (int j = 0; j < 5; ++j) {  // the lower ring, turned half a step
        double a = 2.0 * M_PI * (j + 0.5) / 5;
        addPoint(ico, 0.9 * std::cos(a), 0.9 * std::sin(a), -0.45);
    }
    addPoint(ico, 0, 0, -1);
    for (int j = 0; j < 5; ++j) {
        int u0 = 1 + j, u1 = 1 + (j + 1) % 5, l0 = 6 + j, l1 = 6 + (j + 1) % 5;
        addFace(ico, {0, u0, u1});
        addFace(ico, {u0, l0, u1});
        addFace(ico, {u1, l0, l1});
        addFace(ico, {11, l1, l0});
    }
    EXPECT_TRUE(kinds(ico).empty());
    EXPECT_EQ(PolarRefiner(ico).GetNumPoles(), 0);
}

/// The prepared mesh's vertex positions are P times the original ones, and P
/// keeps the original vertices (identity rows) and is affine (rows sum to 1).
TEST(PolePreparation, PreparationOperatorIsAffineAndKeepsOriginalVertices) {
    for (Case const& c : Cases()) {
        SCOPED_TRACE(c.name);
        PreparedCage p = PreparePoles(c.mesh);
        SparseRows const& P = p.vertexOperator;
        ASSERT_EQ(P.numColumns, c.mesh.numVertices);
        ASSERT_EQ(P.GetNumRows(), p.mesh.numVertices);
        EXPECT_GT(p.mesh.numVertices, c.mesh.numVertices - 1);
        for (int r = 0; r < P.GetNumRows(); ++r) {
            double sum = 0.0;
            for (int k = P.offsets[r]; k < P.offsets[r + 1]; ++k)
                sum += P.weights[k];
            EXPECT_NEAR(sum, 1.0, 1e-14);
            if (r < c.mesh.numVertices) {
                ASSERT_EQ(P.GetRowSize(r), 1);
                EXPECT_EQ(P.indices[P.offsets[r]], r);
            }
        }
        std::vector<double> x(p.mesh.positions.size());
        P.Apply(c.mesh.positions.data(), x.data());
        EXPECT_LT(test::MaxAbsDiff(x, p.mesh.positions), 1e-15);
        EXPECT_NO_THROW(ValidateControlMesh(p.mesh));
    }
}

double chainDiff(PolarRefiner const& prep, PolarRefiner const& cage, ControlMesh const& mesh,
                 std::vector<double> const& cagePoints, StencilLayout layout, int level) {
    PolarStencilTableFactoryReal<double>::Options o;
    o.layout = layout;
    o.level = level;
    o.limitStencils = true;
    auto a = PolarStencilTableFactoryReal<double>::Create(prep, o);
    auto b = PolarStencilTableFactoryReal<double>::Create(cage, o);
    EXPECT_EQ(a.numControlVertices, mesh.numVertices);
    std::vector<double> ya = a.EvaluateOutput(mesh.positions, 3);
    std::vector<double> yb = b.EvaluateOutput(cagePoints, 3);
    double d = test::MaxAbsDiff(ya, yb);
    // Limit stencils: over the chain's limit source range.
    std::vector<double> bufA = a.Evaluate(mesh.positions, 3), bufB = b.Evaluate(cagePoints, 3);
    std::vector<double> la(3 * a.limit->GetNumStencils()), lb(3 * b.limit->GetNumStencils());
    auto applyLimit = [](auto const& chain, std::vector<double> const& buf,
                         std::vector<double>& out) {
        auto const& t = *chain.limit;
        for (int r = 0; r < t.GetNumStencils(); ++r)
            for (int k = t.GetOffsets()[r]; k < t.GetOffsets()[r] + t.GetSizes()[r]; ++k)
                for (int i = 0; i < 3; ++i)
                    out[3 * r + i] +=
                        t.GetWeights()[k] *
                        buf[3 * (chain.limitSrcOffset + t.GetControlIndices()[k]) + i];
    };
    applyLimit(a, bufA, la);
    applyLimit(b, bufB, lb);
    return std::max(d, test::MaxAbsDiff(la, lb));
}

TEST(PolePreparation, ChainsFromOriginalPointsEqualPreparedCageChainsComposedWithOperator) {
    for (Case const& c : Cases()) {
        SCOPED_TRACE(c.name);
        PolarRefiner prep(c.mesh, Prepared());
        ControlMesh const& pm = prep.GetPreparation()->mesh;
        PolarRefiner cage(pm);  // the prepared cage as a control mesh of its own
        ASSERT_EQ(cage.GetNumPoles(), prep.GetNumPoles());
        prep.RefineUniform(2);
        cage.RefineUniform(2);
        for (int level : {0, 2}) {
            EXPECT_LT(test::MaxAbsDiff(RefinePositions(prep, c.mesh.positions, level),
                                       RefinePositions(cage, pm.positions, level)),
                      1e-12);
            for (StencilLayout layout :
                 {StencilLayout::Composed, StencilLayout::Flattened, StencilLayout::PerLevel})
                EXPECT_LT(chainDiff(prep, cage, c.mesh, pm.positions, layout, level), 1e-12)
                    << "layout " << (int)layout << " level " << level;
        }
        // Level 0 of the chains is the prepared cage itself.
        EXPECT_LT(test::MaxAbsDiff(RefinePositions(prep, c.mesh.positions, 0), pm.positions),
                  1e-15);
        // Pole jets and pole limit stencils from the original points.
        std::vector<PoleJet> ja = ComputePoleJets(prep, c.mesh.positions);
        std::vector<PoleJet> jb = ComputePoleJets(cage, pm.positions);
        ASSERT_EQ(ja.size(), jb.size());
        for (size_t i = 0; i < ja.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(ja[i].limit[k], jb[i].limit[k], 1e-12);
                EXPECT_NEAR(ja[i].duu[k], jb[i].duu[k], 1e-10);
            }
        auto pl = PolarStencilTableFactoryReal<double>::CreatePoleLimitTable(prep);
        EXPECT_EQ(pl->GetNumControlVertices(), c.mesh.numVertices);
    }
}

TEST(PolePreparation, FaceVaryingChainsAndSeamsFollowThePreparation) {
    for (Cap caps : {Cap::Fan, Cap::Ngon}) {
        ControlMesh m = UvCylinder(12, caps);
        PolarRefiner prep(m, Prepared());
        ASSERT_EQ(prep.GetNumPoles(), 2);
        ControlMesh const& pm = prep.GetPreparation()->mesh;
        // Seams: an edge is a seam when its two faces give it different values.
        auto seams = [](ControlMesh const& x) {
            std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
            size_t o = 0;
            for (int s : x.faceSizes) {
                for (int k = 0; k < s; ++k) {
                    int a = x.faceVertices[o + k], b = x.faceVertices[o + (k + 1) % s];
                    int va = x.fvarChannels[0].valueIndices[o + k];
                    int vb = x.fvarChannels[0].valueIndices[o + (k + 1) % s];
                    if (a > b)
                        std::swap(a, b), std::swap(va, vb);
                    edges[{a, b}].push_back({va, vb});
                }
                o += s;
            }
            std::set<std::pair<int, int>> out;
            for (auto const& e : edges)
                if (e.second.size() == 2 && e.second[0] != e.second[1])
                    out.insert(e.first);
            return out;
        };
        EXPECT_EQ(seams(pm), seams(m));
        EXPECT_EQ(seams(m).size(), 2u * 12 + 1);
        // Every new value is a combination of the values of one original face (its island).
        SparseRows const& F = prep.GetPreparation()->fvarOperators[0];
        std::vector<std::set<int>> faceValues;
        size_t o = 0;
        for (int s : m.faceSizes) {
            faceValues.emplace_back(m.fvarChannels[0].valueIndices.begin() + o,
                                    m.fvarChannels[0].valueIndices.begin() + o + s);
            o += s;
        }
        for (int r = m.fvarChannels[0].numValues; r < F.GetNumRows(); ++r) {
            bool inOne = false;
            for (auto const& fvals : faceValues) {
                bool all = true;
                for (int k = F.offsets[r]; k < F.offsets[r + 1]; ++k)
                    all &= fvals.count(F.indices[k]) > 0;
                inOne |= all;
            }
            EXPECT_TRUE(inOne) << "value " << r;
        }
        // The face-varying chain of the original values equals the prepared cage's.
        PolarRefiner cage(pm);
        prep.RefineUniform(2);
        cage.RefineUniform(2);
        EXPECT_LT(test::MaxAbsDiff(RefineFaceVarying(prep, 0, 2), RefineFaceVarying(cage, 0, 2)),
                  1e-12);
        PolarStencilTableFactoryReal<double>::Options so;
        so.level = 2;
        so.interpolationMode =
            PolarStencilTableFactoryReal<double>::Options::Mode::INTERPOLATE_FACE_VARYING;
        for (StencilLayout layout :
             {StencilLayout::Composed, StencilLayout::Flattened, StencilLayout::PerLevel}) {
            so.layout = layout;
            auto a = PolarStencilTableFactoryReal<double>::Create(prep, so);
            auto b = PolarStencilTableFactoryReal<double>::Create(cage, so);
            EXPECT_EQ(a.numControlVertices, m.fvarChannels[0].numValues);
            EXPECT_LT(test::MaxAbsDiff(a.EvaluateOutput(m.fvarChannels[0].values, 2),
                                       b.EvaluateOutput(pm.fvarChannels[0].values, 2)),
                      1e-12);
        }
    }
}

/// Level-L vertices on the creased rims of Far's uniform refinement of \p m.
std::vector<std::array<double, 3>> FarCreasePoints(ControlMesh const& m, int L) {
    std::unique_ptr<Far::TopologyRefiner> r = CreateFarTopologyRefiner(m, false);
    Far::TopologyRefiner::UniformOptions uo(L);
    uo.fullTopologyInLastLevel = true;
    r->RefineUniform(uo);
    struct P3 {
        double x[3];
        void Clear() { x[0] = x[1] = x[2] = 0; }
        void AddWithWeight(P3 const& s, float w) {
            for (int i = 0; i < 3; ++i)
                x[i] += w * s.x[i];
        }
    };
    std::vector<P3> pts(r->GetNumVerticesTotal());
    for (int v = 0; v < m.numVertices; ++v)
        for (int i = 0; i < 3; ++i)
            pts[v].x[i] = m.positions[3 * v + i];
    Far::PrimvarRefinerReal<double> pr(*r);
    P3* src = pts.data();
    std::vector<int> edges;  // creased edges of the current level
    std::vector<int> verts;  // their vertices
    for (int e = 0; e < r->GetLevel(0).GetNumEdges(); ++e)
        if (r->GetLevel(0).GetEdgeSharpness(e) > 0)
            edges.push_back(e);
    for (int l = 1; l <= L; ++l) {
        P3* dst = src + r->GetLevel(l - 1).GetNumVertices();
        pr.Interpolate(l, src, dst);
        Far::TopologyLevel const& p = r->GetLevel(l - 1);
        std::vector<int> next;
        for (int e : edges)
            for (int c : p.GetEdgeChildEdges(e))
                next.push_back(c);
        edges.swap(next);
        src = dst;
    }
    std::set<int> vs;
    for (int e : edges)
        for (int v : r->GetLevel(L).GetEdgeVertices(e))
            vs.insert(v);
    std::vector<std::array<double, 3>> out;
    for (int v : vs)
        out.push_back({src[v].x[0], src[v].x[1], src[v].x[2]});
    return out;
}

TEST(PolePreparation, CreasedRimsRefineAsFarRefinesThePreparedCage) {
    for (float sharp : {2.0f, 10.0f})
        for (Cap caps : {Cap::Fan, Cap::Ngon}) {
            SCOPED_TRACE(std::to_string(sharp) + (caps == Cap::Fan ? " fans" : " n-gons"));
            ControlMesh m = Cylinder(12, caps, 2.0, sharp);
            PolarRefiner prep(m, Prepared());
            ASSERT_EQ(prep.GetNumPoles(), 2);
            ControlMesh const& pm = prep.GetPreparation()->mesh;
            EXPECT_EQ(pm.creaseSharpness, m.creaseSharpness);  // the rim keeps its tags
            int L = 3;
            prep.RefineUniform(L);
            std::vector<double> x = RefinePositions(prep, m.positions, L);
            std::vector<std::array<double, 3>> rim = FarCreasePoints(pm, L);
            ASSERT_EQ(rim.size(), 2u * 12 * 8);
            double worst = 0.0;
            for (auto const& q : rim) {
                double best = INFINITY;
                for (size_t v = 0; v < x.size() / 3; ++v) {
                    double d = 0;
                    for (int i = 0; i < 3; ++i)
                        d = std::max(d, std::fabs(x[3 * v + i] - q[i]));
                    best = std::min(best, d);
                }
                worst = std::max(worst, best);
            }
            EXPECT_LT(worst, 1e-12);
            // Sharpness 10: the rim is a crease curve, the cubic B-spline of the
            // rim vertices: every point on the circle's control polygon's spline.
        }
}

TEST(PolePreparation, WithoutTheOptionNothingChanges) {
    for (Case const& c : Cases()) {
        SCOPED_TRACE(c.name);
        PolarRefiner plain(c.mesh);
        PolarRefiner::Options o;
        o.preparation.ringPosition = 0.3;  // inert without preparePoles
        o.preparation.minNgonSize = 4;
        PolarRefiner other(c.mesh, o);
        EXPECT_EQ(plain.GetPreparation(), nullptr);
        EXPECT_EQ(plain.GetLevelData(0).numVertices, c.mesh.numVertices);
        EXPECT_EQ(plain.GetLevelData(0).faceVertices, c.mesh.faceVertices);
        plain.RefineUniform(2);
        other.RefineUniform(2);
        for (int m = 0; m < 2; ++m) {
            EXPECT_EQ(plain.GetLevelOperator(m).weights, other.GetLevelOperator(m).weights);
            EXPECT_EQ(plain.GetLevelOperator(m).indices, other.GetLevelOperator(m).indices);
        }
        PolarStencilTableFactoryReal<double>::Options so;
        so.level = 2;
        auto chain = PolarStencilTableFactoryReal<double>::Create(plain, so);
        EXPECT_EQ(chain.numControlVertices, c.mesh.numVertices);
        EXPECT_EQ(chain.stages.size(), plain.GetNumPoles() ? 2u : 1u);
    }
    // No spot: the cage comes back as it was, P the identity.
    ControlMesh cap = test::PolarCap(8, 4, [](double r, double) { return -0.1 * r * r; });
    PreparedCage p = PreparePoles(cap);
    EXPECT_TRUE(p.spots.empty());
    EXPECT_EQ(p.mesh.faceVertices, cap.faceVertices);
    EXPECT_EQ(p.vertexOperator.GetNumRows(), cap.numVertices);
}

/// The surface moves by little: per prepared pole, the Hausdorff distance
/// between the prepared C^2PS surface and the unprepared Catmull-Clark one.
TEST(PolePreparation, ShapeChangeIsSmallAndReported) {
    for (Case const& c : Cases()) {
        std::vector<double> d = MeasurePreparationShapeChange(c.mesh, PolePreparationOptions(), 3);
        PreparedCage p = PreparePoles(c.mesh);
        ASSERT_EQ(d.size(), p.spots.size());
        std::printf("%-28s", c.name);
        for (size_t s = 0; s < d.size(); ++s) {
            std::printf(" %s %.4f", PoleSpotKindName(p.spots[s].kind), d[s]);
            EXPECT_GT(d[s], 0.0);   // an edit that changes nothing would need no preparation
            EXPECT_LT(d[s], 0.07);  // 7 % of the diagonal at most on these one-row cages
        }
        std::printf("\n");
    }
}

/// The poked centre is placed so that the C^2PS pole's limit is Far's
/// Catmull-Clark limit at the n-gon's face point (PrimvarRefiner::Limit one step later).
TEST(PolePreparation, PokedPoleLimitIsCatmullClarksFacePointLimit) {
    for (bool ringed : {false, true}) {
        ControlMesh m = ringed ? Cone(12, Cap::Ngon) : Cylinder(12, Cap::Ngon);
        PolarRefiner prep(m, Prepared());
        std::vector<PoleJet> jets = ComputePoleJets(prep, m.positions);
        // Far: one step, then the limit of the face point of the base n-gon (last face).
        std::unique_ptr<Far::TopologyRefiner> r = CreateFarTopologyRefiner(m, false);
        Far::TopologyRefiner::UniformOptions uo(1);
        uo.fullTopologyInLastLevel = true;
        r->RefineUniform(uo);
        struct P3 {
            double x[3];
            void Clear() { x[0] = x[1] = x[2] = 0; }
            void AddWithWeight(P3 const& s, double w) {
                for (int i = 0; i < 3; ++i)
                    x[i] += w * s.x[i];
            }
        };
        std::vector<P3> l0(m.numVertices), l1(r->GetLevel(1).GetNumVertices()), lim(l1.size());
        for (int v = 0; v < m.numVertices; ++v)
            for (int i = 0; i < 3; ++i)
                l0[v].x[i] = m.positions[3 * v + i];
        Far::PrimvarRefinerReal<double> pr(*r);
        pr.Interpolate(1, l0, l1);
        pr.Limit(l1, lim);
        int f = m.GetNumFaces() - 1;
        P3 const& want = lim[r->GetLevel(0).GetFaceChildVertex(f)];
        // The poked pole is the last spot's (n-gon faces come in face order).
        std::vector<PoleSpot> spots = ReportPoleSpots(prep);
        int pole = -1;
        for (PoleSpot const& s : spots)
            if (s.kind == PoleSpotKind::NgonCap && s.face == f)
                pole = s.preparedPole;
        ASSERT_GE(pole, 0);
        bool found = false;
        for (int c = 0; c < prep.GetNumPoles(); ++c)
            if (prep.GetLevelData(0).poles[c].pole == pole) {
                found = true;
                for (int i = 0; i < 3; ++i)
                    EXPECT_NEAR(jets[c].limit[i], want.x[i], 1e-12)
                        << (ringed ? "cone" : "cylinder");
            }
        EXPECT_TRUE(found);
    }
}

/// A spot whose edits would not make it polar is left as it was (a trial
/// with its edits, then one without): on OpenSubdiv's shapes with quad poles
/// next to each other, n-gons on boundaries and next to other n-gons.
TEST(PolePreparation, SpotsThatStayRejectedAreLeftUnedited) {
    for (char const* name : {"catmark_toroidal_tet.obj", "catmark_car.obj",
                             "catmark_val2_interior.obj", "catmark_nonquads.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh m = test::LoadShape(name);
        PreparedCage p = PreparePoles(m);
        int polar = 0;
        for (PoleSpot const& s : p.spots) {
            polar += s.polar;
            if (!s.polar) {
                EXPECT_TRUE(s.edits.empty()) << s.remaining;
                EXPECT_EQ(s.remedy.rfind("no local edit: ", 0), 0u) << s.remedy;
            }
        }
        EXPECT_FALSE(p.spots.empty());
        if (polar == 0) {
            EXPECT_EQ(p.mesh.faceVertices, m.faceVertices);
            EXPECT_EQ(p.mesh.numVertices, m.numVertices);
        }
        PolarRefiner r(m, Prepared());
        EXPECT_EQ(r.GetNumPoles(), polar);
    }
}

/// Bfr-style evaluation over the prepared level 0 takes the original points
/// (PtexLimitEvaluator); Far-style limit stencil tables refuse a prepared refiner.
TEST(PolePreparation, PtexLimitEvaluatorAndLimitStencilsTakeOriginalPoints) {
    ControlMesh m = Cone(12, Cap::Ngon);
    PolarRefiner prep(m, Prepared());
    PolarRefiner cage(prep.GetPreparation()->mesh);
    PolarSurfaceFactory fa(prep), fb(cage);
    PtexLimitEvaluator a(fa, m.positions), b(fb, prep.GetPreparation()->mesh.positions);
    ASSERT_EQ(a.GetNumPtexFaces(), b.GetNumPtexFaces());
    int evaluated = 0;
    for (int p = 0; p < a.GetNumPtexFaces(); ++p) {
        PtexLocation L;
        L.face = p;
        L.u = 0.3;
        L.v = 0.6;
        double x[3], y[3];
        bool ok = a.Evaluate(L, x);
        ASSERT_EQ(ok, b.Evaluate(L, y));
        evaluated += ok;
        for (int k = 0; ok && k < 3; ++k)
            EXPECT_NEAR(x[k], y[k], 1e-12);
    }
    EXPECT_GT(evaluated, 0);
    EXPECT_THROW(PtexLimitEvaluator(fa, prep.GetPreparation()->mesh.positions), Error);
    // Limit stencils of the prepared refiner: at the prepared cage's ptex
    // locations, on the original control points, the evaluator's limit.
    using LSF = LimitStencilTableFactoryReal<double>;
    std::vector<double> s(a.GetNumPtexFaces(), 0.3), t(a.GetNumPtexFaces(), 0.6);
    LSF::LocationArrayVec locs;
    for (int p = 0; p < a.GetNumPtexFaces(); ++p) {
        LSF::LocationArray A;
        A.ptexIdx = p;
        A.numLocations = 1;
        A.s = &s[p];
        A.t = &t[p];
        PtexLocation L{p, 0.3, 0.6};
        double x[3];
        if (a.Evaluate(L, x))  // not a hole
            locs.push_back(A);
    }
    std::unique_ptr<OpenSubdiv::Far::LimitStencilTableReal<double> const> T(
        LSF::Create(prep, locs));
    ASSERT_EQ(T->GetNumStencils(), (int)locs.size());
    EXPECT_EQ(T->GetNumControlVertices(), m.numVertices);
    for (int i = 0; i < T->GetNumStencils(); ++i) {
        auto st = T->GetLimitStencil(i);
        double y[3] = {0, 0, 0}, x[3];
        for (int k = 0; k < st.GetSize(); ++k)
            for (int c = 0; c < 3; ++c)
                y[c] += st.GetWeights()[k] * m.positions[3 * (size_t)st.GetVertexIndices()[k] + c];
        a.Evaluate(PtexLocation{locs[i].ptexIdx, 0.3, 0.6}, x);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(x[c], y[c], 1e-12);
    }
}

TEST(PolePreparation, BadOptionsThrow) {
    PolePreparationOptions o;
    o.ringPosition = 1.0;
    EXPECT_THROW(PreparePoles(Cylinder(8, Cap::Ngon), o), Error);
    o = PolePreparationOptions();
    o.minNgonSize = 3;
    EXPECT_THROW(PreparePoles(Cylinder(8, Cap::Ngon), o), Error);
    PolarRefiner r(Cylinder(8, Cap::Ngon), Prepared());
    EXPECT_THROW(PrepareControlPoints(r, std::vector<double>(3), 3), Error);
}

}  // namespace
}  // namespace far_polar
