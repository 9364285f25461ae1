//
// far_polar tests -- face-varying patches of PolarPatchTable
// (PolarPatchTableOptions::generateFVarTables): on a dome whose UVs are the
// (x, y) of its control points the limit UVs are the (x, y) of the limit
// surface near the continuous pole (double path and Osd's evaluators); on a
// shape without poles they are Far's own face-varying patches; at a seam pole
// they are the limit of the linear fan rule, seams kept.
//
#include "farReference.h"
#include "far_polar/error.h"
#include "far_polar/fvarTessellation.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
namespace Sdc = OpenSubdiv::Sdc;
using Handle = PolarPatchTable::PatchHandle;

std::unique_ptr<PolarPatchTable const> FVarTable(PolarRefiner const& r) {
    PolarPatchTableOptions o;
    o.generateFVarTables = true;
    return PolarPatchTableFactory::Create(r, o);
}

std::vector<double> const kUV = {0.0, 0.03, 0.31, 0.5, 0.77, 0.98, 1.0};

// Osd::CpuEvaluator's PATCHCOORD_BUFFER.
struct Coords {
    std::vector<Osd::PatchCoord> c;
    Osd::PatchCoord* BindCpuBuffer() { return c.data(); }
};

std::unique_ptr<Osd::CpuVertexBuffer> FloatBuffer(std::vector<double> const& v, int width) {
    std::vector<float> f(v.begin(), v.end());
    std::unique_ptr<Osd::CpuVertexBuffer> b(
        Osd::CpuVertexBuffer::Create(width, (int)(v.size() / width)));
    b->UpdateData(f.data(), 0, (int)(v.size() / width));
    return b;
}

// The faces of the dome within `rings` control rings of the pole, as ptex faces.
std::vector<int> PtexFacesNearPole(ControlMesh const& m, int n, int rings) {
    auto far = test::FarRefiner(m, 0);
    Far::PtexIndices ptex(*far);
    std::vector<int> out;
    int offset = 0;
    for (int f = 0; f < (int)m.faceSizes.size(); ++f) {
        bool near = true;
        for (int k = 0; k < m.faceSizes[f]; ++k)
            near &= m.faceVertices[offset + k] <= rings * n;
        offset += m.faceSizes[f];
        int count = m.faceSizes[f] == 4 ? 1 : m.faceSizes[f];
        for (int c = 0; c < count && near; ++c)
            out.push_back(ptex.GetFaceId(f) + c);
    }
    return out;
}

TEST(FVarPatches, DomeUVsAreTheLimitXYNearTheContinuousPole) {
    int const n = 7;
    for (auto mode : {Sdc::Options::FVAR_LINEAR_CORNERS_ONLY, Sdc::Options::FVAR_LINEAR_NONE,
                      Sdc::Options::FVAR_LINEAR_BOUNDARIES}) {
        ControlMesh m = test::UvDome(n, 6, 0.03);
        m.sdcOptions.SetFVarLinearInterpolation(mode);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 1);
        auto T = FVarTable(r);
        ASSERT_EQ(T->GetNumFVarChannels(), 1);
        EXPECT_TRUE(T->IsFVarChannelPolar(0, 0));
        EXPECT_EQ(T->GetNumFVarMoments(0), 5);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(m.positions);
        std::vector<double> uvs = T->ComputeFVarPoints(m.fvarChannels[0].values, 0);
        auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(*T);
        double errPolar = 0, errFar = 0, errD = 0;
        int polarSamples = 0, farSamples = 0;
        Coords coords;
        for (int F : PtexFacesNearPole(m, n, 3))
            for (double u : kUV)
                for (double v : kUV) {
                    Handle h;
                    double s, t, P[3], Ds[3], Dt[3], UV[2], UVs[2], UVt[2];
                    ASSERT_TRUE(internal::FindPatchST(map, F, u, v, &h, &s, &t));
                    T->EvaluateAtPatchCoord(h, s, t, pts, P, Ds, Dt);
                    T->EvaluateFaceVaryingAtPatchCoord(h, s, t, uvs, 0, UV, UVs, UVt);
                    double e = std::max(std::fabs(UV[0] - P[0]), std::fabs(UV[1] - P[1]));
                    for (int c = 0; c < 2; ++c)
                        errD =
                            std::max({errD, std::fabs(UVs[c] - Ds[c]), std::fabs(UVt[c] - Dt[c])});
                    (regions[F].kind != 0 ? errPolar : errFar) =
                        std::max(regions[F].kind != 0 ? errPolar : errFar, e);
                    ++(regions[F].kind != 0 ? polarSamples : farSamples);
                    coords.c.push_back(Osd::PatchCoord(h, (float)s, (float)t));
                }
        EXPECT_GT(polarSamples, 0);
        EXPECT_GT(farSamples, 0);
        EXPECT_LT(errPolar, 1e-12) << "mode " << mode;
        EXPECT_LT(errFar, 1e-12) << "mode " << mode;
        EXPECT_LT(errD, 1e-10) << "mode " << mode;
        std::printf(
            "dome n=%d mode %d: |UV - (x, y)| polar %.2e (%d samples), Far %.2e (%d); "
            "derivatives %.2e\n",
            n, (int)mode, errPolar, polarSamples, errFar, farSamples, errD);

        // Osd's evaluators at the same PatchCoords: positions and UVs.
        auto src = FloatBuffer(pts, 3), usrc = FloatBuffer(uvs, 2);
        int N = (int)coords.c.size();
        std::unique_ptr<Osd::CpuVertexBuffer> dst(Osd::CpuVertexBuffer::Create(3, N)),
            udst(Osd::CpuVertexBuffer::Create(2, N));
        Osd::BufferDescriptor d3(0, 3, 3), d2(0, 2, 2);
        ASSERT_TRUE(
            Osd::CpuEvaluator::EvalPatches(src.get(), d3, dst.get(), d3, N, &coords, T.get()));
        ASSERT_TRUE(Osd::CpuEvaluator::EvalPatchesFaceVarying(usrc.get(), d2, udst.get(), d2, N,
                                                              &coords, T.get(), 0));
        double errOsd = 0;
        for (int i = 0; i < N; ++i)
            for (int c = 0; c < 2; ++c)
                errOsd = std::max(errOsd, (double)std::fabs(udst->BindCpuBuffer()[2 * i + c] -
                                                            dst->BindCpuBuffer()[3 * i + c]));
        EXPECT_LT(errOsd, 2e-6);
        std::printf("  Osd::CpuEvaluator (float): |UV - (x, y)| %.2e over %d coords\n", errOsd, N);
    }
}

using test::UV;

// Far's own face-varying values at every level (PrimvarRefiner), then its
// local points (the patch table's face-varying local point stencils).
std::vector<double> FarFVarValues(Far::TopologyRefiner const& far, Far::PatchTable const& table,
                                  std::vector<double> const& control) {
    std::vector<double> all(control);
    std::vector<UV> cur(control.size() / 2);
    for (size_t i = 0; i < cur.size(); ++i)
        cur[i].v[0] = control[2 * i], cur[i].v[1] = control[2 * i + 1];
    Far::PrimvarRefinerReal<double> primvar(far);
    for (int level = 1; level <= far.GetMaxLevel(); ++level) {
        std::vector<UV> next(far.GetLevel(level).GetNumFVarValues(0));
        primvar.InterpolateFaceVarying(level, cur, next, 0);
        for (UV const& x : next)
            all.insert(all.end(), {x.v[0], x.v[1]});
        cur.swap(next);
    }
    auto const* local = table.GetLocalPointFaceVaryingStencilTable<double>(0);
    size_t refined = all.size() / 2;
    for (int i = 0; local && i < local->GetNumStencils(); ++i) {
        auto st = local->GetStencil(i);
        double x = 0, y = 0;
        for (int k = 0; k < st.GetSize(); ++k) {
            int idx = st.GetVertexIndices()[k];
            EXPECT_LT((size_t)idx, refined);
            x += st.GetWeights()[k] * all[2 * (size_t)idx];
            y += st.GetWeights()[k] * all[2 * (size_t)idx + 1];
        }
        all.push_back(x);
        all.push_back(y);
    }
    return all;
}

TEST(FVarPatches, WithoutPolesTheyAreFarsOwnFaceVaryingPatches) {
    for (auto mode : {Sdc::Options::FVAR_LINEAR_NONE, Sdc::Options::FVAR_LINEAR_CORNERS_ONLY,
                      Sdc::Options::FVAR_LINEAR_BOUNDARIES, Sdc::Options::FVAR_LINEAR_ALL}) {
        ControlMesh m = test::LoadShape("catmark_fvar_bound1.obj");
        ASSERT_EQ(m.fvarChannels.size(), 1u);
        m.sdcOptions.SetFVarLinearInterpolation(mode);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 0);
        auto T = FVarTable(r);
        // Far's own table, as Far's users make it.
        auto far = test::FarRefiner(m, 0, true);
        Far::PatchTableFactory::Options po(4);
        po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
        po.SetPatchPrecision<double>();
        po.SetFVarPatchPrecision<double>();
        po.generateFVarTables = true;
        po.generateFVarLegacyLinearPatches = false;
        far->RefineAdaptive(po.GetRefineAdaptiveOptions());
        std::unique_ptr<Far::PatchTable> FT(Far::PatchTableFactory::Create(*far, po));
        ASSERT_EQ(T->GetNumPatches(), FT->GetNumPatchesTotal());
        std::vector<double> ref = FarFVarValues(*far, *FT, m.fvarChannels[0].values);
        std::vector<double> ours = T->ComputeFVarPoints(m.fvarChannels[0].values, 0);
        Far::PatchMap farMap(*FT);
        PolarPatchMap map(*T);
        double err = 0, scale = 0, errCoord = 0;
        int samples = 0;
        for (int F = 0; F < T->GetNumPtexFaces(); ++F)
            for (double u : kUV)
                for (double v : kUV) {
                    Far::PatchTable::PatchHandle const* fh = farMap.FindPatch(F, u, v);
                    ASSERT_NE(fh, nullptr);
                    double w[3][20], want[3][2] = {};
                    FT->EvaluateBasisFaceVarying<double>(*fh, u, v, w[0], w[1], w[2], nullptr,
                                                         nullptr, nullptr, 0);
                    Far::ConstIndexArray cv = FT->GetPatchFVarValues(*fh, 0);
                    int count =
                        FT->GetPatchFVarPatchParam(*fh, 0).IsRegular()
                            ? FT->GetFVarPatchDescriptorRegular(0).GetNumControlVertices()
                            : FT->GetFVarPatchDescriptorIrregular(0).GetNumControlVertices();
                    for (int d = 0; d < 3; ++d)
                        for (int k = 0; k < count; ++k)
                            for (int c = 0; c < 2; ++c)
                                want[d][c] += w[d][k] * ref[2 * (size_t)cv[k] + c];
                    Handle h;
                    double s, t, got[2];
                    ASSERT_TRUE(internal::FindPatchST(map, F, u, v, &h, &s, &t));
                    T->EvaluateFaceVaryingAtPatchCoord(h, s, t, ours, 0, got);
                    // Far's idiom through PolarPatchCoord, derivatives included.
                    double viaCoord[3][2];
                    T->EvaluateFaceVarying(map.FindPatch(F, u, v), ours, 0, viaCoord[0],
                                           viaCoord[1], viaCoord[2]);
                    for (int c = 0; c < 2; ++c) {
                        err = std::max(err, std::fabs(got[c] - want[0][c]));
                        scale = std::max(scale, std::fabs(want[0][c]));
                        for (int d = 0; d < 3; ++d)
                            errCoord = std::max(errCoord, std::fabs(viaCoord[d][c] - want[d][c]) /
                                                              std::max(1.0, std::fabs(want[d][c])));
                    }
                    ++samples;
                }
        EXPECT_GT(scale, 0.1);
        EXPECT_LT(err, 1e-13) << "mode " << mode;
        EXPECT_LT(errCoord, 1e-13) << "mode " << mode;
        std::printf(
            "catmark_fvar_bound1 mode %d: against Far's face-varying patches %.2e over %d "
            "samples (%d patches); through PolarPatchCoord, Du and Dv included, %.2e\n",
            (int)mode, err, samples, T->GetNumPatches(), errCoord);
    }
}

// The UV sphere with its UVs jittered (nothing passes by symmetry).
ControlMesh JitteredUvSphere(int n, int rings, Sdc::Options::FVarLinearInterpolation mode) {
    ControlMesh m = test::UvSphere(n, rings);
    m.sdcOptions.SetFVarLinearInterpolation(mode);
    std::vector<double>& v = m.fvarChannels[0].values;
    for (size_t i = 0; i < v.size(); ++i)
        v[i] += 0.01 * std::sin(12.9898 * (double)i + 0.3);
    return m;
}

// The UVs at polar coordinates (r, tau) of pole 0, through PolarToPtex.
void UvAt(PolarPatchTable const& T, PolarPatchMap const& map, std::vector<double> const& uvs,
          double r, double tau, double out[2]) {
    PtexLocation L = PolarToPtex(T, 0, r, tau);
    Handle h;
    double s, t;
    ASSERT_TRUE(internal::FindPatchST(map, L.face, L.u, L.v, &h, &s, &t));
    T.EvaluateFaceVaryingAtPatchCoord(h, s, t, uvs, 0, out);
}

// At a seam pole the fan triangles are refined by the linear rule (polarStep's
// seam fans: face child (2 P + A + B) / 4), whose limit is this bilinear
// function; mode FVAR_LINEAR_ALL (Far's face child (P + A + B) / 3) is checked
// against the refiner below. Both keep the seams.
TEST(FVarPatches, SeamPoleIsTheLinearFanRuleWithItsSeamsKept) {
    int const n = 8;
    for (auto mode : {Sdc::Options::FVAR_LINEAR_CORNERS_ONLY, Sdc::Options::FVAR_LINEAR_ALL}) {
        ControlMesh m = JitteredUvSphere(n, 6, mode);
        PolarRefiner r(m);
        ASSERT_EQ(r.GetNumPoles(), 2);
        auto T = FVarTable(r);
        EXPECT_FALSE(T->IsFVarChannelPolar(0, 0));
        EXPECT_EQ(T->GetNumFVarMoments(0), 0);
        PolarPatchMap map(*T);
        std::vector<double> const& values = m.fvarChannels[0].values;
        std::vector<double> uvs = T->ComputeFVarPoints(values, 0);
        PolarConfig const& cfg = r.GetLevelData(0).poles[0];
        auto far = test::FarRefiner(m, 0, true);
        Far::TopologyLevel const& L = far->GetLevel(0);
        auto value = [&](int f, int v, int c) {
            auto fv = L.GetFaceVertices(f);
            for (int k = 0; k < fv.size(); ++k)
                if (fv[k] == v)
                    return values[2 * (size_t)L.GetFaceFVarValues(f, 0)[k] + c];
            ADD_FAILURE() << "vertex not in face";
            return 0.0;
        };
        double errRule = 0, minJump = 1e300;
        for (int h = 0; h < n; ++h) {
            int f = cfg.fanFaces[h], hn = (h + 1) % n, fnext = cfg.fanFaces[hn];
            for (double rr : {0.0, 0.04, 0.3, 0.62, 0.97})
                for (double phi : {0.02, 0.4, 0.75, 0.98}) {
                    double got[2];
                    UvAt(*T, map, uvs, rr, h + phi, got);
                    for (int c = 0; c < 2 && mode != Sdc::Options::FVAR_LINEAR_ALL; ++c) {
                        double want = (1 - rr) * value(f, cfg.pole, c) +
                                      rr * (1 - phi) * value(f, cfg.link1[h], c) +
                                      rr * phi * value(f, cfg.link1[hn], c);
                        errRule = std::max(errRule, std::fabs(got[c] - want));
                    }
                }
            // The seam along spoke h+1: each side keeps its own pole value.
            for (double rr : {0.1, 0.5, 0.9}) {
                double a[2], b[2], eps = 1e-9;
                UvAt(*T, map, uvs, rr, h + 1 - eps, a);
                UvAt(*T, map, uvs, rr, hn + eps, b);
                double jump = std::hypot(a[0] - b[0], a[1] - b[1]);
                double want =
                    (1 - rr) * std::hypot(value(f, cfg.pole, 0) - value(fnext, cfg.pole, 0),
                                          value(f, cfg.pole, 1) - value(fnext, cfg.pole, 1));
                if (hn != 0) {  // (at the u-seam the 1-link values jump too)
                    EXPECT_NEAR(jump, want, 1e-8) << "spoke " << hn << " r " << rr;
                }
                minJump = std::min(minJump, jump);
            }
        }
        EXPECT_LT(errRule, 1e-12);
        EXPECT_GT(minJump, 1e-3);
        std::printf(
            "UV sphere n=%d mode %d: fan triangles against the linear rule %.2e; "
            "smallest seam jump %.3f\n",
            n, (int)mode, errRule, minJump);
    }
}

// Values at a 2-link vertex from each of its faces (ptex corners).
double SpreadAtLink2(PolarPatchTable const& T, ControlMesh const& m, PolarConfig const& cfg,
                     std::vector<double> const& uvs) {
    auto far = test::FarRefiner(m, 0);
    Far::TopologyLevel const& L = far->GetLevel(0);
    Far::PtexIndices ptex(*far);
    PolarPatchMap map(T);
    double spread = 0;
    int n = cfg.GetValence();
    for (int h = 1; h < n - 1; ++h) {  // away from the u-seam
        int v = cfg.link2[h];
        std::vector<std::array<double, 2>> seen;
        for (int f : L.GetVertexFaces(v)) {
            auto fv = L.GetFaceVertices(f);
            if (fv.size() != 4)
                continue;
            int k = 0;
            while (fv[k] != v)
                ++k;
            double u = (k == 1 || k == 2) ? 1.0 : 0.0, w = (k >= 2) ? 1.0 : 0.0;
            Handle hd;
            double s, t, out[2];
            EXPECT_TRUE(internal::FindPatchST(map, ptex.GetFaceId(f), u, w, &hd, &s, &t));
            T.EvaluateFaceVaryingAtPatchCoord(hd, s, t, uvs, 0, out);
            seen.push_back({out[0], out[1]});
        }
        for (auto const& a : seen)
            for (auto const& b : seen)
                spread = std::max(spread, std::hypot(a[0] - b[0], a[1] - b[1]));
    }
    return spread;
}

TEST(FVarPatches, SeamPoleLinearQuadsMeetFarsLinearPatchesAtTheTwoLink) {
    ControlMesh m = JitteredUvSphere(8, 6, Sdc::Options::FVAR_LINEAR_ALL);
    PolarRefiner r(m);
    auto T = FVarTable(r);
    std::vector<double> uvs = T->ComputeFVarPoints(m.fvarChannels[0].values, 0);
    double all = SpreadAtLink2(*T, m, r.GetLevelData(0).poles[0], uvs);
    EXPECT_LT(all, 1e-12);
    // In a smooth mode Far's patches beyond the 2-link are smooth and ours
    // linear: the jump there is measured, not hidden (4.5e-3 on this sphere,
    // UV step 0.125; far_polar/polarPatchTable.h, "Face-varying patches").
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner r2(m);
    auto T2 = FVarTable(r2);
    std::vector<double> uvs2 = T2->ComputeFVarPoints(m.fvarChannels[0].values, 0);
    double smooth = SpreadAtLink2(*T2, m, r2.GetLevelData(0).poles[0], uvs2);
    std::printf(
        "UV sphere: spread of the 2-link vertices' UVs over their faces: mode all "
        "%.2e, corners-only %.2e\n",
        all, smooth);
}

TEST(FVarPatches, OffByDefaultAndChannelsChecked) {
    ControlMesh m = test::UvDome(6, 4);
    PolarRefiner r(m);
    auto plain = PolarPatchTableFactory::Create(r);
    EXPECT_EQ(plain->GetNumFVarChannels(), 0);
    EXPECT_THROW(plain->GetFVarPatchArrays(0), Error);
    auto T = FVarTable(r);
    EXPECT_THROW(T->GetFVarPatchArrays(1), Error);
    EXPECT_THROW(T->ComputeFVarPoints(std::vector<double>(3), 0), Error);
    // One face-varying array per vertex array, the same patch counts and bases.
    ASSERT_EQ(T->GetFVarPatchArrays(0).size(), T->GetPatchArrays().size());
    for (size_t a = 0; a < T->GetPatchArrays().size(); ++a) {
        EXPECT_EQ(T->GetFVarPatchArrays(0)[a].numPatches, T->GetPatchArrays()[a].numPatches);
        EXPECT_EQ(T->GetFVarPatchArrays(0)[a].primitiveIdBase,
                  T->GetPatchArrays()[a].primitiveIdBase);
    }
    EXPECT_EQ(T->GetFVarPatchParams(0).size(), (size_t)T->GetNumPatches());
    for (int i : T->GetFVarPatchIndices(0)) {
        EXPECT_GE(i, 0);
        EXPECT_LT(i, T->GetNumFVarPoints(0));
    }
}

TEST(FVarPatches, TessellationUVsFollowTheLimitQuadsAndKeepSeams) {
    // Dome (continuous pole): the UV of every quad corner is the (x, y) of
    // its limit position.
    ControlMesh m = test::UvDome(6, 4, 0.03);
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner r(m);
    auto T = FVarTable(r);
    LimitTessellation tess = TessellateLimit(r, *T, T->ComputePoints(m.positions), 4);
    LimitTessellationFVar uv =
        TessellateLimitFaceVarying(r, *T, T->ComputeFVarPoints(m.fvarChannels[0].values, 0), 0, 4);
    ASSERT_EQ(uv.quadValues.size(), tess.quads.size());
    double err = 0;
    for (size_t i = 0; i < tess.quads.size(); ++i)
        for (int c = 0; c < 2; ++c)
            err = std::max(err, std::fabs(uv.values[2 * (size_t)uv.quadValues[i] + c] -
                                          tess.positions[3 * (size_t)tess.quads[i] + c]));
    EXPECT_LT(err, 1e-12);
    // Welded as the positions are where the channel is continuous.
    EXPECT_EQ(uv.values.size() / 2, tess.positions.size() / 3);

    // UV sphere: more values than positions (the seams), and no quad corner
    // shares its value with a corner of another position across a spoke seam
    // of the north pole: the pole itself has one value per fan triangle.
    ControlMesh s = JitteredUvSphere(8, 6, Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner rs(s);
    auto Ts = FVarTable(rs);
    LimitTessellation ts = TessellateLimit(rs, *Ts, Ts->ComputePoints(s.positions), 4);
    LimitTessellationFVar us = TessellateLimitFaceVarying(
        rs, *Ts, Ts->ComputeFVarPoints(s.fvarChannels[0].values, 0), 0, 4);
    ASSERT_EQ(us.quadValues.size(), ts.quads.size());
    std::map<int, std::set<int>> valuesAt;  // position vertex -> its values
    for (size_t i = 0; i < ts.quads.size(); ++i)
        valuesAt[ts.quads[i]].insert(us.quadValues[i]);
    size_t most = 0;
    for (auto const& [v, vals] : valuesAt)
        most = std::max(most, vals.size());
    EXPECT_EQ(most, 8u);  // the poles: one value per fan triangle
    EXPECT_GT(us.values.size() / 2, ts.positions.size() / 3);
    std::printf(
        "tessellation 4: dome |UV - (x, y)| %.2e; UV sphere %zu values on %zu "
        "positions, %zu at a pole\n",
        err, us.values.size() / 2, ts.positions.size() / 3, most);
}

// In mode FVAR_LINEAR_ALL the refinement is linear (interpolating): the
// refined values are limit values, so the patches must reproduce the
// refiner's values at every level-3 vertex with one value, pole regions
// included (the nested fans of Far's linear rule on the C^2PS split).
TEST(FVarPatches, InModeAllThePatchesInterpolateTheRefinedUVs) {
    int const L = 3;
    for (int shape = 0; shape < 4; ++shape) {
        // (the bishop: three seam poles, one with an irregular 2-link)
        ControlMesh m = shape == 0   ? JitteredUvSphere(8, 6, Sdc::Options::FVAR_LINEAR_ALL)
                        : shape == 1 ? test::UvDome(7, 5, 0.03)
                        : shape == 2 ? ReadObj(test::DataPath("cylinder_uv.obj"))
                                     : test::LoadShape("catmark_bishop.obj");
        m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_ALL);
        PolarRefiner r(m);
        r.RefineUniform(L);
        auto T = FVarTable(r);
        std::vector<double> uvs = T->ComputeFVarPoints(m.fvarChannels[0].values, 0);
        std::vector<double> refined = RefineFaceVarying(r, 0, L);
        internal::PolarLevel const& LL = r.GetLevelData(L);
        std::vector<int> valueOf(LL.numVertices, -1);
        std::vector<uint8_t> several(LL.numVertices, 0);
        for (size_t k = 0; k < LL.faceVertices.size(); ++k) {
            int v = LL.faceVertices[k], x = LL.fvar[0].valueIndices[k];
            if (valueOf[v] >= 0 && valueOf[v] != x)
                several[v] = 1;
            valueOf[v] = x;
        }
        std::vector<PtexLocation> loc = ComputeVertexLocations(r, *T, L);
        PolarPatchMap map(*T);
        auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(*T);
        double errPolar = 0, errFar = 0;
        int polarSamples = 0;
        Coords coords;
        std::vector<double> doubles;
        for (int v = 0; v < LL.numVertices; ++v) {
            if (several[v] || valueOf[v] < 0)
                continue;
            Handle h;
            double s, t, got[2];
            ASSERT_TRUE(internal::FindPatchST(map, loc[v].face, loc[v].u, loc[v].v, &h, &s, &t));
            T->EvaluateFaceVaryingAtPatchCoord(h, s, t, uvs, 0, got);
            double e = std::max(std::fabs(got[0] - refined[2 * (size_t)valueOf[v]]),
                                std::fabs(got[1] - refined[2 * (size_t)valueOf[v] + 1]));
            bool polar = regions[loc[v].face].kind != 0;
            (polar ? errPolar : errFar) = std::max(polar ? errPolar : errFar, e);
            polarSamples += polar;
            coords.c.push_back(Osd::PatchCoord(h, (float)s, (float)t));
            doubles.insert(doubles.end(), got, got + 2);
        }
        // Osd::CpuEvaluator on the same table (REGULAR and QUADS patches in
        // the polar array, chosen by the face-varying params).
        auto src = FloatBuffer(uvs, 2);
        int N = (int)coords.c.size();
        std::unique_ptr<Osd::CpuVertexBuffer> dst(Osd::CpuVertexBuffer::Create(2, N));
        Osd::BufferDescriptor d2(0, 2, 2);
        ASSERT_TRUE(Osd::CpuEvaluator::EvalPatchesFaceVarying(src.get(), d2, dst.get(), d2, N,
                                                              &coords, T.get(), 0));
        double errOsd = 0;
        for (int i = 0; i < 2 * N; ++i)
            errOsd = std::max(errOsd, std::fabs(dst->BindCpuBuffer()[i] - doubles[i]));
        EXPECT_LT(errOsd, 1e-5);
        EXPECT_GT(polarSamples, 50);
        EXPECT_LT(errPolar, 1e-12) << m.name;
        EXPECT_LT(errFar, 1e-12) << m.name;
        std::printf(
            "%s mode all: patches at the level-%d vertices against the refined UVs: "
            "polar %.2e (%d vertices), Far %.2e; Osd (float) %.1e\n",
            m.name.c_str(), L, errPolar, polarSamples, errFar, errOsd);
    }
}

// A continuous channel at a pole whose 2-link is irregular (catmark_pole64's
// pole: its 1-2 quads are Far's patches over C^2PS level-1 points): UVs = (x,
// y) of the control points, so the limit UVs are the (x, y) of the limit
// surface there too, Far's quads included.
TEST(FVarPatches, IrregularPoleContinuousUVsAreTheLimitXY) {
    ControlMesh m = test::LoadShape("catmark_pole64.obj");
    FVarChannel uv;
    uv.numValues = m.numVertices;
    uv.valueIndices = m.faceVertices;
    for (int v = 0; v < m.numVertices; ++v)
        uv.values.insert(uv.values.end(), {m.positions[3 * v], m.positions[3 * v + 1]});
    m.fvarChannels = {uv};
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner r(m);
    ASSERT_GE(r.GetNumPoles(), 1);
    auto T = FVarTable(r);
    auto const& poles = internal::PolarPatchTableAccess::GetPolePatches(*T);
    auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(*T);
    ASSERT_TRUE(poles[0].farQuads);
    ASSERT_TRUE(T->IsFVarChannelPolar(0, 0));
    PolarPatchMap map(*T);
    std::vector<double> pts = T->ComputePoints(m.positions);
    std::vector<double> uvs = T->ComputeFVarPoints(m.fvarChannels[0].values, 0);
    double err[4] = {0, 0, 0, 0};
    for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
        if (regions[F].kind == 0)
            continue;
        for (double u : kUV)
            for (double v : kUV) {
                Handle h;
                double s, t, P[3], UV[2];
                ASSERT_TRUE(internal::FindPatchST(map, F, u, v, &h, &s, &t));
                T->EvaluateAtPatchCoord(h, s, t, pts, P);
                T->EvaluateFaceVaryingAtPatchCoord(h, s, t, uvs, 0, UV);
                double& e = err[regions[F].kind];
                e = std::max({e, std::fabs(UV[0] - P[0]), std::fabs(UV[1] - P[1])});
            }
    }
    EXPECT_LT(err[1], 1e-12);
    EXPECT_LT(err[2], 1e-12);
    EXPECT_LT(err[3], 1e-12);
    std::printf(
        "catmark_pole64 (irregular 2-link), UVs = (x, y): |UV - (x, y)| polar cells "
        "%.2e / %.2e, Far's 1-2 quads %.2e\n",
        err[1], err[2], err[3]);
}

}  // namespace
}  // namespace far_polar
