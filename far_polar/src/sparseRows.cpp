//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/sparseRows.h"

#include "far_polar/error.h"

#include <cmath>

namespace far_polar {

void SparseRows::Apply(double const* x, double* y, int stride) const {
    int rows = GetNumRows();
    for (int r = 0; r < rows; ++r) {
        double* out = y + (size_t)r * stride;
        for (int c = 0; c < stride; ++c) out[c] = 0.0;
        for (int k = offsets[r]; k < offsets[r + 1]; ++k) {
            double w = weights[k];
            double const* in = x + (size_t)indices[k] * stride;
            for (int c = 0; c < stride; ++c) out[c] += w * in[c];
        }
    }
}

// Row-by-row sparse product with a dense accumulator over B's columns and a
// list of touched columns, so each row costs what it produces.
SparseRows Compose(SparseRows const& A, SparseRows const& B, double dropTolerance) {
    FAR_POLAR_CHECK(A.numColumns == B.GetNumRows(), "Compose: inner dimensions differ");
    SparseRows C;
    C.numColumns = B.numColumns;
    int rows = A.GetNumRows();
    C.offsets.reserve(rows + 1);
    std::vector<double> acc(B.numColumns, 0.0);
    std::vector<int> mark(B.numColumns, -1);
    std::vector<int> touched;
    for (int r = 0; r < rows; ++r) {
        touched.clear();
        for (int k = A.offsets[r]; k < A.offsets[r + 1]; ++k) {
            double wa = A.weights[k];
            int br = A.indices[k];
            for (int l = B.offsets[br]; l < B.offsets[br + 1]; ++l) {
                int c = B.indices[l];
                if (mark[c] != r) {
                    mark[c] = r;
                    acc[c] = 0.0;
                    touched.push_back(c);
                }
                acc[c] += wa * B.weights[l];
            }
        }
        for (int c : touched)
            if (std::fabs(acc[c]) > dropTolerance || (dropTolerance == 0.0 && acc[c] != 0.0))
                C.Add(c, acc[c]);
        C.EndRow();
    }
    return C;
}

}  // namespace far_polar
