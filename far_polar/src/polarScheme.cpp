//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The rules of section 3 of Myles & Peters, "Bi-3 C^2 Polar Subdivision"
// (SIGGRAPH 2009), written through the trigonometric sums they contain.
//
#include "far_polar/polarScheme.h"

#include <cmath>

namespace far_polar {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
inline double cosT(double t) {
    return std::cos(kTwoPi * t);
}  // c_t of the paper
inline double sinT(double t) {
    return std::sin(kTwoPi * t);
}  // s_t of the paper
}  // namespace

// Eq. (4): b_g = (1/n)(1/2 + c_{g/n} + 1/2 c_{2g/n}).
double PolarScheme::B(int n, double g) {
    return (0.5 + cosT(g / n) + 0.5 * cosT(2.0 * g / n)) / n;
}

// Eq. (4): d_g = -(1/(6n)) c_{g/n}.
double PolarScheme::D(int n, double g) {
    return -cosT(g / n) / (6.0 * n);
}

double PolarScheme::MomentWeight(Moment k, int n, int h) {
    double t = double(h) / n;
    switch (k) {
        case kMean:
            return 1.0 / n;
        case kCos1:
            return cosT(t) / n;
        case kSin1:
            return sinT(t) / n;
        case kCos2:
            return cosT(2.0 * t) / n;
        case kSin2:
            return sinT(2.0 * t) / n;
        default:
            return 0.0;
    }
}

// Rule (1): q'_00 = 3/4 q_00 + 1/(4n) sum_h q_1h = 3/4 q_00 + 1/4 a0.
FourierRow PolarScheme::PoleRule() {
    FourierRow r;
    r.pole = 0.75;
    r.moment[kMean] = 0.25;
    return r;
}

// Rule (2): sum_h b_{h-j/2} q_1h. With tau = j/(2n) and the addition theorem,
// c_{(h-j/2)/n} = c_{h/n} c_tau + s_{h/n} s_tau, and likewise at frequency 2, so
// the sum is (1/2) a0 + c_tau a1 + s_tau b1 + (1/2)(c_{2tau} a2 + s_{2tau} b2).
FourierRow PolarScheme::LinkRule(int n, int j) {
    double tau = double(j) / (2.0 * n);
    FourierRow r;
    r.pole = 0.5;
    r.moment[kMean] = 0.5;
    r.moment[kCos1] = cosT(tau);
    r.moment[kSin1] = sinT(tau);
    r.moment[kCos2] = 0.5 * cosT(2.0 * tau);
    r.moment[kSin2] = 0.5 * sinT(2.0 * tau);
    return r;
}

// Rule (3)'s sum: sum_h d_{h-j/2} q_1h = -(1/6)(c_tau a1 + s_tau b1). In the
// paper's eigencoefficients (p1 = 2 a1, p2 = 2 b1) this is -(1/12)(p1 c + p2 s);
// eq. (36) prints -1/6 there, which does not follow from eq. (4).
FourierRow PolarScheme::TwoLinkFourierTerm(int n, int j) {
    double tau = double(j) / (2.0 * n);
    FourierRow r;
    r.moment[kCos1] = -cosT(tau) / 6.0;
    r.moment[kSin1] = -sinT(tau) / 6.0;
    return r;
}

// The refined 1-link (valence 2n) is the trigonometric polynomial of rule (2)
// sampled at tau = j/(2n); its moments follow from discrete orthogonality
// (exact once 2n >= 5): a0' = (q00 + a0)/2, a1' = a1/2, b1' = b1/2,
// a2' = a2/4, b2' = b2/4 -- the eigenvalues 1/2 and 1/4 of Lemma 5.
FourierRow PolarScheme::RefinedMoment(Moment k) {
    FourierRow r;
    switch (k) {
        case kMean:
            r.pole = 0.5;
            r.moment[kMean] = 0.5;
            break;
        case kCos1:
        case kSin1:
            r.moment[k] = 0.5;
            break;
        case kCos2:
        case kSin2:
            r.moment[k] = 0.25;
            break;
        default:
            break;
    }
    return r;
}

std::vector<double> PolarScheme::LinkRuleDense(int n, int j) {
    std::vector<double> w(n);
    for (int h = 0; h < n; ++h)
        w[h] = B(n, h - 0.5 * j);
    return w;
}

std::vector<double> PolarScheme::TwoLinkFourierTermDense(int n, int j) {
    std::vector<double> w(n);
    for (int h = 0; h < n; ++h)
        w[h] = D(n, h - 0.5 * j);
    return w;
}

// Eigencoefficients (eq. 27 corrected, see the header): coefficients on q00 and
// on the moments.
FourierRow PoleJet::EigenRow(int k) {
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
