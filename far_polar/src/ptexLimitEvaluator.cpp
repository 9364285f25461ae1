//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PtexLimitEvaluator: ptex (face, u, v) -> the face's Bfr (u, v) -> Surface.
//
#include "far_polar/ptexLimitEvaluator.h"

#include "far_polar/error.h"

#include <algorithm>

namespace far_polar {

PtexLimitEvaluator::PtexLimitEvaluator(PolarSurfaceFactory const& factory,
                                       std::vector<double> const& original) {
    FAR_POLAR_CHECK(
        original.size() == 3 * (size_t)factory.GetRefiner().GetControlMesh().numVertices,
        "PtexLimitEvaluator: expected 3 coordinates per control vertex");
    // The surfaces are level 0's: with a pole preparation, the prepared cage's points.
    std::vector<double> const control = PrepareControlPoints(factory.GetRefiner(), original);
    int nf = factory.GetNumFaces();
    _surfaces.resize(nf);
    _points.resize(nf);
    for (int f = 0; f < nf; ++f) {
        int n = factory.GetFaceParameterization(f).GetFaceSize();
        for (int k = 0; k < (n == 4 ? 1 : n); ++k) {
            _ptexFace.push_back(f);
            _ptexSub.push_back(n == 4 ? -1 : k);
        }
        Surface<double>& s = _surfaces[f];
        if (!factory.InitVertexSurface(f, &s))
            continue;  // a hole: no limit surface
        _points[f].resize(3 * (size_t)s.GetNumPatchPoints());
        s.PreparePatchPoints(control.data(), 3, _points[f].data(), 3);
    }
}

int PtexLimitEvaluator::PtexToFaceCoord(PtexLocation const& L, double uv[2]) const {
    if (L.face < 0 || L.face >= GetNumPtexFaces())
        return -1;
    int f = _ptexFace[L.face];
    double st[2] = {std::min(std::max(L.u, 0.0), 1.0), std::min(std::max(L.v, 0.0), 1.0)};
    if (_ptexSub[L.face] < 0) {
        uv[0] = st[0], uv[1] = st[1];
    } else {
        // The sub-face's tile coordinate is half its normalized (ptex) one:
        // derivatives with respect to it are Far's (twice the ptex ones).
        _surfaces[f].GetParameterization().ConvertNormalizedSubFaceToCoord(_ptexSub[L.face], st,
                                                                           uv);
    }
    return f;
}

bool PtexLimitEvaluator::Evaluate(PtexLocation const& L, double P[3], double Du[3], double Dv[3],
                                  double Duu[3], double Duv[3], double Dvv[3]) const {
    double uv[2];
    int f = PtexToFaceCoord(L, uv);
    if (f < 0 || !_surfaces[f].IsValid())
        return false;
    Surface<double> const& s = _surfaces[f];
    double const* pp = _points[f].data();
    double a[3], b[3];  // where only one first derivative is asked for
    if (Duu || Duv || Dvv) {
        double c[3], d[3], e[3];
        s.Evaluate(uv, pp, 3, P, Du ? Du : a, Dv ? Dv : b, Duu ? Duu : c, Duv ? Duv : d,
                   Dvv ? Dvv : e);
    } else if (Du || Dv) {
        s.Evaluate(uv, pp, 3, P, Du ? Du : a, Dv ? Dv : b);
    } else {
        s.Evaluate(uv, pp, 3, P);
    }
    return true;
}

}  // namespace far_polar
