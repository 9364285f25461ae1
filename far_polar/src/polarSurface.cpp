//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Surface<REAL> and PolarSurfaceFactory: Bfr's surfaces away from the poles,
// the C^2PS limit of PolarPatchTable in Bfr's parameterization on the faces of
// links 0-2.
//
#include "far_polar/polarSurfaceFactory.h"

#include "far_polar/error.h"
#include "far_polar/internal/polarLevel.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"

#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

namespace far_polar {

namespace Far = OpenSubdiv::Far;

namespace internal {

/// Where each patch's points are in a table's index buffer: for the vertex
/// patches or one face-varying channel's.
struct PatchSpans {
    std::vector<int> first, size;  // per patch
};

/// A patch table of the control mesh, its map, and the patches of every
/// ptex face: built on the first polar face's Init (not by the constructor).
struct PolarTableData {
    std::unique_ptr<PolarPatchTable const> table;
    std::unique_ptr<PolarPatchMap> map;
    std::vector<std::vector<int>> ptexPatches;  // per ptex face, global patch indices
    std::vector<PatchSpans> spans;              // [0] vertex, [1 + c] channel c
};

/// What every polar surface of one factory shares: which faces are polar
/// (from the topology), the tables (lazily), the cache of built faces.
/// Two tables: the vertex one, and one with face-varying patches (Far's part
/// of a table isolates face-varying features too, so the vertex surfaces do
/// not depend on whether face-varying surfaces were asked for).
struct PolarSurfaceShared {
    PolarRefiner const* refiner = nullptr;  // only read while building a table
    PolarPatchTableOptions tableOptions;
    int numFVarChannels = 0;
    std::vector<int> firstPtex;  // per control face
    // per control face: 0 Bfr's, 1 polar (fan triangle or 1-2 quad), 2 Far's
    // patches of the table (a corner at a valence-2 interior vertex, where
    // OpenSubdiv 3.5.0's Bfr crashes: PixarAnimationStudios/OpenSubdiv#1353)
    std::vector<uint8_t> polarFace;
    std::vector<uint8_t> tablePtex;  // per ptex face: a face of kind 2
    mutable std::once_flag built[2];
    mutable std::unique_ptr<PolarTableData const> data[2];  // vertex, face-varying
    bool caching = true;
    // Built faces (Options::EnableCaching): their surfaces depend on the
    // topology and the table only, so every Init of a face shares one.
    mutable std::mutex mutex;
    // per control face and kind: [face * (1 + numFVarChannels) + 1 + channel]
    mutable std::vector<std::shared_ptr<PolarFaceSurface const>> cache;

    /// The vertex table's (channel < 0) or the face-varying one's data,
    /// built by the first caller (thread-safe).
    PolarTableData const& Data(int channel) const;
};

/// The C^2PS surface of one polar face for the vertex data (channel < 0) or
/// a face-varying channel: its control points (mesh points or the channel's
/// values), the patch points computed from them (moments, then ring / cap /
/// Far local points, each a row of the table over earlier patch points), and
/// each patch's points in that space. The rows are the table's own (read
/// through the table's point ids, not copied).
struct PolarFaceSurface {
    std::shared_ptr<PolarSurfaceShared const> shared;
    PolarTableData const* data = nullptr;  // kept alive by shared
    int channel = -1;                      // -1 vertex, else the face-varying channel
    bool polar = true;                     // false: Far's patches (a valence-2 guard)
    Bfr::Parameterization param;
    int firstPtex = 0;
    int numControlPoints = 0;
    // The table point of each patch point: the control points (mesh indices,
    // or the channel's value indices), then the computed points in order.
    std::vector<int> points;
    std::vector<int> patchIds;  // sorted global patch indices
    // Runs of consecutive patches of one size: first patch, size, first entry
    // of localIdx (what Evaluate searches, a handful of entries per face).
    struct Run {
        int patch, size, first;
    };
    std::vector<Run> runs;
    std::vector<int> localIdx;  // patch points of each patch

    PolarPatchTable const& Table() const { return *data->table; }
    PolarPatchMap const& Map() const { return *data->map; }

    int const* PatchPoints(int patch) const {
        auto it = std::upper_bound(runs.begin(), runs.end(), patch,
                                   [](int p, Run const& r) { return p < r.patch; });
        FAR_POLAR_CHECK(it != runs.begin(), "polar surface: patch not its face's");
        --it;
        FAR_POLAR_CHECK(
            patch - it->patch <
                (int)((it + 1 == runs.end() ? localIdx.size() : (it + 1)->first) - it->first) /
                    it->size,
            "polar surface: patch not its face's");
        return localIdx.data() + it->first + (size_t)(patch - it->patch) * it->size;
    }

    /// The basis of patch \p h at (s, t): the vertex patches' or the channel's.
    int Basis(PolarPatchTable::PatchHandle const& h, double s, double t, double* wP,
              double* wDs = nullptr, double* wDt = nullptr, double* wDss = nullptr,
              double* wDst = nullptr, double* wDtt = nullptr) const {
        if (channel < 0)
            return Table().EvaluateBasisAtPatchCoord(h, s, t, wP, wDs, wDt, wDss, wDst, wDtt);
        return Table().EvaluateBasisFaceVaryingAtPatchCoord(h, s, t, wP, wDs, wDt, wDss, wDst, wDtt,
                                                            channel);
    }
};

}  // namespace internal

namespace {

using internal::PolarFaceSurface;

// The point space of a table's vertex patches (channel < 0) or of one
// face-varying channel's: control points, moments, local points.
struct PointSpace {
    int V0, M, numPoints;
    SparseRows const& moments;
    SparseRows const& local;
    int const* indices;
    internal::PatchSpans const& spans;

    static PointSpace Of(internal::PolarTableData const& D, int channel) {
        PolarPatchTable const& T = *D.table;
        if (channel < 0)
            return {T.GetNumControlVertices(),
                    T.GetNumMoments(),
                    T.GetNumPoints(),
                    T.GetMomentStencils(),
                    T.GetLocalPointStencils(),
                    T.GetPatchIndexBuffer(),
                    D.spans[0]};
        return {T.GetNumFVarControlValues(channel),
                T.GetNumFVarMoments(channel),
                T.GetNumFVarPoints(channel),
                T.GetFVarMomentStencils(channel),
                T.GetFVarLocalPointStencils(channel),
                T.GetFVarPatchIndexBuffer(channel),
                D.spans[1 + channel]};
    }
    SparseRows const& Rows(int g) const { return g < V0 + M ? moments : local; }
    int Row(int g) const { return g < V0 + M ? g - V0 : g - V0 - M; }
};

// A dense map from table points to patch points, -1 where unused: one per
// thread, all -1 between uses.
int* slotArray(int numPoints) {
    thread_local std::vector<int> slot;
    if ((int)slot.size() < numPoints)
        slot.assign(numPoints, -1);
    return slot.data();
}

// The patch point of each of F's table points while it lives.
class SlotMap {
public:
    SlotMap(PointSpace const& P, PolarFaceSurface const& F)
        : _slot(slotArray(P.numPoints)), _points(F.points) {
        for (int i = 0; i < (int)_points.size(); ++i)
            _slot[_points[i]] = i;
    }
    ~SlotMap() {
        for (int g : _points)
            _slot[g] = -1;
    }
    SlotMap(SlotMap const&) = delete;
    SlotMap& operator=(SlotMap const&) = delete;
    int operator[](int g) const { return _slot[g]; }

private:
    int* _slot;
    std::vector<int> const& _points;
};

// d(s, t)/d(u, v) and its second derivatives in a pole corner, (u, v) the
// corner's normalized ptex coordinates, m the cell's level (see PolarPatchMap).
struct CornerJet {
    double su, sv, tu, tv, tuu, tuv, tvv;
};

CornerJet cornerJet(double u, double v, int m) {
    double c = std::ldexp(1.0, m - 1);  // 2^(m-1)
    if (u >= v)                         // s = c u - k, t = 2c (h + v / (2u)) - j
        return {c, 0.0, -c * v / (u * u), c / u, 2.0 * c * v / (u * u * u), -c / (u * u), 0.0};
    // s = c v - k, t = 2c (h + 1 - u / (2v)) - j
    return {0.0, c, -c / v, c * u / (v * v), 0.0, c / (v * v), -2.0 * c * u / (v * v * v)};
}

// Duv at the pole: the limit of Duv(u, 0) as u -> 0+ along the corner's edge
// v = 0 (tau = h). With s = c u, t_v = c / u, t_uv = -c / u^2 there,
// Duv = P_st c^2 / u - P_t c / u^2, and P_t = s P_st(0) + s^2 / 2 P_sst(0) + ...
// (P_t(0, t) = 0: the patch is the pole along s = 0), so the limit is
// c^3 / 2 P_sst(0, t). P_st is quadratic in s on the (bi-cubic) patch: its
// s-derivative at 0 is -3 q(0) + 4 q(1/2) - q(1), exactly.
// (Eq. (32) in these coordinates: Duv = pi / (2n) (p5 cos 2 theta - p4 sin 2 theta),
// theta = 2 pi h / n, up to the end cap's O((2 pi / N)^2), N = n 2^D.)
void poleDuv(PolarFaceSurface const& F, PolarPatchTable::PatchHandle const& h, double t, double c,
             double* w) {
    double b[3][6][20];
    int ne = 0;
    for (int i = 0; i < 3; ++i)
        ne = F.Basis(h, 0.5 * i, t, b[i][0], b[i][1], b[i][2], b[i][3], b[i][4], b[i][5]);
    for (int k = 0; k < ne; ++k)
        w[k] = 0.5 * c * c * c * (-3.0 * b[0][4][k] + 4.0 * b[1][4][k] - b[2][4][k]);
}

// Basis weights at ptex (u, v) of a pole corner, derivatives with respect to
// (u, v) (normalized sub-face coordinates).
int cornerBasis(PolarFaceSurface const& F, int ptex, double u, double v, int nd, double w[6][40],
                int idx[40], int const** idxp) {
    PolarPatchTable const& T = F.Table();
    PolarPatchMap const& M = F.Map();
    PolarPatchTable::PatchHandle h;
    double s, t;
    double b[6][20];
    if (u <= 0.0 && v <= 0.0) {
        // The pole: P there, one-sided derivatives along the corner's two edges
        // (tau = h along v = 0, tau = h + 1 along u = 0), each from its own patch;
        // Duv is its one-sided limit along v = 0 (see poleDuv).
        int n = 0;
        for (int e = 0; e < 2; ++e) {
            FAR_POLAR_CHECK(
                internal::FindPatchST(M, ptex, e ? 0.0 : 1e-12, e ? 1e-12 : 0.0, &h, &s, &t),
                "no patch at a pole");
            int ne = F.Basis(h, 0.0, t, b[0], b[1], b[2], b[3], b[4], b[5]);
            int m = T.GetPatchLevel(h.patchIndex);
            double c = std::ldexp(1.0, m - 1);
            int const* pi = F.PatchPoints(h.patchIndex);
            for (int k = 0; k < ne; ++k, ++n) {
                idx[n] = pi[k];
                for (int d = 0; d < 6; ++d)
                    w[d][n] = 0.0;
                w[0][n] = e ? 0.0 : b[0][k];
                w[1 + e][n] = c * b[1][k];
                w[e ? 5 : 3][n] = c * c * b[3][k];
            }
            if (e == 0 && nd == 6)
                poleDuv(F, h, t, c, w[4] + n - ne);
        }
        *idxp = idx;
        return n;
    }
    FAR_POLAR_CHECK(internal::FindPatchST(M, ptex, u, v, &h, &s, &t), "no patch in a pole corner");
    int n = F.Basis(h, s, t, b[0], b[1], b[2], b[3], b[4], b[5]);
    *idxp = F.PatchPoints(h.patchIndex);
    CornerJet J = cornerJet(u, v, T.GetPatchLevel(h.patchIndex));
    for (int k = 0; k < n; ++k) {
        double Ps = b[1][k], Pt = b[2][k], Pss = b[3][k], Pst = b[4][k], Ptt = b[5][k];
        w[0][k] = b[0][k];
        if (nd == 1)
            continue;
        w[1][k] = Ps * J.su + Pt * J.tu;
        w[2][k] = Ps * J.sv + Pt * J.tv;
        if (nd < 6)
            continue;
        // s is linear in (u, v): its second derivatives vanish.
        w[3][k] = Pss * J.su * J.su + 2.0 * Pst * J.su * J.tu + Ptt * J.tu * J.tu + Pt * J.tuu;
        w[4][k] =
            Pss * J.su * J.sv + Pst * (J.su * J.tv + J.sv * J.tu) + Ptt * J.tu * J.tv + Pt * J.tuv;
        w[5][k] = Pss * J.sv * J.sv + 2.0 * Pst * J.sv * J.tv + Ptt * J.tv * J.tv + Pt * J.tvv;
    }
    return n;
}

// Basis weights at Bfr's (u, v) of the face, derivatives with respect to it.
int polarBasis(PolarFaceSurface const& F, double const uv[2], int nd, double w[6][40], int idx[40],
               int const** idxp) {
    int ptex = F.firstPtex;
    double st[2] = {uv[0], uv[1]};
    double f = 1.0;  // d(normalized sub-face coordinate) / d(Bfr coordinate)
    if (F.param.HasSubFaces()) {
        // A coordinate outside the face's tiles: its nearest sub-face's (clamped below).
        int sub = F.param.ConvertCoordToNormalizedSubFace(uv, st);
        ptex += std::min(std::max(sub, 0), F.param.GetFaceSize() - 1);
        f = 2.0;
    }
    PolarPatchTable const& T = F.Table();
    double u = std::min(std::max(st[0], 0.0), 1.0), v = std::min(std::max(st[1], 0.0), 1.0);
    int n;
    if (internal::PolarPatchTableAccess::GetPtexRegions(T)[ptex].kind == 2) {
        n = cornerBasis(F, ptex, u, v, nd, w, idx, idxp);
        for (int k = 0; k < n; ++k)
            for (int d = 1; d < nd; ++d)
                w[d][k] *= d < 3 ? f : f * f;
        return n;
    }
    // Elsewhere (s, t) is the ptex (u, v), derivatives scaled as Far's: 2^depth,
    // twice the normalized coordinate on a sub-face, i.e. Bfr's tile coordinate.
    PolarPatchTable::PatchHandle h;
    double s, t;
    FAR_POLAR_CHECK(internal::FindPatchST(F.Map(), ptex, u, v, &h, &s, &t),
                    "no patch on a polar face");
    n = nd == 1   ? F.Basis(h, s, t, w[0])
        : nd == 3 ? F.Basis(h, s, t, w[0], w[1], w[2])
                  : F.Basis(h, s, t, w[0], w[1], w[2], w[3], w[4], w[5]);
    *idxp = F.PatchPoints(h.patchIndex);
    return n;
}

}  // namespace

//------------------------------------------------------------------------------
// Surface<REAL>

template <typename REAL>
void Surface<REAL>::Clear() {
    _bfr.Clear();
    _polar.reset();
}

template <typename REAL>
bool Surface<REAL>::IsPolar() const {
    return _polar && _polar->polar;
}

template <typename REAL>
Bfr::Parameterization Surface<REAL>::GetParameterization() const {
    return _polar ? _polar->param : _bfr.GetParameterization();
}

template <typename REAL>
int Surface<REAL>::GetNumControlPoints() const {
    return _polar ? _polar->numControlPoints : _bfr.GetNumControlPoints();
}

template <typename REAL>
int const* Surface<REAL>::controlIndices() const {
    return _polar->points.data();
}

template <typename REAL>
int Surface<REAL>::GetControlPointIndices(Index meshPointIndices[]) const {
    if (!_polar)
        return _bfr.GetControlPointIndices(meshPointIndices);
    std::copy(_polar->points.begin(), _polar->points.begin() + _polar->numControlPoints,
              meshPointIndices);
    return _polar->numControlPoints;
}

template <typename REAL>
void Surface<REAL>::BoundControlPoints(REAL const cp[], PointDescriptor const& desc, REAL lo[],
                                       REAL hi[]) const {
    if (!_polar) {
        _bfr.BoundControlPoints(cp, desc, lo, hi);
        return;
    }
    int n = GetNumControlPoints();
    for (int c = 0; c < desc.size; ++c)
        lo[c] = hi[c] = cp[c];
    for (int i = 1; i < n; ++i)
        for (int c = 0; c < desc.size; ++c) {
            REAL x = cp[(size_t)i * desc.stride + c];
            lo[c] = std::min(lo[c], x);
            hi[c] = std::max(hi[c], x);
        }
}

template <typename REAL>
void Surface<REAL>::BoundControlPointsFromMesh(REAL const mp[], PointDescriptor const& desc,
                                               REAL lo[], REAL hi[]) const {
    if (!_polar) {
        _bfr.BoundControlPointsFromMesh(mp, desc, lo, hi);
        return;
    }
    std::vector<REAL> cp((size_t)GetNumControlPoints() * desc.size);
    GatherControlPoints(mp, desc, cp.data(), PointDescriptor(desc.size));
    BoundControlPoints(cp.data(), PointDescriptor(desc.size), lo, hi);
}

template <typename REAL>
int Surface<REAL>::GetNumPatchPoints() const {
    return _polar ? (int)_polar->points.size() : _bfr.GetNumPatchPoints();
}

template <typename REAL>
void Surface<REAL>::ComputePatchPoints(REAL pp[], PointDescriptor const& desc) const {
    if (!_polar) {
        _bfr.ComputePatchPoints(pp, desc);
        return;
    }
    PolarFaceSurface const& F = *_polar;
    PointSpace P = PointSpace::Of(*F.data, F.channel);
    SlotMap slot(P, F);
    int np = (int)F.points.size();
    std::vector<double> acc(desc.size == 3 ? 0 : desc.size);
    for (int i = F.numControlPoints; i < np; ++i) {
        int g = F.points[i];
        SparseRows const& R = P.Rows(g);
        int const* col = R.indices.data();
        double const* wt = R.weights.data();
        int end = R.offsets[P.Row(g) + 1];
        REAL* y = pp + (size_t)i * desc.stride;
        if (desc.size == 3) {  // the common case: no buffer, three accumulators
            double a0 = 0.0, a1 = 0.0, a2 = 0.0;
            for (int e = R.offsets[P.Row(g)]; e < end; ++e) {
                REAL const* x = pp + (size_t)slot[col[e]] * desc.stride;
                a0 += wt[e] * x[0];
                a1 += wt[e] * x[1];
                a2 += wt[e] * x[2];
            }
            y[0] = (REAL)a0, y[1] = (REAL)a1, y[2] = (REAL)a2;
            continue;
        }
        std::fill(acc.begin(), acc.end(), 0.0);
        for (int e = R.offsets[P.Row(g)]; e < end; ++e) {
            REAL const* x = pp + (size_t)slot[col[e]] * desc.stride;
            for (int c = 0; c < desc.size; ++c)
                acc[c] += wt[e] * x[c];
        }
        for (int c = 0; c < desc.size; ++c)
            y[c] = (REAL)acc[c];
    }
}

template <typename REAL>
void Surface<REAL>::evaluate(REAL const uv[2], REAL const pp[], PointDescriptor const& pointDesc,
                             int nd, REAL* out[6]) const {
    double w[6][40];
    int buf[40];
    double duv[2] = {(double)uv[0], (double)uv[1]};
    int const* idx = nullptr;
    int n = polarBasis(*_polar, duv, nd, w, buf, &idx);
    int size = pointDesc.size;
    if (size == 3) {  // the common case: each point read once for all derivatives
        double acc[6][3] = {};
        for (int k = 0; k < n; ++k) {
            REAL const* x = pp + (size_t)idx[k] * pointDesc.stride;
            double x0 = x[0], x1 = x[1], x2 = x[2];
            for (int d = 0; d < nd; ++d) {
                acc[d][0] += w[d][k] * x0;
                acc[d][1] += w[d][k] * x1;
                acc[d][2] += w[d][k] * x2;
            }
        }
        for (int d = 0; d < nd; ++d)
            if (out[d])
                for (int c = 0; c < 3; ++c)
                    out[d][c] = (REAL)acc[d][c];
        return;
    }
    for (int d = 0; d < nd; ++d) {
        if (!out[d])
            continue;
        for (int c = 0; c < size; ++c) {
            double a = 0.0;
            for (int k = 0; k < n; ++k)
                a += w[d][k] * pp[(size_t)idx[k] * pointDesc.stride + c];
            out[d][c] = (REAL)a;
        }
    }
}

template <typename REAL>
void Surface<REAL>::Evaluate(REAL const uv[2], REAL const pp[], PointDescriptor const& desc,
                             REAL P[]) const {
    if (!_polar)
        return _bfr.Evaluate(uv, pp, desc, P);
    REAL* out[6] = {P, nullptr, nullptr, nullptr, nullptr, nullptr};
    evaluate(uv, pp, desc, 1, out);
}

template <typename REAL>
void Surface<REAL>::Evaluate(REAL const uv[2], REAL const pp[], PointDescriptor const& desc,
                             REAL P[], REAL Du[], REAL Dv[]) const {
    if (!_polar)
        return _bfr.Evaluate(uv, pp, desc, P, Du, Dv);
    REAL* out[6] = {P, Du, Dv, nullptr, nullptr, nullptr};
    evaluate(uv, pp, desc, 3, out);
}

template <typename REAL>
void Surface<REAL>::Evaluate(REAL const uv[2], REAL const pp[], PointDescriptor const& desc,
                             REAL P[], REAL Du[], REAL Dv[], REAL Duu[], REAL Duv[],
                             REAL Dvv[]) const {
    if (!_polar)
        return _bfr.Evaluate(uv, pp, desc, P, Du, Dv, Duu, Duv, Dvv);
    REAL* out[6] = {P, Du, Dv, Duu, Duv, Dvv};
    evaluate(uv, pp, desc, 6, out);
}

template <typename REAL>
int Surface<REAL>::evaluateStencil(REAL const uv[2], int nd, REAL* out[6]) const {
    PolarFaceSurface const& F = *_polar;
    double w[6][40];
    int buf[40];
    double duv[2] = {(double)uv[0], (double)uv[1]};
    int const* idx = nullptr;
    int n = polarBasis(F, duv, nd, w, buf, &idx);
    int nc = F.numControlPoints, np = (int)F.points.size();
    PointSpace P = PointSpace::Of(*F.data, F.channel);
    SlotMap slot(P, F);
    std::vector<double> acc((size_t)np);
    for (int d = 0; d < nd; ++d) {
        std::fill(acc.begin(), acc.end(), 0.0);
        for (int k = 0; k < n; ++k)
            acc[idx[k]] += w[d][k];
        // Back through the computed points, last first (rows read earlier points).
        for (int i = np - 1; i >= nc; --i) {
            double W = acc[i];
            if (W == 0.0)
                continue;
            int g = F.points[i];
            SparseRows const& R = P.Rows(g);
            for (int e = R.offsets[P.Row(g)]; e < R.offsets[P.Row(g) + 1]; ++e)
                acc[slot[R.indices[e]]] += W * R.weights[e];
        }
        for (int i = 0; i < nc; ++i)
            out[d][i] = (REAL)acc[i];
    }
    return nc;
}

template <typename REAL>
int Surface<REAL>::EvaluateStencil(REAL const uv[2], REAL sP[]) const {
    if (!_polar)
        return _bfr.EvaluateStencil(uv, sP);
    REAL* out[6] = {sP, nullptr, nullptr, nullptr, nullptr, nullptr};
    return evaluateStencil(uv, 1, out);
}

template <typename REAL>
int Surface<REAL>::EvaluateStencil(REAL const uv[2], REAL sP[], REAL sDu[], REAL sDv[]) const {
    if (!_polar)
        return _bfr.EvaluateStencil(uv, sP, sDu, sDv);
    REAL* out[6] = {sP, sDu, sDv, nullptr, nullptr, nullptr};
    return evaluateStencil(uv, 3, out);
}

template <typename REAL>
int Surface<REAL>::EvaluateStencil(REAL const uv[2], REAL sP[], REAL sDu[], REAL sDv[], REAL sDuu[],
                                   REAL sDuv[], REAL sDvv[]) const {
    if (!_polar)
        return _bfr.EvaluateStencil(uv, sP, sDu, sDv, sDuu, sDuv, sDvv);
    REAL* out[6] = {sP, sDu, sDv, sDuu, sDuv, sDvv};
    return evaluateStencil(uv, 6, out);
}

template <typename REAL>
void Surface<REAL>::ApplyStencil(REAL const stencil[], REAL const cp[], PointDescriptor const& desc,
                                 REAL result[]) const {
    if (!_polar)
        return _bfr.ApplyStencil(stencil, cp, desc, result);
    int n = GetNumControlPoints();
    for (int c = 0; c < desc.size; ++c) {
        double a = 0.0;
        for (int i = 0; i < n; ++i)
            a += stencil[i] * cp[(size_t)i * desc.stride + c];
        result[c] = (REAL)a;
    }
}

template <typename REAL>
void Surface<REAL>::ApplyStencilFromMesh(REAL const stencil[], REAL const mp[],
                                         PointDescriptor const& desc, REAL result[]) const {
    if (!_polar)
        return _bfr.ApplyStencilFromMesh(stencil, mp, desc, result);
    int n = GetNumControlPoints();
    int const* idx = controlIndices();
    for (int c = 0; c < desc.size; ++c) {
        double a = 0.0;
        for (int i = 0; i < n; ++i)
            a += stencil[i] * mp[(size_t)idx[i] * desc.stride + c];
        result[c] = (REAL)a;
    }
}

template class Surface<float>;
template class Surface<double>;

//------------------------------------------------------------------------------
// PolarSurfaceFactory

namespace {

// The table of the polar faces alone (PolarPatchTableOptions::polarFacesOnly):
// Far's patches only on the 1-2 quads of a pole whose 2-link is irregular and
// on the faces Bfr cannot make (kind 2).
std::unique_ptr<PolarPatchTable const> createTable(internal::PolarSurfaceShared const& S,
                                                   PolarPatchTableOptions to) {
    to.polarFacesOnly = true;
    for (int f = 0; f < (int)S.polarFace.size(); ++f)
        if (S.polarFace[f] == 2)
            to.farFaces.push_back(f);
    return PolarPatchTableFactory::Create(*S.refiner, to);
}

// Where each patch's points are in the index buffer of \p arrays.
internal::PatchSpans patchSpans(std::vector<OpenSubdiv::Osd::PatchArray> const& arrays,
                                int numPatches) {
    internal::PatchSpans S;
    S.first.resize(numPatches);
    S.size.resize(numPatches);
    for (OpenSubdiv::Osd::PatchArray const& A : arrays)
        for (int i = 0; i < A.numPatches; ++i) {
            S.first[A.primitiveIdBase + i] = A.indexBase + A.stride * i;
            S.size[A.primitiveIdBase + i] = A.desc.GetNumControlVertices();
        }
    return S;
}

// The same for channel \p c's patches, whose size is per patch (a polar
// array holds REGULAR and QUADS patches).
internal::PatchSpans fvarPatchSpans(PolarPatchTable const& T, int c) {
    internal::PatchSpans S;
    S.first.resize(T.GetNumPatches());
    S.size.resize(T.GetNumPatches());
    int const* base = T.GetFVarPatchIndexBuffer(c);
    for (int p = 0; p < T.GetNumPatches(); ++p) {
        OpenSubdiv::Far::ConstIndexArray cv = T.GetPatchFVarValues(T.GetPatchHandle(p), c);
        S.first[p] = (int)(&cv[0] - base);
        S.size[p] = cv.size();
    }
    return S;
}

std::unique_ptr<internal::PolarTableData const> buildData(internal::PolarSurfaceShared const& S,
                                                          bool fvar) {
    std::unique_ptr<internal::PolarTableData> D(new internal::PolarTableData);
    PolarPatchTableOptions to = S.tableOptions;
    to.generateFVarTables = fvar;
    D->table = createTable(S, to);
    D->map.reset(new PolarPatchMap(*D->table));
    PolarPatchTable const& T = *D->table;
    D->ptexPatches.resize(T.GetNumPtexFaces());
    auto const& regions = internal::PolarPatchTableAccess::GetPtexRegions(T);
    D->spans.push_back(patchSpans(T.GetPatchArrays(), T.GetNumPatches()));
    for (int c = 0; c < T.GetNumFVarChannels(); ++c)
        D->spans.push_back(fvarPatchSpans(T, c));
    for (int p = 0; p < T.GetNumPatches(); ++p) {
        int face = T.GetPatchParams()[p].GetFaceId();
        if (regions[face].kind != 0 || S.tablePtex[face])
            D->ptexPatches[face].push_back(p);
    }
    return std::unique_ptr<internal::PolarTableData const>(D.release());
}

// The polar faces of the control mesh from its topology: each pole's fan
// triangles and the quads across their rims (the 1-2 quads), as the table's
// ptex regions of kind != 0.
std::vector<uint8_t> polarFaces(PolarRefiner const& refiner, Far::TopologyLevel const& L) {
    std::vector<uint8_t> polar(L.GetNumFaces(), 0);
    for (PolarConfig const& c : refiner.GetLevelData(0).poles) {
        int n = c.GetValence();
        for (int h = 0; h < n; ++h) {
            polar[c.fanFaces[h]] = 1;
            int e = L.FindEdge(c.link1[h], c.link1[(h + 1) % n]);
            if (e < 0)
                continue;
            for (int f : L.GetEdgeFaces(e))
                polar[f] = 1;
        }
    }
    return polar;
}

// Marks (2) the non-polar faces with a corner at a valence-2 interior vertex.
void markValence2Faces(Far::TopologyLevel const& L, std::vector<uint8_t>& mark) {
    for (int v = 0; v < L.GetNumVertices(); ++v)
        if (L.GetVertexEdges(v).size() == 2 && !L.IsVertexBoundary(v))
            for (int f : L.GetVertexFaces(v))
                if (mark[f] == 0)
                    mark[f] = 2;
}

// Per control face: 1 polar (a C^2PS scheme's pole faces), 2 a face Bfr
// cannot make (markValence2Faces), 0 Bfr's.
std::vector<uint8_t> faceKinds(PolarRefiner const& refiner) {
    Far::TopologyLevel const& L = refiner.GetBaseFarRefiner().GetLevel(0);
    std::vector<uint8_t> kind = refiner.GetOptions().scheme == SubdivisionScheme::C2PS
                                    ? polarFaces(refiner, L)
                                    : std::vector<uint8_t>(L.GetNumFaces(), 0);
    markValence2Faces(L, kind);
    return kind;
}

std::shared_ptr<internal::PolarSurfaceShared> makeShared(PolarRefiner const& refiner,
                                                         PolarSurfaceFactoryOptions const& o,
                                                         std::vector<uint8_t> kinds) {
    Far::TopologyRefiner const& far = refiner.GetBaseFarRefiner();
    if (o.GetPolarDepth() < 1 || o.GetPolarDepth() > 16)
        throw Error(refiner.GetControlMesh().name, 0,
                    "polar surfaces: polar depth " + std::to_string(o.GetPolarDepth()) +
                        " is outside 1..16");
    auto S = std::make_shared<internal::PolarSurfaceShared>();
    S->refiner = &refiner;
    S->tableOptions.polarDepth = o.GetPolarDepth();
    S->tableOptions.isolationLevel = std::max(1, o.GetApproxLevelSmooth());
    Far::PtexIndices ptex(far);
    int nf = far.GetLevel(0).GetNumFaces();
    S->firstPtex.resize(nf);
    S->caching = o.IsCachingEnabled();
    S->numFVarChannels = far.GetNumFVarChannels();
    S->cache.resize((size_t)nf * (1 + S->numFVarChannels));
    for (int f = 0; f < nf; ++f)
        S->firstPtex[f] = ptex.GetFaceId(f);
    S->polarFace = std::move(kinds);
    S->tablePtex.assign(ptex.GetNumFaces(), 0);
    bool guarded = false;
    for (int f = 0; f < nf; ++f)
        if (S->polarFace[f] == 2) {
            guarded = true;
            int n = far.GetLevel(0).GetFaceVertices(f).size();
            for (int k = 0; k < (n == 4 ? 1 : n); ++k)
                S->tablePtex[S->firstPtex[f] + k] = 1;
        }
    // Far's patches stand for Bfr's there. Around a valence-2 vertex they
    // converge to the limit only as the isolation deepens (their corners are
    // off the limit points by about 2^-level of the face: 0.033 of a unit face
    // at level 2, 1.5e-3 at 6 on catmark_val2_interior), so those faces use
    // Bfr's sharp approximation level (default 6).
    if (guarded)
        S->tableOptions.isolationLevel =
            std::max(S->tableOptions.isolationLevel, o.GetApproxLevelSharp());
    return S;
}

}  // namespace

namespace internal {

PolarTableData const& PolarSurfaceShared::Data(int channel) const {
    int k = channel < 0 ? 0 : 1;
    std::call_once(built[k], [this, k] { data[k] = buildData(*this, k == 1); });
    return *data[k];
}

}  // namespace internal

namespace {

// The table points F's patches read: control points, moments and local
// points, each list in first-seen order (slot[g] >= 0 marks the seen ones).
// F's runs and localIdx, the latter in table points.
void gatherPoints(PointSpace const& P, PolarFaceSurface* F, int* slot, std::vector<int> lists[3]) {
    auto use = [&](int g) {
        if (slot[g] >= 0)
            return;
        slot[g] = 0;
        lists[g < P.V0 ? 0 : g < P.V0 + P.M ? 1 : 2].push_back(g);
    };
    size_t total = 0;
    for (int p : F->patchIds)
        total += P.spans.size[p];
    F->localIdx.resize(total);
    int* out = F->localIdx.data();
    auto& runs = F->runs;
    for (int p : F->patchIds) {
        int first = (int)(out - F->localIdx.data()), size = P.spans.size[p];
        int count = (int)(runs.empty() ? 0 : (first - runs.back().first) / runs.back().size);
        if (runs.empty() || runs.back().size != size || runs.back().patch + count != p)
            runs.push_back({p, size, first});
        for (int const *k = P.indices + P.spans.first[p], *end = k + size; k < end; ++k) {
            use(*k);
            *out++ = *k;
        }
    }
    for (int l : {2, 1})  // local points read moments and control points; moments control points
        for (size_t i = 0; i < lists[l].size(); ++i) {
            int g = lists[l][i];
            SparseRows const& R = P.Rows(g);
            int const* row = R.indices.data();
            for (int const *e = row + R.offsets[P.Row(g)], *end = row + R.offsets[P.Row(g) + 1];
                 e < end; ++e)
                use(*e);
        }
}

// The face's patches, sorted: its ptex faces' (each list sorted), merged.
void facePatches(internal::PolarTableData const& D, int faceSize, PolarFaceSurface* F) {
    std::vector<int>& ids = F->patchIds;
    int nptex = faceSize == 4 ? 1 : faceSize;
    size_t n = 0;
    for (int k = 0; k < nptex; ++k)
        n += D.ptexPatches[F->firstPtex + k].size();
    ids.reserve(n);
    for (int k = 0; k < nptex; ++k) {
        std::vector<int> const& list = D.ptexPatches[F->firstPtex + k];
        auto mid = (std::ptrdiff_t)ids.size();
        ids.insert(ids.end(), list.begin(), list.end());
        if (mid > 0 && !list.empty() && ids[mid - 1] > list.front())
            std::inplace_merge(ids.begin(), ids.begin() + mid, ids.end());
    }
}

// The face's points: [control points | moments | local points] of the table's
// point space that its patches read (the computed ones' rows are the table's),
// and each patch's points among them.
void buildFace(int faceSize, PolarFaceSurface* F) {
    PointSpace P = PointSpace::Of(*F->data, F->channel);
    facePatches(*F->data, faceSize, F);
    // slot[g]: -1 unseen, then the patch point of table point g.
    int* slot = slotArray(P.numPoints);
    std::vector<int> lists[3];  // control points, moments, local points
    gatherPoints(P, F, slot, lists);
    F->numControlPoints = (int)lists[0].size();
    F->points.resize(lists[0].size() + lists[1].size() + lists[2].size());
    int next = 0;
    for (auto const& list : lists)
        for (int g : list) {
            slot[g] = next;
            F->points[next++] = g;
        }
    for (int& k : F->localIdx)
        k = slot[k];
    for (int g : F->points)
        slot[g] = -1;
}

}  // namespace

PolarSurfaceFactory::PolarSurfaceFactory(PolarRefiner const& refiner, Options const& options)
    : _refiner(refiner), _options(options) {
    Far::TopologyRefiner const& far = refiner.GetBaseFarRefiner();
    _bfr.reset(new Bfr::RefinerSurfaceFactory<>(far, options.GetBfrOptions()));
    std::vector<uint8_t> kinds = faceKinds(refiner);
    if (std::count(kinds.begin(), kinds.end(), 0) != (long)kinds.size())  // a table is needed
        _shared = makeShared(refiner, options, std::move(kinds));
}

PolarSurfaceFactory::~PolarSurfaceFactory() {
    // The cached faces refer to the shared state: drop them (surfaces made
    // from them keep what they use).
    if (_shared) {
        std::lock_guard<std::mutex> lock(_shared->mutex);
        _shared->cache.clear();
    }
}

int PolarSurfaceFactory::GetNumFaces() const {
    return _bfr->GetNumFaces();
}

bool PolarSurfaceFactory::FaceHasLimitSurface(Index face) const {
    return _bfr->FaceHasLimitSurface(face);
}

Bfr::Parameterization PolarSurfaceFactory::GetFaceParameterization(Index face) const {
    return _bfr->GetFaceParameterization(face);
}

bool PolarSurfaceFactory::fromTable(Index face) const {
    if (!_shared || face < 0 || face >= (int)_shared->firstPtex.size())
        return false;
    return _shared->polarFace[face] != 0;
}

bool PolarSurfaceFactory::IsFaceFromFarPatches(Index face) const {
    return fromTable(face) && _shared->polarFace[face] == 2;
}

bool PolarSurfaceFactory::IsFacePolar(Index face) const {
    if (!_shared || face < 0 || face >= (int)_shared->firstPtex.size())
        return false;
    return _shared->polarFace[face] == 1;
}

template <typename REAL>
bool PolarSurfaceFactory::initPolar(Index face, int channel, Surface<REAL>* surface) const {
    internal::PolarSurfaceShared const& S = *_shared;
    size_t key = (size_t)face * (1 + S.numFVarChannels) + 1 + channel;
    if (S.caching) {
        std::lock_guard<std::mutex> lock(S.mutex);
        if (S.cache[key]) {
            surface->_polar = S.cache[key];
            return true;
        }
    }
    auto F = std::make_shared<PolarFaceSurface>();
    F->shared = _shared;
    F->data = &S.Data(channel);
    F->channel = channel;
    F->polar = S.polarFace[face] == 1;
    F->param = _bfr->GetFaceParameterization(face);
    F->firstPtex = S.firstPtex[face];
    buildFace(F->param.GetFaceSize(), F.get());
    if (S.caching) {
        std::lock_guard<std::mutex> lock(S.mutex);
        if (!S.cache[key])
            S.cache[key] = F;
    }
    surface->_polar = std::move(F);
    return true;
}

template <typename REAL>
bool PolarSurfaceFactory::InitVertexSurface(Index face, Surface<REAL>* surface) const {
    surface->Clear();
    if (fromTable(face))
        return FaceHasLimitSurface(face) && initPolar(face, -1, surface);
    return _bfr->InitVertexSurface(face, &surface->_bfr);
}

template <typename REAL>
bool PolarSurfaceFactory::InitVaryingSurface(Index face, Surface<REAL>* surface) const {
    surface->Clear();  // Far's linear rule everywhere: Bfr's varying surface
    return _bfr->InitVaryingSurface(face, &surface->_bfr);
}

template <typename REAL>
bool PolarSurfaceFactory::InitFaceVaryingSurface(Index face, Surface<REAL>* surface,
                                                 FVarID fvarID) const {
    surface->Clear();
    if (!fromTable(face))
        return _bfr->InitFaceVaryingSurface(face, &surface->_bfr, fvarID);
    if (fvarID < 0 || fvarID >= _shared->numFVarChannels)
        return false;  // as Bfr: no such channel
    return FaceHasLimitSurface(face) && initPolar(face, (int)fvarID, surface);
}

template <typename REAL>
bool PolarSurfaceFactory::InitSurfaces(Index face, Surface<REAL>* vtx, Surface<REAL>* fvar,
                                       FVarID const fvarIDs[], int fvarCount,
                                       Surface<REAL>* var) const {
    bool ok = true;
    if (vtx)
        ok = InitVertexSurface(face, vtx) && ok;
    if (var)
        ok = InitVaryingSurface(face, var) && ok;
    if (fvar) {
        bool dflt = !fvarIDs && fvarCount == 0;
        int count = dflt ? 1 : fvarCount;
        for (int i = 0; i < count; ++i)
            ok = InitFaceVaryingSurface(face, &fvar[i],
                                        dflt ? _options.GetDefaultFVarID() : fvarIDs[i]) &&
                 ok;
    }
    return ok;
}

template <typename REAL>
Surface<REAL>* PolarSurfaceFactory::create(Index face, int kind, FVarID id) const {
    std::unique_ptr<Surface<REAL>> s(new Surface<REAL>());
    bool ok = kind == 0   ? InitVertexSurface(face, s.get())
              : kind == 1 ? InitVaryingSurface(face, s.get())
                          : InitFaceVaryingSurface(face, s.get(), id);
    return ok ? s.release() : nullptr;
}

#define FAR_POLAR_INSTANTIATE(REAL)                                                             \
    template bool PolarSurfaceFactory::InitVertexSurface(Index, Surface<REAL>*) const;          \
    template bool PolarSurfaceFactory::InitVaryingSurface(Index, Surface<REAL>*) const;         \
    template bool PolarSurfaceFactory::InitFaceVaryingSurface(Index, Surface<REAL>*, FVarID)    \
        const;                                                                                  \
    template bool PolarSurfaceFactory::InitSurfaces(Index, Surface<REAL>*, Surface<REAL>*,      \
                                                    FVarID const[], int, Surface<REAL>*) const; \
    template Surface<REAL>* PolarSurfaceFactory::create(Index, int, FVarID) const;

FAR_POLAR_INSTANTIATE(float)
FAR_POLAR_INSTANTIATE(double)
#undef FAR_POLAR_INSTANTIATE

}  // namespace far_polar
