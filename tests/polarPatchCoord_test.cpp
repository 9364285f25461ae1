//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PolarPatchCoord: Far's ptex idiom (PatchMap::FindPatch, then EvaluateBasis
// at the location) through PolarPatchMap and PolarPatchTable gives Far's
// numbers away from the poles and ptex derivatives in the pole corners; the
// idiom with the patch's own (s, t) does not compile.
//
#include "far_polar/polarPatchCoord.h"
#include "farReference.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/objIO.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/ptexLimitEvaluator.h"
#include "testUtils.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <type_traits>
#include <utility>

namespace far_polar {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
using Handle = PolarPatchTable::PatchHandle;
using Vec3 = std::array<double, 3>;

//------------------------------------------------------------------------------
// (3) The trap does not compile.

static_assert(!std::is_convertible<PolarPatchCoord, Osd::PatchCoord>::value,
              "a PolarPatchCoord must not pass for an Osd::PatchCoord");
static_assert(!std::is_convertible<PolarPatchCoord, Handle>::value,
              "a PolarPatchCoord must not pass for a patch handle");
static_assert(!std::is_constructible<Osd::PatchCoord, PolarPatchCoord, float, float>::value,
              "Osd::PatchCoord(coord, u, v) must not compile");

// Far's idiom on PolarPatchTable: EvaluateBasis(handle, u, v, wP, wDu, wDv).
template <class T, class = void>
struct HandleBasis : std::false_type {};
template <class T>
struct HandleBasis<T, std::void_t<decltype(std::declval<T const&>().EvaluateBasis(
                          std::declval<Handle const&>(), 0.5, 0.5, (double*)nullptr,
                          (double*)nullptr, (double*)nullptr))>> : std::true_type {};
// Evaluate(handle, u, v, points, P, Du, Dv).
template <class T, class = void>
struct HandleEvaluate : std::false_type {};
template <class T>
struct HandleEvaluate<
    T, std::void_t<decltype(std::declval<T const&>().Evaluate(
           std::declval<Handle const&>(), 0.5, 0.5, std::declval<std::vector<double> const&>(),
           (double*)nullptr, (double*)nullptr, (double*)nullptr))>> : std::true_type {};
// EvaluateBasisFaceVarying(handle, u, v, wP, wDu, wDv).
template <class T, class = void>
struct HandleFVarBasis : std::false_type {};
template <class T>
struct HandleFVarBasis<T, std::void_t<decltype(std::declval<T const&>().EvaluateBasisFaceVarying(
                              std::declval<Handle const&>(), 0.5, 0.5, (double*)nullptr,
                              (double*)nullptr, (double*)nullptr))>> : std::true_type {};
// EvaluateFaceVarying(handle, u, v, points, channel, P, Du, Dv).
template <class T, class = void>
struct HandleFVarEvaluate : std::false_type {};
template <class T>
struct HandleFVarEvaluate<
    T, std::void_t<decltype(std::declval<T const&>().EvaluateFaceVarying(
           std::declval<Handle const&>(), 0.5, 0.5, std::declval<std::vector<double> const&>(), 0,
           (double*)nullptr, (double*)nullptr, (double*)nullptr))>> : std::true_type {};
// EvaluateBasis(coord, wP, wDu, wDv): Far's shape with the coordinate, whose
// weights would then be applied to the handle's points (two patches at the
// pole): it needs the indices.
template <class T, class = void>
struct CoordBasisNoIndices : std::false_type {};
template <class T>
struct CoordBasisNoIndices<T, std::void_t<decltype(std::declval<T const&>().EvaluateBasis(
                                  std::declval<PolarPatchCoord const&>(), (double*)nullptr,
                                  (double*)nullptr, (double*)nullptr))>> : std::true_type {};
// The right path (the detectors are not vacuous).
template <class T, class = void>
struct CoordBasis : std::false_type {};
template <class T>
struct CoordBasis<T, std::void_t<decltype(std::declval<T const&>().EvaluateBasis(
                         std::declval<PolarPatchCoord const&>(), (int*)nullptr, (double*)nullptr,
                         (double*)nullptr, (double*)nullptr))>> : std::true_type {};
template <class T, class = void>
struct CoordEvaluate : std::false_type {};
template <class T>
struct CoordEvaluate<
    T, std::void_t<decltype(std::declval<T const&>().Evaluate(
           std::declval<PolarPatchCoord const&>(), std::declval<std::vector<double> const&>(),
           (double*)nullptr, (double*)nullptr, (double*)nullptr))>> : std::true_type {};
// Far::PatchTable's own EvaluateBasis<double>(X, u, v, wP).
template <class T, class X, class = void>
struct FarBasis : std::false_type {};
template <class T, class X>
struct FarBasis<T, X,
                std::void_t<decltype(std::declval<T const&>().template EvaluateBasis<double>(
                    std::declval<X const&>(), 0.5, 0.5, (double*)nullptr))>> : std::true_type {};

static_assert(!HandleBasis<PolarPatchTable>::value, "EvaluateBasis(handle, u, v) compiles");
static_assert(!HandleEvaluate<PolarPatchTable>::value, "Evaluate(handle, u, v) compiles");
static_assert(!HandleFVarBasis<PolarPatchTable>::value,
              "EvaluateBasisFaceVarying(handle, u, v) compiles");
static_assert(!HandleFVarEvaluate<PolarPatchTable>::value,
              "EvaluateFaceVarying(handle, u, v) compiles");
static_assert(!CoordBasisNoIndices<PolarPatchTable>::value,
              "EvaluateBasis(coord, wP, ...) without indices compiles");
static_assert(CoordBasis<PolarPatchTable>::value, "the detector is broken");
static_assert(CoordEvaluate<PolarPatchTable>::value, "the detector is broken");
static_assert(!FarBasis<Far::PatchTable, PolarPatchCoord>::value,
              "Far::PatchTable::EvaluateBasis(coord, ...) compiles");
static_assert(FarBasis<Far::PatchTable, Handle>::value, "the detector is broken");

//------------------------------------------------------------------------------

double dist(double const* a, double const* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}
double norm(double const* a) {
    return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// Far alone on the mesh, the options PolarPatchTableFactory uses by default:
// its table, map and points (control, then refined and local).
struct FarAlone {
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::unique_ptr<Far::PatchTable> table;
    std::unique_ptr<Far::PatchMap> map;
    std::vector<double> points;
};

FarAlone farAlone(ControlMesh const& mesh, int isolation) {
    FarAlone F;
    F.refiner = test::FarRefiner(mesh, 0);
    Far::PatchTableFactory::Options po(isolation);
    po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    po.SetPatchPrecision<double>();
    F.refiner->RefineAdaptive(po.GetRefineAdaptiveOptions());
    F.table.reset(Far::PatchTableFactory::Create(*F.refiner, po));
    using STF = Far::StencilTableFactoryReal<double>;
    STF::Options so;
    so.generateIntermediateLevels = true;
    std::unique_ptr<Far::StencilTableReal<double> const> st(STF::Create(*F.refiner, so));
    if (auto const* lp = F.table->GetLocalPointStencilTable<double>())
        st.reset(STF::AppendLocalPointStencilTable(*F.refiner, st.get(), lp));
    F.points = mesh.positions;
    std::vector<double> refined = test::ApplyTable(*st, mesh.positions);
    F.points.insert(F.points.end(), refined.begin(), refined.end());
    F.map.reset(new Far::PatchMap(*F.table));
    return F;
}

// (1) Far's idiom through PolarPatchCoord equals Far's on meshes without
// poles, quads and sub-faces of non-quads: P and all five derivatives, by
// EvaluateBasis(coord) weights on the indices it names and by Evaluate(coord).
TEST(PolarPatchCoord, FarIdiomEqualsFarPatchTableWithoutPoles) {
    int allSubFaces = 0;
    for (char const* name : {"catmark_nonquads.obj", "catmark_fan.obj", "catmark_xord_interior.obj",
                             "catmark_smoothtris0.obj", "catmark_pyramid.obj"}) {
        ControlMesh mesh = test::LoadShape(name);
        PolarRefiner refiner(mesh);
        PolarPatchTableFactory::Options opt;
        auto T = PolarPatchTableFactory::Create(refiner, opt);
        ASSERT_EQ(refiner.GetNumPoles(), 0) << name;
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        FarAlone far = farAlone(mesh, opt.isolationLevel);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        double worst[6] = {0, 0, 0, 0, 0, 0}, worstEval = 0.0;
        int samples = 0, subFaces = 0;
        std::vector<int> faceOf;  // ptex face -> control face size
        for (int n : mesh.faceSizes)
            faceOf.insert(faceOf.end(), n == 4 ? 1 : n, n);
        for (int F = 0; F < T->GetNumPtexFaces(); ++F)
            for (int i = 0; i < 6; ++i, ++samples) {
                double u = i == 0 ? 0.0 : U(rng), v = i == 1 ? 1.0 : U(rng);
                subFaces += faceOf[F] != 4;
                // Far's idiom, on Far's own table.
                Handle const* h = far.map->FindPatch(F, u, v);
                ASSERT_NE(h, nullptr);
                double fw[6][20];
                far.table->EvaluateBasis<double>(*h, u, v, fw[0], fw[1], fw[2], fw[3], fw[4],
                                                 fw[5]);
                Far::ConstIndexArray fcv = far.table->GetPatchVertices(*h);
                // The same through PolarPatchCoord.
                PolarPatchCoord c = map.FindPatch(F, u, v);
                EXPECT_FALSE(c.IsPoleCorner());
                int idx[PolarPatchCoord::kMaxBasisPoints];
                double w[6][PolarPatchCoord::kMaxBasisPoints];
                int n = T->EvaluateBasis(c, idx, w[0], w[1], w[2], w[3], w[4], w[5]);
                ASSERT_EQ(n, fcv.size());
                Vec3 E[6];
                T->Evaluate(c, pts, E[0].data(), E[1].data(), E[2].data(), E[3].data(), E[4].data(),
                            E[5].data());
                for (int d = 0; d < 6; ++d) {
                    Vec3 A = {0, 0, 0}, B = {0, 0, 0};
                    for (int k = 0; k < n; ++k)
                        for (int x = 0; x < 3; ++x) {
                            A[x] += fw[d][k] * far.points[3 * (size_t)fcv[k] + x];
                            B[x] += w[d][k] * pts[3 * (size_t)idx[k] + x];
                        }
                    double scale = std::max(norm(A.data()), 1.0);
                    worst[d] = std::max(worst[d], dist(A.data(), B.data()) / scale);
                    worstEval = std::max(worstEval, dist(B.data(), E[d].data()) / scale);
                }
            }
        std::printf(
            "%s: %d samples (%d on sub-faces), max |ours - Far| / max(|Far|, 1): P %.1e, "
            "Du %.1e, Dv %.1e, Duu %.1e, Duv %.1e, Dvv %.1e; Evaluate vs weights %.1e\n",
            name, samples, subFaces, worst[0], worst[1], worst[2], worst[3], worst[4], worst[5],
            worstEval);
        for (int d = 0; d < 6; ++d)
            EXPECT_LE(worst[d], 1e-12) << name << " derivative " << d;
        EXPECT_LE(worstEval, 1e-14) << name;
        allSubFaces += subFaces;
    }
    EXPECT_GT(allSubFaces, 1000);
}

}  // namespace
}  // namespace far_polar
