//
// far_polar tests -- limits of face-varying channels at the face corners of a
// refined level (far_polar/fvarLimits.h): against Far's
// PrimvarRefiner::LimitFaceVarying on shapes without poles, against the
// limit positions' (x, y) on a dome whose UVs are its (x, y), the linear fan
// rule at a seam pole, and the same limit for a value from each of its faces.
//
#include "far_polar/fvarLimits.h"
#include "farReference.h"
#include "far_polar/error.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/limitRows.h"
#include "far_polar/objIO.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <opensubdiv/far/primvarRefiner.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;
using FVarMode = Sdc::Options::FVarLinearInterpolation;

std::unique_ptr<PolarPatchTable const> FVarTable(PolarRefiner const& r) {
    PolarPatchTableOptions o;
    o.generateFVarTables = true;
    return PolarPatchTableFactory::Create(r, o);
}

using test::UV;

// Far's own refinement of channel 0 to \p level, then its LimitFaceVarying.
std::vector<double> FarLimitUVs(ControlMesh const& m, int level) {
    auto far = test::FarRefiner(m, level, true);
    std::vector<UV> cur(m.fvarChannels[0].numValues);
    for (size_t i = 0; i < cur.size(); ++i)
        cur[i] = {{m.fvarChannels[0].values[2 * i], m.fvarChannels[0].values[2 * i + 1]}};
    Far::PrimvarRefinerReal<double> pr(*far);
    for (int l = 1; l <= level; ++l) {
        std::vector<UV> next(far->GetLevel(l).GetNumFVarValues(0));
        pr.InterpolateFaceVarying(l, cur, next, 0);
        cur.swap(next);
    }
    std::vector<UV> lim(cur.size());
    pr.LimitFaceVarying(cur, lim, 0);
    std::vector<double> flat;
    for (UV const& x : lim)
        flat.insert(flat.end(), {x.v[0], x.v[1]});
    return flat;
}

// The largest difference between a value's limit and the channel's patch
// evaluated at each visible face corner using it (ComputeFaceCornerLocations).
double CornerDisagreement(PolarRefiner const& r, PolarPatchTable const& T, int level,
                          std::vector<double> const& limit) {
    std::vector<PtexLocation> corners = ComputeFaceCornerLocations(r, T, level);
    internal::PolarLevel const& L = r.GetLevelData(level);
    std::vector<double> pts = T.ComputeFVarPoints(RefineFaceVarying(r, 0, 0), 0);
    PolarPatchMap map(T);
    double worst = 0.0;
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        if (!L.faceHole.empty() && L.faceHole[f])
            continue;
        for (int k = L.faceOffsets[f]; k < L.faceOffsets[f + 1]; ++k) {
            PolarPatchTable::PatchHandle h;
            double s, t, P[2];
            EXPECT_TRUE(internal::FindPatchST(map, corners[k].face, corners[k].u, corners[k].v, &h,
                                              &s, &t));
            T.EvaluateFaceVaryingAtPatchCoord(h, s, t, pts, 0, P);
            int i = L.fvar[0].valueIndices[k];
            double e = std::max(std::fabs(P[0] - limit[2 * i]), std::fabs(P[1] - limit[2 * i + 1]));
            worst = std::max(worst, e);
        }
    }
    return worst;
}

std::vector<std::string> FVarShapes() {
    return {"catmark_fvar_bound0.obj", "catmark_fvar_bound1.obj", "catmark_fvar_bound2.obj",
            "catmark_fvar_bound3.obj", "catmark_fvar_bound4.obj", "catmark_fvar_project0.obj"};
}

}  // namespace

// Far's limit of channel 0 against ours, the largest difference over the
// values whose vertex has the channel's topology (Far's
// DoesVertexFVarTopologyMatch) and over the others.
struct FarDiff {
    double matched = 0, others = 0;
    int numMatched = 0;
};

FarDiff CompareWithFar(ControlMesh const& m, int level, std::vector<double> const& ours) {
    std::vector<double> far = FarLimitUVs(m, level);
    EXPECT_EQ(ours.size(), far.size());
    auto refiner = test::FarRefiner(m, level, true);
    Far::TopologyLevel const& FL = refiner->GetLevel(level);
    std::vector<char> matches(far.size() / 2, 1);
    for (int f = 0; f < FL.GetNumFaces(); ++f) {
        auto fv = FL.GetFaceVertices(f);
        auto fu = FL.GetFaceFVarValues(f, 0);
        for (int k = 0; k < fv.size(); ++k)
            matches[fu[k]] = FL.DoesVertexFVarTopologyMatch(fv[k], 0);
    }
    FarDiff d;
    for (size_t i = 0; i < matches.size() && 2 * i + 1 < ours.size(); ++i) {
        double e = std::max(std::fabs(ours[2 * i] - far[2 * i]),
                            std::fabs(ours[2 * i + 1] - far[2 * i + 1]));
        double& worst = matches[i] ? d.matched : d.others;
        worst = std::max(worst, e);
        d.numMatched += matches[i];
    }
    return d;
}

// Far's face-varying patches (which ours are away from poles:
// FVarPatches.WithoutPolesTheyAreFarsOwnFaceVaryingPatches) and Far's
// LimitFaceVarying agree at every value in mode all (linear), and in modes
// corners-only .. boundaries wherever the channel's topology is the
// vertices'; ours equal Far's there. Not asserted (measured, printed): the
// values on face-varying boundaries (where Far's patches and limit masks
// differ), mode none, and catmark_fvar_project0's values next to its
// sharpness-10 creases (which Far's patches isolate to level 4 only).
TEST(FVarLimits, WithoutPolesTheyAreFarsLimitFaceVarying) {
    char const* names[] = {"none",          "corners-only", "corners-plus1",
                           "corners-plus2", "boundaries",   "all"};
    for (int mode = 0; mode < 6; ++mode) {
        FarDiff worst;
        for (std::string const& name : FVarShapes()) {
            ControlMesh m = test::LoadShape(name);
            m.sdcOptions.SetFVarLinearInterpolation((FVarMode)mode);
            PolarRefiner r(m);
            r.RefineUniform(2);
            auto T = FVarTable(r);
            bool creases = name == "catmark_fvar_project0.obj";
            for (int level : {1, 2}) {
                SCOPED_TRACE(name + " " + names[mode] + " level " + std::to_string(level));
                std::vector<double> ours = LimitFaceVarying(r, *T, level, 0);
                FarDiff d = CompareWithFar(m, level, ours);
                EXPECT_GT(d.numMatched, 0);
                if (mode == Sdc::Options::FVAR_LINEAR_ALL) {
                    EXPECT_LE(std::max(d.matched, d.others), 1e-12);
                } else if (mode != Sdc::Options::FVAR_LINEAR_NONE && !creases) {
                    EXPECT_LE(d.matched, 1e-12);
                }
                if (!creases) {
                    worst.matched = std::max(worst.matched, d.matched);
                }
                worst.others = std::max(worst.others, d.others);
                EXPECT_LE(CornerDisagreement(r, *T, level, ours), 1e-12);
            }
        }
        std::printf("vs Far LimitFaceVarying, %s: matched values %.2g, fvar boundaries %.2g\n",
                    names[mode], worst.matched, worst.others);
    }
}

// A dome whose UVs are the (x, y) of its control points (continuous at its
// pole): at every face corner within two control rings of the pole, the pole
// included, the limit UV is the (x, y) of the limit position of the corner's
// vertex (limit stencils, CreateLimitRows: another path than the patches).
TEST(FVarLimits, ContinuousPoleLimitUVsAreTheLimitXY) {
    for (FVarMode mode : {Sdc::Options::FVAR_LINEAR_CORNERS_ONLY, Sdc::Options::FVAR_LINEAR_NONE,
                          Sdc::Options::FVAR_LINEAR_BOUNDARIES}) {
        ControlMesh m = test::UvDome(7, 6, 0.03);
        m.sdcOptions.SetFVarLinearInterpolation(mode);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 1);
        r.RefineUniform(3);
        auto T = FVarTable(r);
        ASSERT_TRUE(T->IsFVarChannelPolar(0, 0));
        for (int level = 0; level <= 3; ++level) {
            std::vector<double> uv = LimitFaceVarying(r, *T, level, 0);
            VertexLimits lim =
                EvaluateLimits(CreateLimitRows(r, level), RefineExtended(r, m.positions, level));
            internal::PolarLevel const& L = r.GetLevelData(level);
            int pole = L.poles[0].pole, poleCorners = 0, compared = 0;
            double worst = 0.0;
            for (size_t i = 0; i < L.faceVertices.size(); ++i) {
                int v = L.faceVertices[i], t = L.fvar[0].valueIndices[i];
                double const* x = &lim.position[3 * v];
                if (std::hypot(x[0], x[1]) > 2.05)
                    continue;
                ++compared;
                poleCorners += v == pole;
                worst =
                    std::max({worst, std::fabs(uv[2 * t] - x[0]), std::fabs(uv[2 * t + 1] - x[1])});
            }
            EXPECT_EQ(poleCorners, 7 << level);
            EXPECT_GT(compared, 50);
            EXPECT_LE(worst, 1e-12) << "mode " << (int)mode << " level " << level;
            EXPECT_LE(CornerDisagreement(r, *T, level, uv), 1e-12);
            std::printf("dome mode %d level %d: %d corners, limit UV - limit (x, y) %.2g\n",
                        (int)mode, level, compared, worst);
        }
    }
}

// Blender's UV sphere (a seam along every spoke at both poles): within the
// fan triangles of the north pole the limit of the linear fan rule is
// u = ((1 - r)(j + 1/2) + r tau) / n, v = 1 - r / rings in sector j at polar
// (r, tau) (the pole values (j + 1/2) / n, the 1-link's j / n). (r, tau) of
// each vertex from ComputeVertexLocations and PtexToPolar, the sector from the
// face's refined values: every fan corner, the pole's 8 2^L corners included,
// gets its own sector's limit (n values at the pole, one per control fan
// triangle).
TEST(FVarLimits, SeamPoleCornersGetTheirOwnSectorsLimit) {
    int const n = 8, rings = 6;
    ControlMesh m = test::UvSphere(n, rings);
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner r(m);
    ASSERT_EQ(r.GetNumPoles(), 2);
    r.RefineUniform(3);
    auto T = FVarTable(r);
    for (int level = 0; level <= 3; ++level) {
        std::vector<double> uv = LimitFaceVarying(r, *T, level, 0);
        std::vector<double> refined = RefineFaceVarying(r, 0, level);
        std::vector<PtexLocation> at = ComputeVertexLocations(r, *T, level);
        internal::PolarLevel const& L = r.GetLevelData(level);
        double worst = 0.0;
        int fanCorners = 0;
        std::set<int> poleValues;
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            std::vector<std::array<double, 2>> rt;
            double meanU = 0.0;
            bool fan = true;
            for (int i = L.faceOffsets[f]; i < L.faceOffsets[f + 1]; ++i) {
                int pole = -1;
                double rr = 0, tau = 0;
                PtexLocation x = at[L.faceVertices[i]];
                fan = fan && PtexToPolar(*T, x.face, x.u, x.v, &pole, &rr, &tau) &&
                      L.poles[pole].pole == 0 && rr <= 1.0;
                rt.push_back({rr, tau});
                meanU += refined[2 * L.fvar[0].valueIndices[i]] / L.faceSizes[f];
            }
            if (!fan)
                continue;
            int j = (int)std::floor(meanU * n);
            for (int k = 0; k < L.faceSizes[f]; ++k) {
                int i = L.faceOffsets[f] + k, value = L.fvar[0].valueIndices[i];
                double rr = rt[k][0], tau = rt[k][1];
                tau += tau < j - 0.5 ? n : tau > j + 1.5 ? -n : 0;  // the spoke at tau 0 = n
                double u = ((1.0 - rr) * (j + 0.5) + rr * tau) / n, v = 1.0 - rr / rings;
                worst = std::max(
                    {worst, std::fabs(uv[2 * value] - u), std::fabs(uv[2 * value + 1] - v)});
                ++fanCorners;
                if (rr == 0.0)
                    poleValues.insert(value);
            }
        }
        EXPECT_GE(fanCorners, 3 * n);
        EXPECT_LE(worst, 1e-12) << "level " << level;
        EXPECT_EQ(poleValues.size(), (size_t)n);  // one per control fan triangle
        EXPECT_LE(CornerDisagreement(r, *T, level, uv), 1e-12);
        std::printf("uv sphere level %d: %d fan corners, limit - fan rule %.2g\n", level,
                    fanCorners, worst);
    }
}

// Away from seams a value's limit is the patch at its vertex's location
// (ComputeVertexLocations: the vertices' own locator); channel and level
// errors throw.
TEST(FVarLimits, SingleValuedVerticesMatchTheVertexLocationsAndErrorsThrow) {
    std::vector<ControlMesh> meshes = {test::UvDome(6, 5, 0.03), test::UvSphere(8, 6),
                                       ReadObj(test::DataPath("globe_uv.obj")),
                                       ReadObj(test::DataPath("cylinder_uv.obj"))};
    for (ControlMesh& m : meshes) {
        m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
        PolarRefiner r(m);
        r.RefineUniform(2);
        auto T = FVarTable(r);
        std::vector<double> uv = LimitFaceVarying(r, *T, 2, 0);
        std::vector<PtexLocation> at = ComputeVertexLocations(r, *T, 2);
        std::vector<double> pts = T->ComputeFVarPoints(RefineFaceVarying(r, 0, 0), 0);
        internal::PolarLevel const& L = r.GetLevelData(2);
        std::vector<std::set<int>> valuesOf(L.numVertices);
        for (size_t i = 0; i < L.faceVertices.size(); ++i)
            valuesOf[L.faceVertices[i]].insert(L.fvar[0].valueIndices[i]);
        PolarPatchMap map(*T);
        double worst = 0.0;
        int single = 0;
        for (int v = 0; v < L.numVertices; ++v) {
            if (valuesOf[v].size() != 1)
                continue;
            ++single;
            PolarPatchTable::PatchHandle h;
            double s, t, P[2];
            ASSERT_TRUE(internal::FindPatchST(map, at[v].face, at[v].u, at[v].v, &h, &s, &t));
            T->EvaluateFaceVaryingAtPatchCoord(h, s, t, pts, 0, P);
            int value = *valuesOf[v].begin();
            worst = std::max(
                {worst, std::fabs(P[0] - uv[2 * value]), std::fabs(P[1] - uv[2 * value + 1])});
        }
        EXPECT_GT(single, L.numVertices / 2) << m.name;
        EXPECT_LE(worst, 1e-12) << m.name;
        // cylinder_uv: Far's face-varying patches of two faces meeting at
        // the strip's edge next to a cap rim differ by up to 1.7e-10 at their
        // shared corners (the positions there by 1e-16): measured, Far's part.
        double tolerance = m.name.find("cylinder") != std::string::npos ? 1e-9 : 1e-12;
        EXPECT_LE(CornerDisagreement(r, *T, 2, uv), tolerance) << m.name;
        EXPECT_THROW(LimitFaceVarying(r, *T, 3, 0), Error);  // not refined to 3
        EXPECT_THROW(ComputeFaceCornerLocations(r, *T, -1), Error);
        EXPECT_THROW(LimitFaceVarying(r, *T, 1, 1), Error);
        auto noFVar = PolarPatchTableFactory::Create(r);
        EXPECT_THROW(LimitFaceVarying(r, *noFVar, 1, 0), Error);
    }
}

}  // namespace far_polar
