//
// Tests of the mesh-free C^2PS rules (far_polar/polarScheme.h) against the
// paper's formulas: eq. (1)-(5), the n = 6 worked example of section 3,
// Table 1 and eq. (27)/(32).
//
#include "far_polar/polarScheme.h"
#include "far_polar/polarLimit.h"

#include "shapeCatalog.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace far_polar;

namespace {
double c(double t) {
    return std::cos(2.0 * M_PI * t);
}

// Evaluates a Fourier row on a scalar 1-link directly (moments by their definition).
double applyRow(FourierRow const& r, double q00, std::vector<double> const& link) {
    int n = (int)link.size();
    double v = r.pole * q00;
    for (int k = 0; k < kNumMoments; ++k) {
        double m = 0.0;
        for (int h = 0; h < n; ++h)
            m += PolarScheme::MomentWeight(Moment(k), n, h) * link[h];
        v += r.moment[k] * m;
    }
    return v;
}

std::vector<double> randomLink(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> l(n);
    for (double& x : l)
        x = u(rng);
    return l;
}
}  // namespace

TEST(PolarScheme, WorkedExampleValence6) {
    // Section 3: q^1_10 = 1/2 q00 + 1/6 sum_h (1/2 + c_{h/6} + 1/2 c_{2h/6}) q_1h and
    // q^1_11 with h - 1/2 in place of h.
    std::vector<double> w0 = PolarScheme::LinkRuleDense(6, 0),
                        w1 = PolarScheme::LinkRuleDense(6, 1);
    for (int h = 0; h < 6; ++h) {
        EXPECT_NEAR(w0[h], (0.5 + c(h / 6.0) + 0.5 * c(2.0 * h / 6.0)) / 6.0, 1e-15);
        EXPECT_NEAR(w1[h], (0.5 + c((h - 0.5) / 6.0) + 0.5 * c(2.0 * (h - 0.5) / 6.0)) / 6.0,
                    1e-15);
    }
    // b_{h-j/2} peaks at h = j/2: the even 1-link point sits on spoke h = j/2.
    EXPECT_EQ(std::max_element(w0.begin(), w0.end()) - w0.begin(), 0);
    std::vector<double> w4 = PolarScheme::LinkRuleDense(6, 4);
    EXPECT_EQ(std::max_element(w4.begin(), w4.end()) - w4.begin(), 2);
}

TEST(PolarScheme, RuleWeightsSumToOne) {
    for (int n : {3, 4, 5, 6, 7, 12, 24, 100, 1000}) {
        FourierRow pole = PolarScheme::PoleRule();
        EXPECT_NEAR(pole.pole + pole.moment[kMean], 1.0, 1e-15);
        for (int j = 0; j < 2 * n; j += std::max(1, n / 7)) {
            std::vector<double> b = PolarScheme::LinkRuleDense(n, j);
            double sum = 0.5;
            for (double x : b)
                sum += x;
            EXPECT_NEAR(sum, 1.0, 1e-12) << "rule (2), n=" << n << " j=" << j;
            std::vector<double> d = PolarScheme::TwoLinkFourierTermDense(n, j);
            double sd = 11.0 / 12.0 + 1.0 / 12.0;  // q~ rows are affine
            for (double x : d)
                sd += x;
            EXPECT_NEAR(sd, 1.0, 1e-12) << "rule (3), n=" << n << " j=" << j;
        }
    }
}

TEST(PolarScheme, FourierRowsEqualTheDenseSumsOfEq4) {
    for (int n : {3, 4, 5, 6, 9, 24, 64, 257}) {
        std::vector<double> link = randomLink(n, 7u + n);
        double q00 = 0.3;
        for (int j = 0; j < 2 * n; ++j) {
            double dense2 = 0.5 * q00, dense3 = 0.0;
            std::vector<double> b = PolarScheme::LinkRuleDense(n, j);
            std::vector<double> d = PolarScheme::TwoLinkFourierTermDense(n, j);
            for (int h = 0; h < n; ++h) {
                // eq. (4) written out once more, independently of the library
                double g = h - 0.5 * j;
                EXPECT_NEAR(b[h], (0.5 + c(g / n) + 0.5 * c(2 * g / n)) / n, 1e-15);
                EXPECT_NEAR(d[h], -c(g / n) / (6.0 * n), 1e-15);
                dense2 += b[h] * link[h];
                dense3 += d[h] * link[h];
            }
            EXPECT_NEAR(applyRow(PolarScheme::LinkRule(n, j), q00, link), dense2, 1e-13);
            EXPECT_NEAR(applyRow(PolarScheme::TwoLinkFourierTerm(n, j), q00, link), dense3, 1e-13);
        }
        double dense1 = 0.75 * q00;
        for (double x : link)
            dense1 += x / (4.0 * n);
        EXPECT_NEAR(applyRow(PolarScheme::PoleRule(), q00, link), dense1, 1e-14);
    }
}

TEST(PolarScheme, RefinedMomentsFollowFromRule2) {
    // Moments of the refined 1-link computed from its 2n points by definition
    // equal the closed forms used to carry them level to level.
    for (int n : {3, 4, 5, 8, 31, 128}) {
        std::vector<double> link = randomLink(n, 99u + n);
        double q00 = -0.7;
        std::vector<double> refined(2 * n);
        for (int j = 0; j < 2 * n; ++j) {
            refined[j] = 0.5 * q00;
            std::vector<double> b = PolarScheme::LinkRuleDense(n, j);
            for (int h = 0; h < n; ++h)
                refined[j] += b[h] * link[h];
        }
        for (int k = 0; k < kNumMoments; ++k) {
            double direct = 0.0;
            for (int j = 0; j < 2 * n; ++j)
                direct += PolarScheme::MomentWeight(Moment(k), 2 * n, j) * refined[j];
            EXPECT_NEAR(applyRow(PolarScheme::RefinedMoment(Moment(k)), q00, link), direct, 1e-13)
                << "n=" << n << " moment " << k;
        }
    }
}

namespace {
// Table 1's right eigenvectors v_k restricted to links 0 and 1 (what p0..p5
// read): (v_k)_{ij} = (v^_k)_i op_k(j/n).
void table1Net(int k, int n, double* pole, std::vector<double>& link) {
    auto const& vhat = test::Table1RightEigenvectors();
    *pole = vhat[k][0];
    link.resize(n);
    for (int j = 0; j < n; ++j) {
        double t = double(j) / n;
        double op = test::Table1Op(k, t);
        link[j] = vhat[k][1] * op;
    }
}
}  // namespace

TEST(PoleLimit, MatchesTable1Eigenvectors) {
    // p_k(v_l) = delta_kl (w_k^T v_l = delta, Table 1's normalisation).
    for (int n : {5, 6, 8, 24, 100}) {
        for (int l = 0; l < 6; ++l) {
            double pole;
            std::vector<double> link;
            table1Net(l, n, &pole, link);
            for (int k = 0; k < 6; ++k)
                EXPECT_NEAR(applyRow(PoleJet::EigenRow(k), pole, link), k == l ? 1.0 : 0.0, 1e-13)
                    << "n=" << n << " p" << k << "(v" << l << ")";
        }
    }
}

TEST(PoleLimit, PrintedEq27DisagreesWithTable1ForP3P4P5) {
    // Eq. (27) as printed: p3 = beta(-q00 + a0), beta = 2/3, and p4 = a2, p5 = b2.
    // On Table 1's v3, v4, v5 these give 2/3, 1/3, 1/3 instead of 1; the corrected
    // forms (p3 = -q00 + a0, p4 = 3 a2, p5 = 3 b2) give 1, and are consistent with
    // eq. (34): q00' = p0 - p3/12.
    int n = 12;
    double pole;
    std::vector<double> link;
    table1Net(3, n, &pole, link);
    double a0 = 0.0;
    for (double x : link)
        a0 += x / n;
    EXPECT_NEAR(2.0 / 3.0 * (-pole + a0), 2.0 / 3.0, 1e-14);
    EXPECT_NEAR(applyRow(PoleJet::EigenRow(3), pole, link), 1.0, 1e-14);
    table1Net(4, n, &pole, link);
    double a2 = 0.0;
    for (int j = 0; j < n; ++j)
        a2 += c(2.0 * j / n) * link[j] / n;
    EXPECT_NEAR(a2, 1.0 / 3.0, 1e-14);
    EXPECT_NEAR(applyRow(PoleJet::EigenRow(4), pole, link), 1.0, 1e-14);
    // eq. (34) with the corrected p0, p3 reproduces rule (1) on random data
    link = randomLink(n, 5);
    pole = 0.4;
    double p0 = applyRow(PoleJet::EigenRow(0), pole, link);
    double p3 = applyRow(PoleJet::EigenRow(3), pole, link);
    EXPECT_NEAR(applyRow(PolarScheme::PoleRule(), pole, link), p0 - p3 / 12.0, 1e-14);
}

TEST(PoleLimit, CurvatureOfParaboloidAndSaddle) {
    // x(u,v) = (u, v, a(u^2+v^2) + b(u^2-v^2) + 2 e uv): K = 4(a^2 - b^2 - e^2),
    // H = 2a (mean curvature along the normal (0,0,1)).
    for (auto abc : {std::array<double, 3>{0.5, 0.0, 0.0}, std::array<double, 3>{0.0, 0.7, 0.0},
                     std::array<double, 3>{0.2, 0.1, -0.3}}) {
        double a = abc[0], b = abc[1], e = abc[2];
        // moments that realise p0 = 0, p1 = x, p2 = y, p3 = a z, p4 = b z, p5 = e z
        PoleJet::Vec3 q00 = {0, 0, -a};  // p3 = -q00 + a0 with a0 = 0 ... chosen below
        std::array<PoleJet::Vec3, kNumMoments> m{};
        // p0 = 2/3 q00 + 1/3 a0 = 0 and p3 = -q00 + a0 = a  =>  q00 = -a/3, a0 = 2a/3
        q00 = {0, 0, -a / 3.0};
        m[kMean] = {0, 0, 2.0 * a / 3.0};
        m[kCos1] = {0.5, 0, 0};
        m[kSin1] = {0, 0.5, 0};
        m[kCos2] = {0, 0, b / 3.0};
        m[kSin2] = {0, 0, e / 3.0};
        PoleJet jet = PoleJet::FromMoments(q00, m);
        EXPECT_NEAR(jet.limit[2], 0.0, 1e-15);
        EXPECT_NEAR(jet.p[3][2], a, 1e-15);
        EXPECT_NEAR(jet.normal[2], 1.0, 1e-15);
        EXPECT_NEAR(jet.gaussian, 4.0 * (a * a - b * b - e * e), 1e-13);
        EXPECT_NEAR(jet.mean, 2.0 * a, 1e-13);
    }
}

TEST(PoleLimit, ParaboloidCapsOfEveryValenceHaveTheClosedFormJet) {
    // The catalog's caps: pole at 0, ring r at height 0.1 r^2, so the 1-link
    // (radius 1) has a0 = (0, 0, 0.1), a1 = (1/2, 0, 0), b1 = (0, 1/2, 0):
    // p0 = (0, 0, 0.1/3), p1 = x, p2 = y, p3 = 0.1 z, and the z parts of p4,
    // p5 vanish (eq. 27 corrected), so K = 4 * 0.1^2, H = 2 * 0.1, normal z.
    for (test::CatalogShape const& cap : test::ShapeCatalog::Get().CapsByValence()) {
        SCOPED_TRACE(cap.name);
        int n = cap.valence;
        ASSERT_EQ(cap.mesh.numVertices, 1 + 4 * n);
        PoleJet::Vec3 q00 = {cap.mesh.positions[0], cap.mesh.positions[1], cap.mesh.positions[2]};
        std::vector<double> link1(cap.mesh.positions.begin() + 3,
                                  cap.mesh.positions.begin() + 3 + 3 * n);
        PoleJet jet = PoleJet::FromLink(q00, link1);
        EXPECT_NEAR(jet.limit[0], 0.0, 1e-12);
        EXPECT_NEAR(jet.limit[1], 0.0, 1e-12);
        EXPECT_NEAR(jet.limit[2], 0.1 / 3.0, 1e-12);
        EXPECT_NEAR(jet.normal[0], 0.0, 1e-12);
        EXPECT_NEAR(jet.normal[1], 0.0, 1e-12);
        EXPECT_NEAR(jet.normal[2], 1.0, 1e-12);
        EXPECT_NEAR(jet.gaussian, 4.0 * 0.1 * 0.1, 1e-12);
        EXPECT_NEAR(jet.mean, 2.0 * 0.1, 1e-12);
    }
}

namespace {
// The RTS subdivision matrix of Definition 1 (eq. 9-12) on 6 links, the pole
// listed n times ("distributing the contribution of the polar vertex among its
// n copies"); index (i, j) -> i * n + j.
std::vector<double> RtsMatrix(int n) {
    int N = 6 * n;
    std::vector<double> A((size_t)N * N, 0.0);
    auto at = [&](int i, int j, int k, int l) -> double& {
        return A[(size_t)(i * n + ((j % n) + n) % n) * N + k * n + ((l % n) + n) % n];
    };
    for (int j = 0; j < n; ++j) {
        for (int h = 0; h < n; ++h) {
            at(0, j, 0, h) += 0.75 / n;  // (9)
            at(0, j, 1, h) += 0.25 / n;
            at(1, j, 0, h) += 0.5 / n;  // (10)
            at(1, j, 1, h) += PolarScheme::B(n, h - j);
            at(2, j, 1, h) += PolarScheme::D(n, h - j);  // (11)
        }
        at(2, j, 1, j) += 11.0 / 12.0;
        at(2, j, 2, j) += 1.0 / 12.0;
        at(3, j, 1, j) += 0.5;  // (12)
        at(3, j, 2, j) += 0.5;
        at(4, j, 1, j) += 0.125;
        at(4, j, 2, j) += 0.75;
        at(4, j, 3, j) += 0.125;
        at(5, j, 2, j) += 0.5;
        at(5, j, 3, j) += 0.5;
    }
    return A;
}

// Table 1: right eigenvectors v_k (all six links) and left eigenvectors w_k.
void Table1Vectors(int k, int n, std::vector<double>& v, std::vector<double>& w) {
    auto const& vhat = test::Table1RightEigenvectors();
    static const double what[6][2] = {{2.0 / 3, 1.0 / 3}, {0, 2}, {0, 2}, {-1, 1}, {0, 3}, {0, 3}};
    v.assign(6 * n, 0.0);
    w.assign(6 * n, 0.0);
    for (int j = 0; j < n; ++j) {
        double t = double(j) / n;
        double op = test::Table1Op(k, t);
        for (int i = 0; i < 6; ++i)
            v[i * n + j] = vhat[k][i] * op;
        for (int i = 0; i < 2; ++i)
            w[i * n + j] = what[k][i] * op / n;
    }
}
}  // namespace

TEST(RtsSpectrum, LeadingEigenvaluesAreThoseOfTable1) {
    const double lambda[6] = {1.0, 0.5, 0.5, 0.25, 0.25, 0.25};
    for (int n : {5, 8, 13}) {
        int N = 6 * n;
        std::vector<double> A = RtsMatrix(n);
        std::vector<std::vector<double>> V(6), W(6);
        for (int k = 0; k < 6; ++k) {
            Table1Vectors(k, n, V[k], W[k]);
            for (int r = 0; r < N; ++r) {  // A v = lambda v
                double av = 0.0;
                for (int col = 0; col < N; ++col)
                    av += A[(size_t)r * N + col] * V[k][col];
                EXPECT_NEAR(av, lambda[k] * V[k][r], 1e-12)
                    << "n=" << n << " v" << k << " row " << r;
            }
            for (int col = 0; col < N; ++col) {  // w^T A = lambda w^T
                double wa = 0.0;
                for (int r = 0; r < N; ++r)
                    wa += W[k][r] * A[(size_t)r * N + col];
                EXPECT_NEAR(wa, lambda[k] * W[k][col], 1e-12) << "n=" << n << " w" << k;
            }
        }
        for (int k = 0; k < 6; ++k)
            for (int l = 0; l < 6; ++l) {
                double d = 0.0;
                for (int r = 0; r < N; ++r)
                    d += W[k][r] * V[l][r];
                EXPECT_NEAR(d, k == l ? 1.0 : 0.0, 1e-12) << "w" << k << ".v" << l;
            }
        // The rest of the spectrum lies below mu = 1/4: power iteration on A
        // with the six eigen-directions projected out.
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(-1, 1);
        std::vector<double> x(N), y(N);
        for (double& e : x)
            e = u(rng);
        double rate = 0.0;
        for (int it = 0; it < 400; ++it) {
            for (int r = 0; r < N; ++r) {
                y[r] = 0.0;
                for (int col = 0; col < N; ++col)
                    y[r] += A[(size_t)r * N + col] * x[col];
            }
            for (int k = 0; k < 6; ++k) {
                double p = 0.0;
                for (int r = 0; r < N; ++r)
                    p += W[k][r] * y[r];
                for (int r = 0; r < N; ++r)
                    y[r] -= p * V[k][r];
            }
            double nx = 0.0, ny = 0.0;
            for (int r = 0; r < N; ++r)
                nx += x[r] * x[r], ny += y[r] * y[r];
            rate = std::sqrt(ny / nx);
            for (int r = 0; r < N; ++r)
                x[r] = y[r] / std::sqrt(ny);
        }
        std::cout << "RTS n=" << n << ": largest remaining |eigenvalue| ~ " << rate << "\n";
        EXPECT_LT(rate, 0.25 - 1e-3) << "n=" << n;
    }
}
