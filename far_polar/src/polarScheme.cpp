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

}  // namespace far_polar
