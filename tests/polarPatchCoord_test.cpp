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
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/objIO.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/ptexLimitEvaluator.h"
#include "testUtils.h"
#include "uvMeshes.h"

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

// Max over k of |a_k - b_k| / scale, three doubles each.
double maxRel(Vec3 const* a, Vec3 const* b, int first, int last, double scale) {
    double e = 0.0;
    for (int d = first; d < last; ++d)
        e = std::max(e, dist(a[d].data(), b[d].data()) / scale);
    return e;
}

// (2) In the pole corners of globes (the unit globe of the issue, and a
// valence-7 one) the derivatives of Evaluate(coord) are the ptex ones in
// Far's convention (the corner is a sub-face of its fan triangle: twice the
// normalized corner's), checked against central differences of P (first) and
// of the first derivatives (second) off the diagonal u = v, and they equal
// PtexLimitEvaluator's (Surface's) everywhere in the corners, the diagonal and
// the pole included.
TEST(PolarPatchCoord, PoleCornersGivePtexDerivativesAgainstFiniteDifferences) {
    for (ControlMesh const& mesh : {ReadObj(test::DataPath("globe.obj")), test::Globe(7, 4)}) {
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        PolarSurfaceFactory factory(refiner);
        PtexLimitEvaluator eval(factory, mesh.positions);
        auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(*T);
        std::mt19937 rng(29);
        std::uniform_real_distribution<double> U(0.005, 0.995);
        double const h1 = 1e-6, h2 = 1e-5;
        double fd1 = 0.0, fd2 = 0.0, vsEval = 0.0, vsEvalPole = 0.0;
        int corners = 0, samples = 0;
        auto at = [&](int F, double u, double v, Vec3* D) {
            T->Evaluate(map.FindPatch(F, u, v), pts, D[0].data(), D[1].data(), D[2].data(),
                        D[3].data(), D[4].data(), D[5].data());
        };
        for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
            if (regions[F].kind != 2)
                continue;
            ++corners;
            for (int i = 0; i < 24; ++i) {
                double u = U(rng), v = U(rng);
                if (i == 0)
                    u = v;  // the diagonal: no differences, Surface's side of it
                else if (std::fabs(u - v) < 0.01)
                    continue;
                PolarPatchCoord c = map.FindPatch(F, u, v);
                ASSERT_TRUE(c.IsPoleCorner() && !c.IsPole());
                Vec3 D[6], E[6];
                at(F, u, v, D);
                ASSERT_TRUE(eval.Evaluate({F, u, v}, E[0].data(), E[1].data(), E[2].data(),
                                          E[3].data(), E[4].data(), E[5].data()));
                double s1 = std::max(norm(D[1].data()), norm(D[2].data()));
                double s2 = std::max({norm(D[3].data()), norm(D[4].data()), norm(D[5].data())});
                vsEval = std::max({vsEval, maxRel(D, E, 0, 1, 1.0), maxRel(D, E, 1, 3, s1),
                                   maxRel(D, E, 3, 6, s2)});
                if (i == 0)
                    continue;
                ++samples;
                Vec3 A[6], B[6], F1[3], F2[3];
                for (int dir = 0; dir < 2; ++dir) {
                    double du = dir ? 0.0 : 1.0, dv = dir ? 1.0 : 0.0;
                    at(F, u + h1 * du, v + h1 * dv, A);
                    at(F, u - h1 * du, v - h1 * dv, B);
                    for (int x = 0; x < 3; ++x)  // Far's factor 2 on a sub-face
                        F1[1 + dir][x] = 2.0 * (A[0][x] - B[0][x]) / (2 * h1);
                    at(F, u + h2 * du, v + h2 * dv, A);
                    at(F, u - h2 * du, v - h2 * dv, B);
                    for (int x = 0; x < 3; ++x) {
                        // d/du of Du -> Duu; d/dv of Dv -> Dvv; d/dv of Du -> Duv
                        if (dir == 0)
                            F2[0][x] = 2.0 * (A[1][x] - B[1][x]) / (2 * h2);
                        else {
                            F2[2][x] = 2.0 * (A[2][x] - B[2][x]) / (2 * h2);
                            F2[1][x] = 2.0 * (A[1][x] - B[1][x]) / (2 * h2);
                        }
                    }
                }
                fd1 = std::max(fd1, maxRel(D, F1, 1, 3, s1));
                Vec3 S[6] = {D[0], D[0], D[0], F2[0], F2[1], F2[2]};
                fd2 = std::max(fd2, maxRel(D, S, 3, 6, s2));
            }
            // The pole.
            PolarPatchCoord c = map.FindPatch(F, 0.0, 0.0);
            ASSERT_TRUE(c.IsPole());
            Vec3 D[6], E[6];
            T->Evaluate(c, pts, D[0].data(), D[1].data(), D[2].data(), D[3].data(), D[4].data(),
                        D[5].data());
            ASSERT_TRUE(eval.Evaluate({F, 0.0, 0.0}, E[0].data(), E[1].data(), E[2].data(),
                                      E[3].data(), E[4].data(), E[5].data()));
            double s1 = std::max(norm(E[1].data()), norm(E[2].data()));
            double s2 = std::max({norm(E[3].data()), norm(E[4].data()), norm(E[5].data())});
            vsEvalPole = std::max({vsEvalPole, maxRel(D, E, 0, 1, 1.0), maxRel(D, E, 1, 3, s1),
                                   maxRel(D, E, 3, 6, s2)});
        }
        std::printf(
            "%s: %d pole corners, %d samples: ptex derivatives vs central differences "
            "%.1e (first), %.1e (second); vs PtexLimitEvaluator %.1e, at the pole %.1e "
            "(relative)\n",
            mesh.name.c_str(), corners, samples, fd1, fd2, vsEval, vsEvalPole);
        EXPECT_GT(samples, 20 * corners);
        EXPECT_LE(fd1, 1e-6) << mesh.name;
        EXPECT_LE(fd2, 1e-5) << mesh.name;
        EXPECT_LE(vsEval, 1e-12) << mesh.name;
        EXPECT_LE(vsEvalPole, 1e-12) << mesh.name;
    }
}

// The Osd path: Osd::CpuEvaluator::EvalPatches at GetOsdPatchCoord() (float),
// then ConvertToPtexDerivatives, gives Evaluate(coord)'s ptex derivatives to
// float rounding; the same conversion of double (s, t) derivatives
// (EvaluateAtPatchCoord at the coordinate's (s, t)) gives them to rounding. At
// the pole Du, Duu are converted and Dv, Duv, Dvv are NaN (one patch cannot
// give them).
TEST(PolarPatchCoord, OsdDerivativesConvertToPtexDerivatives) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    auto T = PolarPatchTableFactory::Create(refiner);
    PolarPatchMap map(*T);
    std::vector<double> pts = T->ComputePoints(mesh.positions);
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<PolarPatchCoord> coords;
    for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
        for (int i = 0; i < 8; ++i)
            coords.push_back(map.FindPatch(F, U(rng), U(rng)));
        coords.push_back(map.FindPatch(F, 0.0, 0.0));
    }
    int n = (int)coords.size();
    // Osd, float.
    std::vector<float> fp(pts.begin(), pts.end());
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(3, T->GetNumPoints()));
    src->UpdateData(fp.data(), 0, T->GetNumPoints());
    std::unique_ptr<Osd::CpuVertexBuffer> out[6];
    for (auto& o : out)
        o.reset(Osd::CpuVertexBuffer::Create(3, n));
    struct Coords {
        std::vector<Osd::PatchCoord> c;
        Osd::PatchCoord* BindCpuBuffer() { return c.data(); }
    } oc;
    for (PolarPatchCoord const& c : coords)
        oc.c.push_back(c.GetOsdPatchCoord());
    Osd::BufferDescriptor d(0, 3, 3);
    ASSERT_TRUE(Osd::CpuEvaluator::EvalPatches(src.get(), d, out[0].get(), d, out[1].get(), d,
                                               out[2].get(), d, out[3].get(), d, out[4].get(), d,
                                               out[5].get(), d, n, &oc, T.get()));
    float* f[6];
    for (int k = 0; k < 6; ++k)
        f[k] = out[k]->BindCpuBuffer();
    ConvertToPtexDerivatives(coords.data(), n, 3, 3, f[1], f[2], f[3], f[4], f[5]);
    double worstFloat = 0.0, worstDouble = 0.0, worstFloat2 = 0.0, worstDouble2 = 0.0;
    int poles = 0, corners = 0;
    for (int i = 0; i < n; ++i) {
        PolarPatchCoord const& c = coords[i];
        Vec3 D[6], S[6];
        T->Evaluate(c, pts, D[0].data(), D[1].data(), D[2].data(), D[3].data(), D[4].data(),
                    D[5].data());
        T->EvaluateAtPatchCoord(c.GetPatchHandle(), c.GetPatchS(), c.GetPatchT(), pts, S[0].data(),
                                S[1].data(), S[2].data(), S[3].data(), S[4].data(), S[5].data());
        double* s[6];
        for (int k = 0; k < 6; ++k)
            s[k] = S[k].data();
        ConvertToPtexDerivatives(&c, 1, 3, 3, s[1], s[2], s[3], s[4], s[5]);
        Vec3 O[6];
        for (int k = 0; k < 6; ++k)
            for (int x = 0; x < 3; ++x)
                O[k][x] = f[k][3 * i + x];
        corners += c.IsPoleCorner();
        // Which derivatives one patch gives: all but at the pole.
        int const have[6] = {1, 1, !c.IsPole(), 1, !c.IsPole(), !c.IsPole()};
        for (int k = 0; k < 6; ++k) {
            if (!have[k]) {
                EXPECT_TRUE(std::isnan(O[k][0]) && std::isnan(S[k][0])) << i << " " << k;
                continue;
            }
            double scale = std::max(norm(D[k].data()), 1.0);
            double& wf = k < 3 ? worstFloat : worstFloat2;
            wf = std::max(wf, dist(O[k].data(), D[k].data()) / scale);
            double& wd = k < 3 ? worstDouble : worstDouble2;
            wd = std::max(wd, dist(S[k].data(), D[k].data()) / scale);
        }
        poles += c.IsPole();
    }
    std::printf(
        "globe: %d coords (%d in pole corners, %d poles): ConvertToPtexDerivatives vs "
        "Evaluate(coord), relative: of Osd's float P, Du, Dv %.1e (second derivatives "
        "%.1e: float), of double (s, t) ones %.1e (second %.1e)\n",
        n, corners, poles, worstFloat, worstFloat2, worstDouble, worstDouble2);
    EXPECT_EQ(poles, 40);
    EXPECT_GT(corners, 300);
    EXPECT_LE(worstFloat, 1e-4);
    EXPECT_LE(worstDouble, 1e-12);
    // The chain rule on summed derivatives against on weights: near the
    // corner's edges the terms P_t t_vv (t_vv ~ 1/v^3) cancel to 1e-10.
    EXPECT_LE(worstDouble2, 1e-9);
}

// Why the trap matters (the numbers, unit globe): Far's idiom taken
// literally on the patch table, ptex (u, v) as the patch's (s, t), lands
// elsewhere in the pole corners; with the right (s, t) but without the chain
// rule the tangents are far from the ptex ones. (These calls compile only
// under their explicit *AtPatchCoord names.)
TEST(PolarPatchCoord, PtexAsPatchCoordinatesIsWrongInPoleCorners) {
    ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
    PolarRefiner refiner(mesh);
    auto T = PolarPatchTableFactory::Create(refiner);
    PolarPatchMap map(*T);
    std::vector<double> pts = T->ComputePoints(mesh.positions);
    auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(*T);
    double position = 0.0, tangent = 0.0;
    for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
        if (regions[F].kind != 2)
            continue;
        for (int i = 1; i < 8; ++i)
            for (int l = 1; l < 8; ++l) {
                double u = l / 8.0, v = i / 8.0 + 1.0 / 64;
                PolarPatchCoord c = map.FindPatch(F, u, v);
                Vec3 P, Du, Dv, Q, Ds, Dt;
                T->Evaluate(c, pts, P.data(), Du.data(), Dv.data());
                T->EvaluateAtPatchCoord(c.GetPatchHandle(), c.GetPatchS(), c.GetPatchT(), pts,
                                        Q.data(), Ds.data(), Dt.data());
                EXPECT_LE(dist(P.data(), Q.data()), 1e-15);  // the right (s, t): the same point
                Vec3 W;
                T->EvaluateAtPatchCoord(c.GetPatchHandle(), u, v, pts, W.data());
                position = std::max(position, dist(W.data(), P.data()));
                tangent = std::max({tangent, dist(Ds.data(), Du.data()) / norm(Du.data()),
                                    dist(Dt.data(), Dv.data()) / norm(Dv.data())});
            }
    }
    std::printf(
        "globe pole corners: ptex (u, v) as (s, t): %.3f off; (s, t) derivatives as "
        "ptex ones: %.0f%% off\n",
        position, 100 * tangent);
    EXPECT_GT(position, 0.01);
    EXPECT_GT(tangent, 0.5);
}

// Face-varying: EvaluateFaceVarying(coord) gives the ptex derivatives of the
// channel's values in the pole corners, against central differences (times
// 2, Far's factor on the corner sub-face), where all difference points lie in
// the coordinate's patch: on a dome whose UVs are continuous at the pole
// (C^2PS patches of the values) and on a UV sphere with a seam at every spoke
// (the linear fan rule's bilinear cells, C0 across their edges). At the pole
// the value is the patches' and the weights span the two edge patches.
TEST(PolarPatchCoord, FaceVaryingPoleCornersGivePtexDerivatives) {
    ControlMesh dome = test::UvDome(7, 4, 0.2);
    dome.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_NONE);
    for (ControlMesh const& mesh : {dome, test::UvSphere(8, 6)}) {
        PolarRefiner refiner(mesh);
        PolarPatchTableOptions opt;
        opt.generateFVarTables = true;
        auto T = PolarPatchTableFactory::Create(refiner, opt);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputeFVarPoints(mesh.fvarChannels[0].values, 0);
        auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(*T);
        std::mt19937 rng(37);
        std::uniform_real_distribution<double> U(0.01, 0.99);
        double const h1 = 1e-6, h2 = 1e-5;
        double fd1 = 0.0, fd2 = 0.0, pole = 0.0;
        int samples = 0, poles = 0;
        using V6 = std::array<std::array<double, 2>, 6>;
        auto at = [&](PolarPatchCoord const& c, V6* D) {
            T->EvaluateFaceVarying(c, pts, 0, (*D)[0].data(), (*D)[1].data(), (*D)[2].data(),
                                   (*D)[3].data(), (*D)[4].data(), (*D)[5].data());
        };
        auto d2 = [](double const* a, double const* b) {
            return std::hypot(a[0] - b[0], a[1] - b[1]);
        };
        for (int F = 0; F < T->GetNumPtexFaces(); ++F) {
            if (regions[F].kind != 2)
                continue;
            for (int i = 0; i < 40; ++i) {
                double u = U(rng), v = U(rng);
                if (std::fabs(u - v) < 0.01)
                    continue;
                PolarPatchCoord c = map.FindPatch(F, u, v);
                int patch = c.GetPatchHandle().patchIndex;
                V6 D, A, B;
                at(c, &D);
                double s1 = std::max(std::hypot(D[1][0], D[1][1]), std::hypot(D[2][0], D[2][1]));
                double s2 = std::max({std::hypot(D[3][0], D[3][1]), std::hypot(D[4][0], D[4][1]),
                                      std::hypot(D[5][0], D[5][1]), 1e-3 * s1});
                bool same = true;
                double e1 = 0.0, e2 = 0.0;
                for (int dir = 0; dir < 2 && same; ++dir)
                    for (double h : {h1, h2}) {
                        double du = dir ? 0.0 : h, dv = dir ? h : 0.0;
                        PolarPatchCoord a = map.FindPatch(F, u + du, v + dv);
                        PolarPatchCoord b = map.FindPatch(F, u - du, v - dv);
                        same &= a.GetPatchHandle().patchIndex == patch &&
                                b.GetPatchHandle().patchIndex == patch;
                        at(a, &A), at(b, &B);
                        double f[2], g[2], q[2];
                        for (int x = 0; x < 2; ++x) {
                            f[x] = 2.0 * (A[0][x] - B[0][x]) / (2 * h);              // D[1 + dir]
                            g[x] = 2.0 * (A[1 + dir][x] - B[1 + dir][x]) / (2 * h);  // Duu, Dvv
                            q[x] = 2.0 * (A[1][x] - B[1][x]) / (2 * h);              // Duu or Duv
                        }
                        if (h == h1)
                            e1 = std::max(e1, d2(f, D[1 + dir].data()) / s1);
                        else
                            e2 = std::max({e2, d2(g, D[dir ? 5 : 3].data()) / s2,
                                           d2(q, D[dir ? 4 : 3].data()) / s2});
                    }
                if (!same)
                    continue;
                ++samples;
                fd1 = std::max(fd1, e1), fd2 = std::max(fd2, e2);
            }
            PolarPatchCoord c = map.FindPatch(F, 0.0, 0.0);
            ASSERT_TRUE(c.IsPole());
            V6 D;
            at(c, &D);
            Handle h;
            double s, t, raw[2];
            ASSERT_TRUE(internal::FindPatchST(map, F, 0.0, 0.0, &h, &s, &t));
            T->EvaluateFaceVaryingAtPatchCoord(h, s, t, pts, 0, raw);
            pole = std::max(pole, d2(raw, D[0].data()));
            for (int k = 1; k < 6; ++k)
                EXPECT_TRUE(std::isfinite(D[k][0] + D[k][1])) << mesh.name << " " << k;
            int idx[PolarPatchCoord::kMaxBasisPoints];
            double w[PolarPatchCoord::kMaxBasisPoints];
            EXPECT_EQ(T->EvaluateBasisFaceVarying(c, idx, w),
                      T->GetPatchFVarValues(c.GetPatchHandle()).size() +
                          T->GetPatchFVarValues(c.GetPolePatchHandle()).size());
            ++poles;
        }
        std::printf(
            "%s (%s at the pole): %d samples in %d pole corners: ptex derivatives "
            "vs central differences %.1e (first), %.1e (second); pole value vs the raw "
            "lookup's %.1e\n",
            mesh.name.c_str(), T->IsFVarChannelPolar(0) ? "C2PS" : "linear fan rule", samples,
            poles, fd1, fd2, pole);
        EXPECT_GT(samples, 10 * poles);
        EXPECT_LE(fd1, 1e-6) << mesh.name;
        EXPECT_LE(fd2, 1e-5) << mesh.name;
        EXPECT_LE(pole, 1e-14) << mesh.name;
    }
}

}  // namespace
}  // namespace far_polar
