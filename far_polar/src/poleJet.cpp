//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The pole's jet (eq. 27 corrected, eq. 32) and curvature from derivatives;
// moved here from polarScheme.cpp (declared in polarLimit.h).
//
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"

#include <cmath>

namespace far_polar {

// Eigencoefficients (eq. 27 corrected, see the header): coefficients on q00 and
// on the moments.
FourierRow PoleJet::EigenRow(int k) {
    FAR_POLAR_CHECK(k >= 0 && k < 6, "PoleJet::EigenRow: k must be 0..5");
    FourierRow r;
    switch (k) {
        case 0:  // p0 = 2/3 q00 + 1/3 a0
            r.pole = 2.0 / 3.0;
            r.moment[kMean] = 1.0 / 3.0;
            break;
        case 1:
            r.moment[kCos1] = 2.0;
            break;  // p1 = (2/n) sum c q
        case 2:
            r.moment[kSin1] = 2.0;
            break;  // p2 = (2/n) sum s q
        case 3:     // p3 = -q00 + a0
            r.pole = -1.0;
            r.moment[kMean] = 1.0;
            break;
        case 4:
            r.moment[kCos2] = 3.0;
            break;  // p4 = (3/n) sum c2 q
        case 5:
            r.moment[kSin2] = 3.0;
            break;  // p5 = (3/n) sum s2 q
        default:
            break;
    }
    return r;
}

namespace {
using Vec3 = std::array<double, 3>;
double dot(Vec3 const& a, Vec3 const& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(Vec3 const& a, Vec3 const& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace

bool CurvatureFromDerivatives(Vec3 const& du, Vec3 const& dv, Vec3 const& duu, Vec3 const& duv,
                              Vec3 const& dvv, double* gaussian, double* mean, Vec3* normal) {
    Vec3 n = cross(du, dv);
    double len = std::sqrt(dot(n, n));
    *gaussian = 0.0;
    *mean = 0.0;
    if (normal)
        *normal = {0.0, 0.0, 0.0};
    double E = dot(du, du), F = dot(du, dv), G = dot(dv, dv);
    double det = E * G - F * F;
    if (!(len > 0.0) || !(det > 1e-300) || !std::isfinite(len))
        return false;
    for (double& c : n)
        c /= len;
    if (normal)
        *normal = n;
    double L = dot(duu, n), M = dot(duv, n), N = dot(dvv, n);
    *gaussian = (L * N - M * M) / det;
    *mean = (E * N - 2.0 * F * M + G * L) / (2.0 * det);
    return true;
}

namespace {
// Eq. (32) differentiated at the origin: derivative d as a combination of p_k
// (position, du, dv, duu, duv, dvv).
constexpr double kJet[6][6] = {
    {1, 0, 0, 0, 0, 0}, {0, 1, 0, 0, 0, 0}, {0, 0, 1, 0, 0, 0},
    {0, 0, 0, 2, 2, 0}, {0, 0, 0, 0, 0, 2}, {0, 0, 0, 2, -2, 0},
};
}  // namespace

FourierRow PoleJet::DerivativeRow(int d) {
    FAR_POLAR_CHECK(d >= 0 && d < 6, "PoleJet::DerivativeRow: d must be 0..5");
    FourierRow r;
    for (int k = 0; k < 6; ++k) {
        if (kJet[d][k] == 0.0)
            continue;
        FourierRow e = EigenRow(k);
        r.pole += kJet[d][k] * e.pole;
        for (int i = 0; i < kNumMoments; ++i)
            r.moment[i] += kJet[d][k] * e.moment[i];
    }
    return r;
}

PoleJet PoleJet::FromMoments(Vec3 const& q00, std::array<Vec3, kNumMoments> const& m) {
    PoleJet jet;
    for (int k = 0; k < 6; ++k) {
        FourierRow r = EigenRow(k);
        for (int c = 0; c < 3; ++c) {
            double v = r.pole * q00[c];
            for (int i = 0; i < kNumMoments; ++i)
                v += r.moment[i] * m[i][c];
            jet.p[k][c] = v;
        }
    }
    std::array<Vec3*, 6> out = {&jet.limit, &jet.du, &jet.dv, &jet.duu, &jet.duv, &jet.dvv};
    for (int d = 0; d < 6; ++d)
        for (int c = 0; c < 3; ++c) {
            double v = 0.0;
            for (int k = 0; k < 6; ++k)
                v += kJet[d][k] * jet.p[k][c];
            (*out[d])[c] = v;
        }
    CurvatureFromDerivatives(jet.du, jet.dv, jet.duu, jet.duv, jet.dvv, &jet.gaussian, &jet.mean,
                             &jet.normal);
    return jet;
}

PoleJet PoleJet::FromLink(Vec3 const& q00, std::vector<double> const& link1) {
    int n = (int)(link1.size() / 3);
    std::array<Vec3, kNumMoments> m{};
    for (int k = 0; k < kNumMoments; ++k)
        for (int h = 0; h < n; ++h) {
            double w = PolarScheme::MomentWeight(Moment(k), n, h);
            for (int c = 0; c < 3; ++c)
                m[k][c] += w * link1[3 * h + c];
        }
    return FromMoments(q00, m);
}

}  // namespace far_polar
