//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PolarPatchCoord: PolarPatchMap::FindPatch's result, the evaluation of
// PolarPatchTable at it with ptex derivatives in Far's convention, and the
// conversion of Osd's (s, t) derivatives to ptex ones.
//
#include "far_polar/polarPatchCoord.h"

#include "far_polar/error.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTable.h"
#include "weightedSums.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace far_polar {

using Acc = internal::PolarPatchCoordAccess;
using PatchHandle = PolarPatchTable::PatchHandle;

namespace {

// A pole corner is a sub-face of its fan triangle: Far's derivatives there are
// twice those with respect to the sub-face's normalized (u, v).
constexpr double kSub = 2.0;

// d(s, t)/d(u, v) and its second derivatives in a pole corner in Far's
// convention, (u, v) the corner's normalized ptex coordinates (not both 0), m
// the cell's level. With c = 2^(m-1) (see PolarPatchMap): for u >= v,
// s = c u - k, t = 2c (h + v / (2u)) - j; for v > u, s = c v - k,
// t = 2c (h + 1 - u / (2v)) - j. Far's scale: first derivatives times kSub,
// second times kSub^2.
PolarPatchCoord::Jacobian cornerJacobian(double u, double v, int m) {
    double c = std::ldexp(1.0, m - 1);
    PolarPatchCoord::Jacobian J;
    if (u >= v) {
        J.su = c, J.sv = 0.0, J.tu = -c * v / (u * u), J.tv = c / u;
        J.tuu = 2.0 * c * v / (u * u * u), J.tuv = -c / (u * u), J.tvv = 0.0;
    } else {
        J.su = 0.0, J.sv = c, J.tu = -c / v, J.tv = c * u / (v * v);
        J.tuu = 0.0, J.tuv = c / (v * v), J.tvv = -2.0 * c * u / (v * v * v);
    }
    J.su *= kSub, J.sv *= kSub, J.tu *= kSub, J.tv *= kSub;
    J.tuu *= kSub * kSub, J.tuv *= kSub * kSub, J.tvv *= kSub * kSub;
    J.suu = J.suv = J.svv = 0.0;  // s is linear in (u, v)
    return J;
}

// At the pole only the edge v = 0 (the coordinate's patch, s = 0) is known.
PolarPatchCoord::Jacobian poleJacobian(int m) {
    double nan = std::numeric_limits<double>::quiet_NaN();
    PolarPatchCoord::Jacobian J;
    J.su = kSub * std::ldexp(1.0, m - 1), J.tu = 0.0, J.suu = 0.0, J.tuu = 0.0;
    J.sv = J.tv = J.suv = J.svv = J.tuv = J.tvv = nan;
    return J;
}

// The chain rule for one basis function: (P_s, P_t, P_ss, P_st, P_tt) -> the
// five ptex derivatives.
void chain(PolarPatchCoord::Jacobian const& J, double const b[5], double d[5]) {
    double Ps = b[0], Pt = b[1], Pss = b[2], Pst = b[3], Ptt = b[4];
    d[0] = Ps * J.su + Pt * J.tu;
    d[1] = Ps * J.sv + Pt * J.tv;
    d[2] =
        Pss * J.su * J.su + 2.0 * Pst * J.su * J.tu + Ptt * J.tu * J.tu + Ps * J.suu + Pt * J.tuu;
    d[3] = Pss * J.su * J.sv + Pst * (J.su * J.tv + J.sv * J.tu) + Ptt * J.tu * J.tv + Ps * J.suv +
           Pt * J.tuv;
    d[4] =
        Pss * J.sv * J.sv + 2.0 * Pst * J.sv * J.tv + Ptt * J.tv * J.tv + Ps * J.svv + Pt * J.tvv;
}

// Basis at the pole (Surface's convention, see surface.h): P, Du and Duu from
// the patch along v = 0, Dv and Dvv from the one along u = 0, each at s = 0;
// Duv the limit along v = 0: c^3 / 2 P_sst, P_st quadratic in s (the bi-cubic
// patch), so P_sst(0) = -3 P_st(0) + 4 P_st(1/2) - P_st(1) exactly.
// BASIS(h, s, t, double* w[6]) -> count; CVS(h, int* idx, count).
template <class BASIS, class CVS>
int poleBasis(PolarPatchCoord const& c, PolarPatchTable const& T, BASIS const& basis,
              CVS const& cvs, int idx[], double* out[6]) {
    double b[6][20];
    double* bp[6] = {b[0], b[1], b[2], b[3], b[4], b[5]};
    int n = 0;
    for (int e = 0; e < 2; ++e) {
        PatchHandle const& h = e ? c.GetPolePatchHandle() : c.GetPatchHandle();
        double t = e ? Acc::PoleT(c) : c.GetPatchT();
        int ne = basis(h, 0.0, t, bp);
        cvs(h, idx + n, ne);
        double f = std::ldexp(1.0, T.GetPatchLevel(h.patchIndex) - 1);  // c = 2^(m-1)
        double f1 = kSub * f, f2 = kSub * kSub * f * f;
        for (int k = 0; k < ne; ++k) {
            double w[6] = {e ? 0.0 : b[0][k], 0, 0, 0, 0, 0};
            w[1 + e] = f1 * b[1][k];
            w[e ? 5 : 3] = f2 * b[3][k];
            for (int d = 0; d < 6; ++d)
                if (out[d])
                    out[d][n + k] = w[d];
        }
        if (e == 0 && out[4]) {
            double q[3][20];
            for (int i = 0; i < 3; ++i) {
                double* qp[6] = {b[0], b[1], b[2], b[3], q[i], b[5]};
                basis(h, 0.5 * i, t, qp);
            }
            for (int k = 0; k < ne; ++k)
                out[4][k] =
                    kSub * kSub * 0.5 * f * f * f * (-3.0 * q[0][k] + 4.0 * q[1][k] - q[2][k]);
        }
        n += ne;
    }
    return n;
}

template <class BASIS, class CVS>
int coordBasis(PolarPatchCoord const& c, PolarPatchTable const& T, BASIS const& basis,
               CVS const& cvs, int idx[], double* out[6]) {
    FAR_POLAR_CHECK(c.IsValid(),
                    "EvaluateBasis: an invalid PolarPatchCoord (make it with "
                    "PolarPatchMap::FindPatch)");
    PatchHandle const& h = c.GetPatchHandle();
    if (!c.IsPoleCorner()) {  // (s, t) = (u, v), the patches scaled as Far's
        int n = basis(h, c.GetPatchS(), c.GetPatchT(), out);
        cvs(h, idx, n);
        return n;
    }
    if (c.IsPole())
        return poleBasis(c, T, basis, cvs, idx, out);
    double b[6][20];
    double* bp[6] = {b[0], b[1], b[2], b[3], b[4], b[5]};
    int n = basis(h, c.GetPatchS(), c.GetPatchT(), bp);
    cvs(h, idx, n);
    PolarPatchCoord::Jacobian const& J = c.GetJacobian();
    for (int k = 0; k < n; ++k) {
        double in[5] = {b[1][k], b[2][k], b[3][k], b[4][k], b[5][k]}, d[5];
        chain(J, in, d);
        out[0][k] = b[0][k];
        for (int i = 0; i < 5; ++i)
            if (out[1 + i])
                out[1 + i][k] = d[i];
    }
    return n;
}

template <typename REAL>
void convert(PolarPatchCoord const* coords, int count, int length, int stride, REAL* du, REAL* dv,
             REAL* duu, REAL* duv, REAL* dvv) {
    FAR_POLAR_CHECK(count >= 0 && length >= 0 && stride >= length,
                    "ConvertToPtexDerivatives: count, length below 0 or stride below length");
    bool second = duu || duv || dvv;
    FAR_POLAR_CHECK(!second || (duu && duv && dvv),
                    "ConvertToPtexDerivatives: pass all three second-derivative buffers or none");
    FAR_POLAR_CHECK(count == 0 || (du && dv),
                    "ConvertToPtexDerivatives: the first-derivative buffers are null");
    for (int i = 0; i < count; ++i) {
        PolarPatchCoord const& c = coords[i];
        FAR_POLAR_CHECK(c.IsValid(), "ConvertToPtexDerivatives: an invalid PolarPatchCoord");
        if (!c.IsPoleCorner())
            continue;
        PolarPatchCoord::Jacobian const& J = c.GetJacobian();
        for (int k = 0; k < length; ++k) {
            size_t o = (size_t)i * stride + k;
            double in[5] = {du[o], dv[o], second ? duu[o] : 0.0, second ? duv[o] : 0.0,
                            second ? dvv[o] : 0.0};
            double d[5];
            chain(J, in, d);
            du[o] = (REAL)d[0], dv[o] = (REAL)d[1];
            if (second)
                duu[o] = (REAL)d[2], duv[o] = (REAL)d[3], dvv[o] = (REAL)d[4];
        }
    }
}

}  // namespace

//------------------------------------------------------------------------------
// PolarPatchMap

bool PolarPatchMap::FindPatch(int ptexFace, double u, double v, PolarPatchCoord* coord) const {
    PatchHandle h;
    double s, t;
    if (!internal::FindPatchST(*this, ptexFace, u, v, &h, &s, &t))
        return false;
    u = std::min(std::max(u, 0.0), 1.0);
    v = std::min(std::max(v, 0.0), 1.0);
    PolarPatchCoord c;
    Acc::Location(c) = PtexLocation{ptexFace, u, v};
    Acc::Handle(c) = h, Acc::S(c) = s, Acc::T(c) = t;
    if (internal::PolarPatchTableAccess::GetPtexRegions(_table)[ptexFace].kind == 2) {
        Acc::Corner(c) = true;
        if (u <= 0.0 && v <= 0.0) {
            // The pole: the patches along the corner's edges v = 0 (tau = h)
            // and u = 0 (tau = h + 1), at s = 0 (as Surface takes them).
            PatchHandle h2;
            double t2;
            FAR_POLAR_CHECK(internal::FindPatchST(*this, ptexFace, 1e-12, 0.0, &h, &s, &t) &&
                                internal::FindPatchST(*this, ptexFace, 0.0, 1e-12, &h2, &s, &t2),
                            "PolarPatchMap::FindPatch: no patch at a pole");
            Acc::Pole(c) = true;
            Acc::Handle(c) = h, Acc::S(c) = 0.0, Acc::T(c) = t;
            Acc::PoleHandle(c) = h2, Acc::PoleT(c) = t2;
            Acc::Level(c) = _table.GetPatchLevel(h.patchIndex);
            Acc::Jet(c) = poleJacobian(Acc::Level(c));
        } else {
            Acc::Level(c) = _table.GetPatchLevel(h.patchIndex);
            Acc::Jet(c) = cornerJacobian(u, v, Acc::Level(c));
        }
    }
    *coord = c;
    return true;
}

PolarPatchCoord PolarPatchMap::FindPatch(int ptexFace, double u, double v) const {
    PolarPatchCoord c;
    if (!FindPatch(ptexFace, u, v, &c))
        throw Error("PolarPatchMap::FindPatch: no patch at ptex face " + std::to_string(ptexFace) +
                    " (out of range, or a hole face)");
    return c;
}

//------------------------------------------------------------------------------
// PolarPatchTable at a PolarPatchCoord

int PolarPatchTable::EvaluateBasis(PolarPatchCoord const& coord, int indices[], double wP[],
                                   double wDu[], double wDv[], double wDuu[], double wDuv[],
                                   double wDvv[]) const {
    auto basis = [this](PatchHandle const& h, double s, double t, double* const w[6]) {
        return EvaluateBasisAtPatchCoord(h, s, t, w[0], w[1], w[2], w[3], w[4], w[5]);
    };
    auto cvs = [this](PatchHandle const& h, int* idx, int n) {
        int count = 0;
        int const* cv = GetPatchVertices(h, &count);
        FAR_POLAR_CHECK(count == n, "EvaluateBasis: basis size differs from the patch's");
        std::copy(cv, cv + n, idx);
    };
    double* out[6] = {wP, wDu, wDv, wDuu, wDuv, wDvv};
    return coordBasis(coord, *this, basis, cvs, indices, out);
}

void PolarPatchTable::Evaluate(PolarPatchCoord const& coord, std::vector<double> const& points,
                               double* P, double* Du, double* Dv, double* Duu, double* Duv,
                               double* Dvv) const {
    FAR_POLAR_CHECK(points.size() == 3 * (size_t)GetNumPoints(),
                    "Evaluate: expected GetNumPoints() points (ComputePoints)");
    int idx[PolarPatchCoord::kMaxBasisPoints];
    double w[6][PolarPatchCoord::kMaxBasisPoints];
    double* wp[6] = {w[0], w[1], w[2], w[3], w[4], w[5]};
    int n = EvaluateBasis(coord, idx, w[0], w[1], w[2], w[3], w[4], w[5]);
    double* out[6] = {P, Du, Dv, Duu, Duv, Dvv};
    internal::WeightedSums(n, idx, wp, points, 3, out, 6);
}

int PolarPatchTable::EvaluateBasisFaceVarying(PolarPatchCoord const& coord, int indices[],
                                              double wP[], double wDu[], double wDv[],
                                              double wDuu[], double wDuv[], double wDvv[],
                                              int channel) const {
    auto basis = [this, channel](PatchHandle const& h, double s, double t, double* const w[6]) {
        return EvaluateBasisFaceVaryingAtPatchCoord(h, s, t, w[0], w[1], w[2], w[3], w[4], w[5],
                                                    channel);
    };
    auto cvs = [this, channel](PatchHandle const& h, int* idx, int n) {
        OpenSubdiv::Far::ConstIndexArray cv = GetPatchFVarValues(h, channel);
        FAR_POLAR_CHECK(cv.size() == n,
                        "EvaluateBasisFaceVarying: basis size differs from the patch's");
        std::copy(cv.begin(), cv.end(), idx);
    };
    double* out[6] = {wP, wDu, wDv, wDuu, wDuv, wDvv};
    return coordBasis(coord, *this, basis, cvs, indices, out);
}

void PolarPatchTable::EvaluateFaceVarying(PolarPatchCoord const& coord,
                                          std::vector<double> const& points, int channel, double* P,
                                          double* Du, double* Dv, double* Duu, double* Duv,
                                          double* Dvv) const {
    size_t width = GetFVarValueWidth(channel);
    FAR_POLAR_CHECK(points.size() == width * (size_t)GetNumFVarPoints(channel),
                    "EvaluateFaceVarying: expected GetNumFVarPoints() values (ComputeFVarPoints)");
    int idx[PolarPatchCoord::kMaxBasisPoints];
    double w[6][PolarPatchCoord::kMaxBasisPoints];
    double* wp[6] = {w[0], w[1], w[2], w[3], w[4], w[5]};
    int n = EvaluateBasisFaceVarying(coord, idx, w[0], w[1], w[2], w[3], w[4], w[5], channel);
    double* out[6] = {P, Du, Dv, Duu, Duv, Dvv};
    internal::WeightedSums(n, idx, wp, points, width, out, 6);
}

//------------------------------------------------------------------------------

void ConvertToPtexDerivatives(PolarPatchCoord const* coords, int count, int length, int stride,
                              float* du, float* dv, float* duu, float* duv, float* dvv) {
    convert(coords, count, length, stride, du, dv, duu, duv, dvv);
}

void ConvertToPtexDerivatives(PolarPatchCoord const* coords, int count, int length, int stride,
                              double* du, double* dv, double* duu, double* duv, double* dvv) {
    convert(coords, count, length, stride, du, dv, duu, duv, dvv);
}

}  // namespace far_polar
