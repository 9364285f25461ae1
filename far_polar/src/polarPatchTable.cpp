//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PolarPatchTable: points, basis evaluation in double, Far tables of its
// stencils; RefinePolarRings (the ring refinement alone, on values).
//
#include "far_polar/polarPatchTable.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/internal/polarPatchData.h"
#include "polarRings.h"
#include "weightedSums.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace far_polar {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;

PolarPatchTable::PolarPatchTable() = default;
PolarPatchTable::~PolarPatchTable() = default;

PolarPatchTable::PatchHandle PolarPatchTable::GetPatchHandle(int patch) const {
    FAR_POLAR_CHECK(patch >= 0 && patch < GetNumPatches(), "GetPatchHandle: no such patch");
    PatchHandle h;
    for (int a = 0; a < (int)_arrays.size(); ++a) {
        Osd::PatchArray const& A = _arrays[a];
        if (patch >= A.primitiveIdBase && patch < A.primitiveIdBase + A.numPatches) {
            h.arrayIndex = a;
            h.patchIndex = patch;
            h.vertIndex = A.indexBase + A.stride * (patch - A.primitiveIdBase);
            return h;
        }
    }
    FAR_POLAR_CHECK(false, "GetPatchHandle: patch in no array");
    return h;
}

int const* PolarPatchTable::GetPatchVertices(PatchHandle const& h, int* count) const {
    FAR_POLAR_CHECK(h.arrayIndex >= 0 && h.arrayIndex < (int)_arrays.size(),
                    "GetPatchVertices: the handle's patch array does not exist");
    Osd::PatchArray const& A = _arrays[h.arrayIndex];
    FAR_POLAR_CHECK(
        h.patchIndex >= A.primitiveIdBase && h.patchIndex < A.primitiveIdBase + A.numPatches,
        "GetPatchVertices: the handle's patch is not in its array");
    *count = A.desc.GetNumControlVertices();
    return _indices.data() + A.indexBase + A.stride * (h.patchIndex - A.primitiveIdBase);
}

namespace {

// Uniform cubic B-spline basis and its first two derivatives at t.
void bspline(double t, double B[4], double D1[4], double D2[4]) {
    double t2 = t * t, t3 = t2 * t, s = 1.0 - t;
    B[0] = s * s * s / 6.0;
    B[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
    B[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
    B[3] = t3 / 6.0;
    D1[0] = -0.5 * s * s;
    D1[1] = 1.5 * t2 - 2.0 * t;
    D1[2] = -1.5 * t2 + t + 0.5;
    D1[3] = 0.5 * t2;
    D2[0] = s;
    D2[1] = 3.0 * t - 2.0;
    D2[2] = -3.0 * t + 1.0;
    D2[3] = t;
}

}  // namespace

int PolarPatchTable::EvaluateBasisAtPatchCoord(PatchHandle const& h, double s, double t,
                                               double wP[], double wDs[], double wDt[],
                                               double wDss[], double wDst[], double wDtt[]) const {
    FAR_POLAR_CHECK(h.patchIndex >= 0 && h.patchIndex < GetNumPatches() && h.arrayIndex >= 0 &&
                        h.arrayIndex < (int)_arrays.size(),
                    "EvaluateBasis: the handle's patch does not exist");
    if (h.patchIndex < _numFarPatches) {
        _far->EvaluateBasis<double>(h, s, t, wP, wDs, wDt, wDss, wDst, wDtt);
        return _arrays[h.arrayIndex].desc.GetNumControlVertices();
    }
    Far::PatchParam const& param = _params[h.patchIndex];
    double u = s, v = t;
    param.Normalize(u, v);
    // Derivatives scaled as Far's and Osd's basis evaluation scale them:
    // 2^depth (for sub-faces of non-quads that is twice the sub-face's own
    // parameter; Far and Osd agree on it).
    double scale = double(1 << param.GetDepth());
    double Bu[4], Du[4], DDu[4], Bv[4], Dv[4], DDv[4];
    bspline(u, Bu, Du, DDu);
    bspline(v, Bv, Dv, DDv);
    for (int i = 0; i < 4; ++i)
        for (int l = 0; l < 4; ++l) {
            int k = 4 * i + l;
            wP[k] = Bu[l] * Bv[i];
            if (wDs)
                wDs[k] = scale * Du[l] * Bv[i];
            if (wDt)
                wDt[k] = scale * Bu[l] * Dv[i];
            if (wDss)
                wDss[k] = scale * scale * DDu[l] * Bv[i];
            if (wDst)
                wDst[k] = scale * scale * Du[l] * Dv[i];
            if (wDtt)
                wDtt[k] = scale * scale * Bu[l] * DDv[i];
        }
    return 16;
}

void PolarPatchTable::EvaluateAtPatchCoord(PatchHandle const& h, double s, double t,
                                           std::vector<double> const& points, double* P, double* Ds,
                                           double* Dt, double* Dss, double* Dst,
                                           double* Dtt) const {
    double w[6][20];
    int n = EvaluateBasisAtPatchCoord(h, s, t, w[0], w[1], w[2], w[3], w[4], w[5]);
    int count = 0;
    int const* cv = GetPatchVertices(h, &count);
    FAR_POLAR_CHECK(count == n, "Evaluate: basis size differs from the patch's");
    FAR_POLAR_CHECK(points.size() == 3 * (size_t)GetNumPoints(),
                    "Evaluate: expected GetNumPoints() points (ComputePoints)");
    double* out[6] = {P, Ds, Dt, Dss, Dst, Dtt};
    for (int d = 0; d < 6; ++d) {
        if (!out[d])
            continue;
        double acc[3] = {0, 0, 0};
        for (int k = 0; k < n; ++k)
            for (int c = 0; c < 3; ++c)
                acc[c] += w[d][k] * points[3 * (size_t)cv[k] + c];
        for (int c = 0; c < 3; ++c)
            out[d][c] = acc[c];
    }
}

std::vector<double> PolarPatchTable::ComputePoints(std::vector<double> const& control) const {
    FAR_POLAR_CHECK(control.size() == 3 * (size_t)_numControl,
                    "ComputePoints: expected 3 coordinates per control vertex");
    std::vector<double> pts(3 * (size_t)GetNumPoints());
    std::copy(control.begin(), control.end(), pts.begin());
    _moments.Apply(control.data(), pts.data() + 3 * (size_t)_numControl);
    _local.Apply(pts.data(), pts.data() + 3 * ((size_t)_numControl + GetNumMoments()));
    return pts;
}

PolarPatchKind PolarPatchTable::GetPatchKind(int patch) const {
    FAR_POLAR_CHECK(patch >= 0 && patch < GetNumPatches(), "GetPatchKind: no such patch");
    return _kind[patch];
}

int PolarPatchTable::GetPatchLevel(int patch) const {
    FAR_POLAR_CHECK(patch >= 0 && patch < GetNumPatches(), "GetPatchLevel: no such patch");
    return _level[patch];
}

bool PolarPatchTable::IsFVarChannelPolar(int pole, int channel) const {
    FVarChannel const& F = fvar(channel);
    if (pole < 0 || pole >= (int)F.polarPole.size())
        throw Error("IsFVarChannelPolar: no pole " + std::to_string(pole) + " (the table has " +
                    std::to_string(F.polarPole.size()) + ")");
    return F.polarPole[pole] != 0;
}

PolarPatchTable::FVarChannel const& PolarPatchTable::fvar(int channel) const {
    if (channel < 0 || channel >= (int)_fvar.size())
        throw Error("PolarPatchTable: no face-varying channel " + std::to_string(channel) + " (" +
                    std::to_string(_fvar.size()) +
                    " with patches; PolarPatchTableOptions::generateFVarTables)");
    return _fvar[channel];
}

Far::PatchParam PolarPatchTable::GetPatchFVarPatchParam(PatchHandle const& h, int channel) const {
    FVarChannel const& F = fvar(channel);
    FAR_POLAR_CHECK(h.patchIndex >= 0 && h.patchIndex < (int)F.params.size(),
                    "GetPatchFVarPatchParam: no such patch");
    Far::PatchParam p;
    p.field0 = F.params[h.patchIndex].field0;
    p.field1 = F.params[h.patchIndex].field1;
    return p;
}

Far::ConstIndexArray PolarPatchTable::GetPatchFVarValues(PatchHandle const& h, int channel) const {
    FVarChannel const& F = fvar(channel);
    FAR_POLAR_CHECK(h.arrayIndex >= 0 && h.arrayIndex < (int)F.arrays.size(),
                    "GetPatchFVarValues: the handle's patch array does not exist");
    Osd::PatchArray const& A = F.arrays[h.arrayIndex];
    int count = GetPatchFVarPatchParam(h, channel).IsRegular() ? A.regDesc.GetNumControlVertices()
                                                               : A.desc.GetNumControlVertices();
    return Far::ConstIndexArray(
        F.indices.data() + A.indexBase + A.stride * (h.patchIndex - A.primitiveIdBase), count);
}

std::vector<double> PolarPatchTable::ComputeFVarPoints(std::vector<double> const& control,
                                                       int channel) const {
    FVarChannel const& F = fvar(channel);
    size_t w = F.width;
    if (control.size() != w * (size_t)F.numControl)
        throw Error("ComputeFVarPoints: expected " + std::to_string(w * F.numControl) +
                    " doubles (" + std::to_string(F.numControl) + " values of width " +
                    std::to_string(w) + "), got " + std::to_string(control.size()));
    std::vector<double> pts(w * (size_t)GetNumFVarPoints(channel));
    std::copy(control.begin(), control.end(), pts.begin());
    F.moments.Apply(control.data(), pts.data() + w * (size_t)F.numControl, (int)w);
    F.local.Apply(pts.data(), pts.data() + w * ((size_t)F.numControl + F.moments.GetNumRows()),
                  (int)w);
    return pts;
}

int PolarPatchTable::EvaluateBasisFaceVaryingAtPatchCoord(PatchHandle const& h, double s, double t,
                                                          double wP[], double wDs[], double wDt[],
                                                          double wDss[], double wDst[],
                                                          double wDtt[], int channel) const {
    Far::ConstIndexArray cv = GetPatchFVarValues(h, channel);
    if (h.patchIndex < _numFarPatches) {
        _far->EvaluateBasisFaceVarying<double>(h, s, t, wP, wDs, wDt, wDss, wDst, wDtt, channel);
        return cv.size();
    }
    if (GetPatchFVarPatchParam(h, channel).IsRegular())  // the vertex patch's param and basis
        return EvaluateBasisAtPatchCoord(h, s, t, wP, wDs, wDt, wDss, wDst, wDtt);
    // A QUADS patch (the linear fan rule's cells): bilinear, as Far's.
    Far::PatchParam param = GetPatchFVarPatchParam(h, channel);
    double u = s, v = t;
    param.Normalize(u, v);
    double scale = double(1 << param.GetDepth());
    double B[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
    double Du[4] = {-(1 - v), 1 - v, v, -v}, Dv[4] = {-(1 - u), -u, u, 1 - u};
    double Duv[4] = {1, -1, 1, -1};
    for (int k = 0; k < 4; ++k) {
        wP[k] = B[k];
        if (wDs)
            wDs[k] = scale * Du[k];
        if (wDt)
            wDt[k] = scale * Dv[k];
        if (wDss)
            wDss[k] = 0.0;
        if (wDst)
            wDst[k] = scale * scale * Duv[k];
        if (wDtt)
            wDtt[k] = 0.0;
    }
    return 4;
}

void PolarPatchTable::EvaluateFaceVaryingAtPatchCoord(PatchHandle const& h, double s, double t,
                                                      std::vector<double> const& points,
                                                      int channel, double* P, double* Ds,
                                                      double* Dt) const {
    double w[3][20];
    int n = EvaluateBasisFaceVaryingAtPatchCoord(h, s, t, w[0], w[1], w[2], nullptr, nullptr,
                                                 nullptr, channel);
    Far::ConstIndexArray cv = GetPatchFVarValues(h, channel);
    FAR_POLAR_CHECK(cv.size() == n, "EvaluateFaceVarying: basis size differs from the patch's");
    size_t width = fvar(channel).width;
    FAR_POLAR_CHECK(points.size() == width * (size_t)GetNumFVarPoints(channel),
                    "EvaluateFaceVarying: expected GetNumFVarPoints() values (ComputeFVarPoints)");
    double* out[3] = {P, Ds, Dt};
    double* wp[3] = {w[0], w[1], w[2]};
    internal::WeightedSums(n, &cv[0], wp, points, width, out, 3);
}

namespace {

template <typename REAL>
std::unique_ptr<Far::StencilTableReal<REAL> const> toFar(SparseRows const& rows) {
    std::vector<int> sizes, offsets;
    internal::FarRowLayout(rows, &sizes, &offsets);
    std::vector<int> idx(rows.indices);
    return std::unique_ptr<Far::StencilTableReal<REAL> const>(new internal::OwnedStencilTable<REAL>(
        rows.numColumns, std::move(sizes), std::move(offsets), std::move(idx),
        internal::ToReal<REAL>(rows.weights)));
}

}  // namespace

template <typename REAL>
std::unique_ptr<Far::StencilTableReal<REAL> const> PolarPatchTable::CreateMomentStencilTable()
    const {
    return toFar<REAL>(_moments);
}

template <typename REAL>
std::unique_ptr<Far::StencilTableReal<REAL> const> PolarPatchTable::CreateLocalPointStencilTable()
    const {
    return toFar<REAL>(_local);
}

template std::unique_ptr<Far::StencilTableReal<float> const>
PolarPatchTable::CreateMomentStencilTable<float>() const;
template std::unique_ptr<Far::StencilTableReal<double> const>
PolarPatchTable::CreateMomentStencilTable<double>() const;
template std::unique_ptr<Far::StencilTableReal<float> const>
PolarPatchTable::CreateLocalPointStencilTable<float>() const;
template std::unique_ptr<Far::StencilTableReal<double> const>
PolarPatchTable::CreateLocalPointStencilTable<double>() const;

namespace {

// Link 3 of pole configuration cfg: the outward neighbour of every 2-link
// vertex (the vertex of its quads away from the 1-link), -1 where there is
// none; below level 2 (rows 4, 5 of level 1 read it) an error unless each
// 2-link vertex has 4 neighbours.
std::vector<int> findLink3(internal::PolarLevel const& L0, PolarConfig const& cfg, int level) {
    int n = cfg.GetValence();
    std::vector<int> link3(n, -1);
    std::vector<std::vector<int>> adj(L0.numVertices);
    size_t o = 0;
    for (int f = 0; f < L0.GetNumFaces(); ++f) {
        int s = L0.faceSizes[f];
        for (int k = 0; k < s; ++k) {
            int a = L0.faceVertices[o + k], b = L0.faceVertices[o + (k + 1) % s];
            adj[a].push_back(b);
            adj[b].push_back(a);
        }
        o += s;
    }
    for (int h = 0; h < n; ++h) {
        int q = cfg.link2[h];
        std::vector<int> nb(adj[q]);
        std::sort(nb.begin(), nb.end());
        nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
        for (int x : nb)
            if (x != cfg.link1[h] && x != cfg.link2[(h + 1) % n] && x != cfg.link2[(h + n - 1) % n])
                link3[h] = x;
        // Levels 2 and up read links 0-2 only (rows 1..3 of level 1); levels
        // 0 and 1 need one outward neighbour of every 2-link vertex.
        if (level <= 1 && (link3[h] < 0 || nb.size() != 4))
            throw Error("RefinePolarRings: 2-link vertex " + std::to_string(q) + " has " +
                        std::to_string(nb.size()) + " neighbours (4 needed below level 2)");
    }
    return link3;
}

}  // namespace

std::vector<double> RefinePolarRings(PolarRefiner const& refiner,
                                     std::vector<double> const& control, int pole, int level) {
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    FAR_POLAR_CHECK(pole >= 0 && pole < (int)L0.poles.size(), "RefinePolarRings: no such pole");
    FAR_POLAR_CHECK(level >= 0 && level <= 20, "RefinePolarRings: level outside 0..20");
    FAR_POLAR_CHECK(control.size() == 3 * (size_t)L0.numVertices,
                    "RefinePolarRings: expected 3 coordinates per control vertex");
    // Level 0 from the patch table's ring extraction: rows 1..3 are the
    // links and the outward neighbours of the 2-link.
    PolarConfig const& cfg = L0.poles[pole];
    int n = cfg.GetValence();
    std::vector<double> moments(3 * (size_t)refiner.GetFourierOperator().GetNumRows());
    refiner.GetFourierOperator().Apply(control.data(), moments.data());
    std::vector<int> link3 = findLink3(L0, cfg, level);
    std::vector<double> cur(3 * (size_t)internal::RingSize(n, 3));
    auto put = [&](int i, double const* x) {
        for (int c = 0; c < 3; ++c)
            cur[3 * (size_t)i + c] = x[c];
    };
    put(0, &control[3 * (size_t)cfg.pole]);
    for (int k = 0; k < kNumMoments; ++k)
        put(1 + k, &moments[3 * (5 * (size_t)pole + k)]);
    for (int h = 0; h < n; ++h) {
        put(internal::RingIndex(n, 1, h), &control[3 * (size_t)cfg.link1[h]]);
        put(internal::RingIndex(n, 2, h), &control[3 * (size_t)cfg.link2[h]]);
        double const zero[3] = {0.0, 0.0, 0.0};  // link 3 unread from level 2 on
        put(internal::RingIndex(n, 3, h), link3[h] >= 0 ? &control[3 * (size_t)link3[h]] : zero);
    }
    bool uniformFirst = refiner.GetOptions().uniformFirstStep;
    int N = n;
    for (int m = 0; m < level; ++m) {
        internal::RingValueSink sink;
        sink.in = &cur;
        sink.out.reserve(3 * (size_t)internal::RingSize(2 * N, 5));
        internal::EmitRingStep(N, uniformFirst && m == 0, sink);
        cur.swap(sink.out);
        N *= 2;
    }
    // Drop the moments: pole, then rows.
    std::vector<double> out;
    out.reserve(cur.size() - 15);
    out.insert(out.end(), cur.begin(), cur.begin() + 3);
    out.insert(out.end(), cur.begin() + 18, cur.end());
    return out;
}

}  // namespace far_polar
