//
// far_polar -- (internal) weighted sums of points: the last step of every
// patch evaluation from basis weights (PolarPatchTable, PolarPatchCoord).
//
#ifndef FAR_POLAR_SRC_WEIGHTED_SUMS_H
#define FAR_POLAR_SRC_WEIGHTED_SUMS_H

#include <cstddef>
#include <vector>

namespace far_polar {
namespace internal {

/// out[d] = sum_k w[d][k] points[idx[k]] for each of the \p count outputs that
/// is not null; points are \p width doubles each.
inline void WeightedSums(int n, int const* idx, double* const w[],
                         std::vector<double> const& points, size_t width, double* const out[],
                         int count) {
    for (int d = 0; d < count; ++d) {
        if (!out[d])
            continue;
        for (size_t c = 0; c < width; ++c)
            out[d][c] = 0.0;
        for (int k = 0; k < n; ++k)
            for (size_t c = 0; c < width; ++c)
                out[d][c] += w[d][k] * points[width * (size_t)idx[k] + c];
    }
}

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_WEIGHTED_SUMS_H
