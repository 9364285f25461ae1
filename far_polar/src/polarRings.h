//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// The C^2PS step on the rings of one pole alone. A ring grid of level m is,
// in its local index space: 0 the pole, 1..5 the five moments, then row k
// (link k, k = 1..R) column j at 6 + (k-1) N + j, N = n 2^m. One step reads
// rows 1..3 and writes the pole, the moments and rows 1..5 of level m+1:
// rows 0-2 by rules (1)-(3) (polarRows.h), rows 3-5 by the uniform bi-3
// (regular Catmull-Clark) rules, which is what Far computes there when the
// 2-link is regular.
//
#ifndef FAR_POLAR_SRC_POLAR_RINGS_H
#define FAR_POLAR_SRC_POLAR_RINGS_H

#include "polarRows.h"

#include <vector>

namespace far_polar {
namespace internal {

constexpr int kRingRowsOut = 5;  // rows 1..5 of every refined level

inline int RingIndex(int N, int k, int j) {
    return 6 + (k - 1) * N + ((j % N) + N) % N;
}
inline int RingSize(int N, int rows) {
    return 6 + rows * N;
}

/// Emits the rows of one step (level valence N -> 2N) into \p out, which has
/// Add(column, weight) and EndRow(): the pole, five moments, then rows 1..5
/// (2N each) of the next level, over the level's local index space.
template <class Sink>
void EmitRingStep(int N, bool uniform2Link, Sink& out) {
    PolarConfig cfg;
    cfg.pole = 0;
    cfg.link1.resize(N);
    cfg.link2.resize(N);
    for (int j = 0; j < N; ++j) {
        cfg.link1[j] = RingIndex(N, 1, j);
        cfg.link2[j] = RingIndex(N, 2, j);
    }
    auto add = [&out](int c, double w) { out.Add(c, w); };
    AddPolarRow(add, cfg, 1, PolarRowKind::Pole, 0, uniform2Link);
    out.EndRow();
    for (int k = 0; k < kNumMoments; ++k) {
        AddFourierRow(add, PolarScheme::RefinedMoment(Moment(k)), 0, 1);
        out.EndRow();
    }
    for (int j = 0; j < 2 * N; ++j) {
        AddPolarRow(add, cfg, 1, PolarRowKind::Link1, j, uniform2Link);
        out.EndRow();
    }
    for (int j = 0; j < 2 * N; ++j) {
        AddPolarRow(add, cfg, 1, PolarRowKind::Link2, j, uniform2Link);
        out.EndRow();
    }
    static const double w3[3] = {0.125, 0.75, 0.125};
    // Row 2i+1 (i = 1, 2): between rows i and i+1; row 2i (i = 2): at row i.
    auto oddRow = [&](int i) {
        for (int jj = 0; jj < 2 * N; ++jj) {
            int j = jj / 2;
            if (jj % 2 == 0) {
                for (int b = -1; b <= 1; ++b) {
                    out.Add(RingIndex(N, i, j + b), 0.5 * w3[b + 1]);
                    out.Add(RingIndex(N, i + 1, j + b), 0.5 * w3[b + 1]);
                }
            } else {
                for (int a = 0; a <= 1; ++a)
                    for (int b = 0; b <= 1; ++b)
                        out.Add(RingIndex(N, i + a, j + b), 0.25);
            }
            out.EndRow();
        }
    };
    auto evenRow = [&](int i) {
        for (int jj = 0; jj < 2 * N; ++jj) {
            int j = jj / 2;
            if (jj % 2 == 0) {
                for (int a = -1; a <= 1; ++a)
                    for (int b = -1; b <= 1; ++b)
                        out.Add(RingIndex(N, i + a, j + b), w3[a + 1] * w3[b + 1]);
            } else {
                for (int a = -1; a <= 1; ++a)
                    for (int b = 0; b <= 1; ++b)
                        out.Add(RingIndex(N, i + a, j + b), 0.5 * w3[a + 1]);
            }
            out.EndRow();
        }
    };
    oddRow(1);
    evenRow(2);
    oddRow(2);
}

/// A sink applying the rows to 3-vectors as they are emitted.
struct RingValueSink {
    std::vector<double> const* in;
    std::vector<double> out;
    double acc[3] = {0, 0, 0};
    void Add(int c, double w) {
        for (int i = 0; i < 3; ++i)
            acc[i] += w * (*in)[3 * (size_t)c + i];
    }
    void EndRow() {
        out.insert(out.end(), acc, acc + 3);
        acc[0] = acc[1] = acc[2] = 0;
    }
};

}  // namespace internal
}  // namespace far_polar

#endif
