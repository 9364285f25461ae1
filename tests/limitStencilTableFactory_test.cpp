//
// far_polar tests -- LimitStencilTableFactoryReal: Far's own
// LimitStencilTableFactory on the faces away from the poles (quads and the
// sub-faces of non-quads), the C^2PS vertex limits at the ptex locations of
// refined vertices, and the derivatives against finite differences in ptex
// (s, t) with Far's convention, pole corners included.
//
#include "far_polar/limitStencilTableFactory.h"
#include "farReference.h"
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/polePreparation.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;
using Factory = LimitStencilTableFactoryReal<double>;
using FarFactory = Far::LimitStencilTableFactoryReal<double>;

using test::MeshSize;

// Stencil i's value and derivatives applied to the control positions: 18 doubles
// (P, Du, Dv, Duu, Duv, Dvv; zero where the table has none).
std::vector<double> Apply(Far::LimitStencilTableReal<double> const& T,
                          std::vector<double> const& x) {
    int n = T.GetNumStencils();
    std::vector<double> out(18 * (size_t)n, 0.0);
    std::vector<double> const* w[6] = {&T.GetWeights(),    &T.GetDuWeights(),  &T.GetDvWeights(),
                                       &T.GetDuuWeights(), &T.GetDuvWeights(), &T.GetDvvWeights()};
    for (int i = 0; i < n; ++i) {
        int o = T.GetOffsets()[i];
        for (int d = 0; d < 6; ++d) {
            if (w[d]->empty())
                continue;
            for (int k = 0; k < T.GetSizes()[i]; ++k)
                for (int c = 0; c < 3; ++c)
                    out[18 * (size_t)i + 3 * d + c] +=
                        (*w[d])[o + k] * x[3 * (size_t)T.GetControlIndices()[o + k] + c];
        }
    }
    return out;
}

struct Locations {
    std::vector<std::vector<double>> s, t;
    Factory::LocationArrayVec arrays;
    void Add(int ptex, std::vector<double> ss, std::vector<double> tt) {
        s.push_back(std::move(ss));
        t.push_back(std::move(tt));
        Factory::LocationArray A;
        A.ptexIdx = ptex;
        A.numLocations = (int)s.back().size();
        arrays.push_back(A);
    }
    Factory::LocationArrayVec const& Get() {
        for (size_t i = 0; i < arrays.size(); ++i)
            arrays[i].s = s[i].data(), arrays[i].t = t[i].data();
        return arrays;
    }
};

// Ptex face -> control face.
std::vector<int> PtexFaceOwners(ControlMesh const& m) {
    std::vector<int> owner;
    for (int f = 0; f < (int)m.faceSizes.size(); ++f)
        owner.insert(owner.end(), m.faceSizes[f] == 4 ? 1 : m.faceSizes[f], f);
    return owner;
}

TEST(LimitStencilTableFactory, EqualsFarsOwnAwayFromThePoles) {
    ControlMesh mesh = ReadObj(test::DataPath("catmark_bishop.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory surfaces(refiner);
    std::vector<int> owner = PtexFaceOwners(mesh);
    // Locations on the ptex faces of non-polar faces whose Bfr surface is one
    // regular patch (Far's patch there is the same B-spline patch), every
    // sub-face of the non-polar triangles (irregular: Bfr's and Far's end caps
    // differ at their approximation level), and the others.
    Locations regular, subfaces, irregular;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int p = 0; p < (int)owner.size(); ++p) {
        int f = owner[p];
        if (surfaces.IsFacePolar(f))
            continue;
        Surface<double> s;
        ASSERT_TRUE(surfaces.InitVertexSurface(f, &s));
        Locations& L = mesh.faceSizes[f] != 4 ? subfaces : s.IsRegular() ? regular : irregular;
        std::vector<double> ss, tt;
        for (int i = 0; i < 3; ++i)
            ss.push_back(U(rng)), tt.push_back(U(rng));
        L.Add(p, ss, tt);
    }
    auto far = test::FarRefiner(mesh, 0);
    far->RefineAdaptive(Far::TopologyRefiner::AdaptiveOptions(6));
    Factory::Options o;
    o.generate2ndDerivatives = true;
    double size = MeshSize(mesh);
    // Regular: the same patch, equal to rounding. Irregular faces and the
    // sub-faces of triangles: Bfr's surface (approximation level 2) and Far's
    // adaptive patches (isolation 6, Gregory end caps) are two approximations
    // of the same limit; positions agree to 1e-3 of the size, first
    // derivatives to 0.2 of their size (a factor-2 convention error on the
    // sub-faces would be 0.5 or more).
    struct Case {
        char const* name;
        Locations* L;
        double tolerance[3];  // positions (of the size), D1, D2 (of their size)
    };
    for (Case c : {Case{"regular", &regular, {1e-12, 1e-12, 1e-12}},
                   Case{"subfaces", &subfaces, {1e-3, 0.2, 1e300}},
                   Case{"irregular", &irregular, {1e-3, 0.2, 1e300}}}) {
        SCOPED_TRACE(c.name);
        ASSERT_FALSE(c.L->arrays.empty());
        std::unique_ptr<Far::LimitStencilTableReal<double> const> ours(
            Factory::Create(refiner, c.L->Get(), o, &surfaces));
        std::unique_ptr<Far::LimitStencilTableReal<double> const> theirs(
            FarFactory::Create(*far, c.L->Get(), nullptr, nullptr, o));
        ASSERT_EQ(ours->GetNumStencils(), theirs->GetNumStencils());
        std::vector<double> a = Apply(*ours, mesh.positions), b = Apply(*theirs, mesh.positions);
        double worst[3] = {0, 0, 0}, scale[3] = {0, 0, 0};
        for (size_t i = 0; i < a.size(); ++i) {
            int order = (i % 18) < 3 ? 0 : (i % 18) < 9 ? 1 : 2;
            worst[order] = std::max(worst[order], std::fabs(a[i] - b[i]));
            scale[order] = std::max(scale[order], std::fabs(b[i]));
        }
        std::printf("%s: %d stencils, max |ours - Far| = %.2e, %.2e, %.2e of (size, |D1|, |D2|)\n",
                    c.name, ours->GetNumStencils(), worst[0] / size, worst[1] / scale[1],
                    worst[2] / scale[2]);
        EXPECT_LE(worst[0], c.tolerance[0] * size);
        EXPECT_LE(worst[1], c.tolerance[1] * scale[1]);
        EXPECT_LE(worst[2], c.tolerance[2] * scale[2]);
    }
}

TEST(LimitStencilTableFactory, EqualsVertexLimitsAtRefinedVertices) {
    for (char const* name : {"globe.obj", "catmark_bishop.obj"}) {
        SCOPED_TRACE(name);
        ControlMesh mesh = ReadObj(test::DataPath(name));
        PolarRefiner refiner(mesh);
        int L = 2;
        refiner.RefineUniform(L);
        auto table = PolarPatchTableFactory::Create(refiner);
        std::vector<PtexLocation> loc = ComputeVertexLocations(refiner, *table, L);
        VertexLimits lim =
            EvaluateLimits(CreateLimitRows(refiner, L), RefineExtended(refiner, mesh.positions, L));
        Locations locs;
        std::vector<int> which;
        for (size_t v = 0; v < loc.size(); ++v) {
            if (lim.kind[v] == LimitKind::Catmark)
                continue;  // Far's limit masks: Bfr (tested against Far above)
            locs.Add(loc[v].face, {loc[v].u}, {loc[v].v});
            which.push_back((int)v);
        }
        PolarSurfaceFactory surfaces(refiner,
                                     PolarSurfaceFactory::Options().SetApproxLevelSmooth(4));
        std::unique_ptr<Far::LimitStencilTableReal<double> const> T(
            Factory::Create(refiner, locs.Get(), Factory::Options(), &surfaces));
        std::vector<double> a = Apply(*T, mesh.positions);
        double worstP = 0.0, worstN = 0.0;
        for (size_t i = 0; i < which.size(); ++i) {
            double const* D = &a[18 * i];
            double n[3] = {D[4] * D[8] - D[5] * D[7], D[5] * D[6] - D[3] * D[8],
                           D[3] * D[7] - D[4] * D[6]};
            double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), dot = 0.0;
            for (int c = 0; c < 3; ++c) {
                worstP = std::max(worstP, std::fabs(D[c] - lim.position[3 * which[i] + c]));
                dot += n[c] / len * lim.normal[3 * which[i] + c];
            }
            worstN = std::max(worstN, 1.0 - std::fabs(dot));
        }
        std::printf("%s: %zu vertices: |P - limit| %.2e of the size, 1 - |n.n_limit| %.2e\n", name,
                    which.size(), worstP / MeshSize(mesh), worstN);
        EXPECT_LE(worstP, 1e-12 * MeshSize(mesh));
        EXPECT_LE(worstN, 1e-9);
    }
}

// Far's convention: derivatives with respect to the ptex (s, t) on quads and
// twice the normalized sub-face (s, t) on the sub-faces of non-quads; checked
// by central differences of the positions at random locations of every ptex
// face of the polar faces, the pole corners (off their diagonal) included.
TEST(LimitStencilTableFactory, DerivativesAreFarsPtexDerivativesOnPolarFaces) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    PolarSurfaceFactory surfaces(refiner);
    std::vector<int> owner = PtexFaceOwners(mesh);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> U(0.02, 0.98);
    double h = 1e-6;
    Locations locs;
    std::vector<double> factor;
    for (int p = 0; p < (int)owner.size(); ++p) {
        if (!surfaces.IsFacePolar(owner[p]))
            continue;
        double s, t;
        do {
            s = U(rng), t = U(rng);
        } while (std::fabs(s - t) < 0.02);
        locs.Add(p, {s, s + h, s - h, s, s}, {t, t, t, t + h, t - h});
        factor.push_back(mesh.faceSizes[owner[p]] == 4 ? 1.0 : 2.0);
    }
    std::unique_ptr<Far::LimitStencilTableReal<double> const> T(
        Factory::Create(refiner, locs.Get(), Factory::Options(), &surfaces));
    std::vector<double> a = Apply(*T, mesh.positions);
    double worst = 0.0;
    for (size_t i = 0; i < factor.size(); ++i) {
        double const* D = &a[18 * 5 * i];
        for (int dir = 0; dir < 2; ++dir) {
            double const* Pp = &a[18 * (5 * i + 1 + 2 * dir)];
            double const* Pm = &a[18 * (5 * i + 2 + 2 * dir)];
            double err = 0.0, len = 0.0;
            for (int c = 0; c < 3; ++c) {
                double fd = factor[i] * (Pp[c] - Pm[c]) / (2 * h);
                err += (fd - D[3 + 3 * dir + c]) * (fd - D[3 + 3 * dir + c]);
                len += D[3 + 3 * dir + c] * D[3 + 3 * dir + c];
            }
            worst = std::max(worst, std::sqrt(err / len));
        }
    }
    std::printf("%zu polar ptex faces: finite differences %.2e (relative)\n", factor.size(), worst);
    EXPECT_LE(worst, 1e-6);
}

// Random locations on every ptex face of a refiner's level 0 (the prepared
// cage's with a preparation).
Locations RandomLocations(PolarRefiner const& refiner, int perFace, unsigned seed) {
    Far::PtexIndices ptex(refiner.GetBaseFarRefiner());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Locations L;
    for (int p = 0; p < ptex.GetNumFaces(); ++p) {
        std::vector<double> s, t;
        for (int i = 0; i < perFace; ++i)
            s.push_back(U(rng)), t.push_back(U(rng));
        L.Add(p, s, t);
    }
    return L;
}

// Face-varying stencils on the polar faces too: on a dome whose UVs are the
// (x, y) of its control points (continuous at the pole, a smooth mode) the
// UV stencils applied to the UVs are the vertex stencils applied to the
// positions, in (x, y), with their derivatives, everywhere.
TEST(LimitStencilTableFactory, FaceVaryingStencilsOnPolarFacesAreTheSurfacesXY) {
    ControlMesh mesh = test::UvDome(9, 6, 0.1);
    mesh.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    PolarRefiner refiner(mesh);
    Locations locs = RandomLocations(refiner, 4, 21);
    Factory::Options o;
    o.generate2ndDerivatives = true;
    std::unique_ptr<Far::LimitStencilTableReal<double> const> V(
        Factory::Create(refiner, locs.Get(), o));
    o.interpolationMode = FarFactory::INTERPOLATE_FACE_VARYING;
    o.fvarChannel = 0;
    std::unique_ptr<Far::LimitStencilTableReal<double> const> F(
        Factory::Create(refiner, locs.Get(), o));
    EXPECT_EQ(F->GetNumControlVertices(), mesh.fvarChannels[0].numValues);
    std::vector<double> uv3;  // the UVs as 3-vectors (z = 0) for Apply
    for (size_t i = 0; i < mesh.fvarChannels[0].values.size(); i += 2)
        uv3.insert(uv3.end(),
                   {mesh.fvarChannels[0].values[i], mesh.fvarChannels[0].values[i + 1], 0.0});
    std::vector<double> a = Apply(*V, mesh.positions), b = Apply(*F, uv3);
    double worst = 0.0;
    for (size_t i = 0; i < a.size(); i += 3)
        worst = std::max({worst, std::fabs(a[i] - b[i]), std::fabs(a[i + 1] - b[i + 1])});
    EXPECT_LE(worst, 1e-11);
    std::printf("%d stencils: face-varying vs vertex (x, y) %.2e\n", F->GetNumStencils(), worst);
}

// A refiner with prepared poles (the cylinder's 32-gon caps poked into fans):
// the locations are on the prepared cage's ptex faces, the stencils on the
// original control points, and applied to them they give the surfaces of the
// prepared points (PrepareControlPoints).
TEST(LimitStencilTableFactory, PreparedRefinerStencilsAreOnTheOriginalPoints) {
    ControlMesh mesh = ReadObj(test::DataPath("cylinder_default.obj"));
    PolarRefiner::Options ro;
    ro.preparePoles = true;
    PolarRefiner refiner(mesh, ro);
    ASSERT_NE(refiner.GetPreparation(), nullptr);
    ASSERT_EQ(refiner.GetNumPoles(), 2);
    Locations locs = RandomLocations(refiner, 3, 8);
    Factory::Options o;
    std::unique_ptr<Far::LimitStencilTableReal<double> const> T(
        Factory::Create(refiner, locs.Get(), o));
    EXPECT_EQ(T->GetNumControlVertices(), mesh.numVertices);
    std::vector<double> got = Apply(*T, mesh.positions);
    std::vector<double> prepared = PrepareControlPoints(refiner, mesh.positions);
    PolarSurfaceFactory factory(refiner);
    Far::PtexIndices ptex(refiner.GetBaseFarRefiner());
    double worst = 0.0;
    int row = 0, polar = 0;
    for (auto const& A : locs.Get()) {
        int face = 0;
        while (face + 1 < factory.GetNumFaces() && ptex.GetFaceId(face + 1) <= A.ptexIdx)
            ++face;
        Surface<double> s;
        ASSERT_TRUE(factory.InitVertexSurface(face, &s));
        polar += s.IsPolar();
        std::vector<double> pp(3 * (size_t)s.GetNumPatchPoints());
        s.PreparePatchPoints(prepared.data(), 3, pp.data(), 3);
        for (int i = 0; i < A.numLocations; ++i, ++row) {
            double st[2] = {A.s[i], A.t[i]}, uv[2] = {st[0], st[1]}, P[3], Du[3], Dv[3];
            if (s.GetParameterization().HasSubFaces())
                s.GetParameterization().ConvertNormalizedSubFaceToCoord(
                    A.ptexIdx - ptex.GetFaceId(face), st, uv);
            s.Evaluate(uv, pp.data(), 3, P, Du, Dv);
            for (int c = 0; c < 3; ++c)
                worst = std::max({worst, std::fabs(got[18 * (size_t)row + c] - P[c]),
                                  std::fabs(got[18 * (size_t)row + 3 + c] - Du[c]),
                                  std::fabs(got[18 * (size_t)row + 6 + c] - Dv[c])});
        }
    }
    EXPECT_GT(polar, 0);
    EXPECT_LE(worst, 1e-12 * MeshSize(mesh));
    std::printf("%d stencils of a prepared refiner: vs its surfaces %.2e of the size\n", row,
                worst / MeshSize(mesh));
}

TEST(LimitStencilTableFactory, OptionsAndErrors) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    Locations locs;
    locs.Add(0, {0.5}, {0.5});
    Factory::Options o;
    o.generate1stDerivatives = false;
    std::unique_ptr<Far::LimitStencilTableReal<double> const> T(
        Factory::Create(refiner, locs.Get(), o));
    EXPECT_EQ(T->GetNumStencils(), 1);
    EXPECT_TRUE(T->GetDuWeights().empty());
    double sum = 0.0;
    for (double w : T->GetWeights())
        sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    Locations bad;
    bad.Add(100000, {0.5}, {0.5});
    EXPECT_THROW(Factory::Create(refiner, bad.Get()), Error);
    o.interpolationMode = FarFactory::INTERPOLATE_FACE_VARYING;
    EXPECT_THROW(Factory::Create(refiner, locs.Get(), o), Error);  // globe.obj has no UVs
}

}  // namespace
}  // namespace far_polar
