//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/sparseRows.h"

#include "far_polar/error.h"

#include <algorithm>
#include <cmath>

namespace far_polar {

void SparseRows::Apply(double const* x, double* y, int stride) const {
    int rows = GetNumRows();
    for (int r = 0; r < rows; ++r) {
        double* out = y + (size_t)r * stride;
        for (int c = 0; c < stride; ++c)
            out[c] = 0.0;
        for (int k = offsets[r]; k < offsets[r + 1]; ++k) {
            double w = weights[k];
            double const* in = x + (size_t)indices[k] * stride;
            for (int c = 0; c < stride; ++c)
                out[c] += w * in[c];
        }
    }
}

namespace {

// The drop rule of Compose(): |w| > tol, and with tol == 0 exact zeros dropped
// (tol < 0 keeps everything, zeros included).
inline bool keep(double w, double tol) {
    return std::fabs(w) > tol || (tol == 0.0 && w != 0.0);
}

// True when B is the identity (row r = {r: 1.0}): ComposeLevels() starts from it.
bool isIdentity(SparseRows const& B) {
    if (B.numColumns != B.GetNumRows())
        return false;
    for (int r = 0; r < B.GetNumRows(); ++r)
        if (B.offsets[r + 1] - B.offsets[r] != 1 || B.indices[B.offsets[r]] != r ||
            B.weights[B.offsets[r]] != 1.0)
            return false;
    return true;
}

struct Slot {
    double acc;
    int mark;
};

// C = A with the drop rule applied (B is the identity).
SparseRows composeWithIdentity(SparseRows const& A, int numColumns, double dropTolerance) {
    SparseRows C;
    C.numColumns = numColumns;
    int rows = A.GetNumRows();
    C.offsets.resize((size_t)rows + 1);
    C.indices.reserve(A.indices.size());
    C.weights.reserve(A.weights.size());
    C.offsets[0] = 0;
    for (int r = 0; r < rows; ++r) {
        for (int k = A.offsets[r]; k < A.offsets[r + 1]; ++k)
            if (keep(A.weights[k], dropTolerance))
                C.Add(A.indices[k], A.weights[k]);
        C.offsets[(size_t)r + 1] = (int)C.indices.size();
    }
    return C;
}

// Reserves C's arrays for A * B: an upper bound per row (sum of the B rows it
// reads, at most B.numColumns), scaled by the fill measured on every 16th row.
// Leaves every slot unmarked.
void reserveProduct(SparseRows const& A, SparseRows const& B, std::vector<Slot>& slot,
                    SparseRows& C) {
    int const* aOff = A.offsets.data();
    int const* aIdx = A.indices.data();
    int const* bOff = B.offsets.data();
    int const* bIdx = B.indices.data();
    double bound = 0.0, sampleBound = 0.0, sampleActual = 0.0;
    for (int r = 0; r < A.GetNumRows(); ++r) {
        long b = 0;
        for (int k = aOff[r]; k < aOff[r + 1]; ++k)
            b += bOff[aIdx[k] + 1] - bOff[aIdx[k]];
        b = std::min<long>(b, B.numColumns);
        bound += (double)b;
        if ((r & 15) == 0 && b > 0) {
            int n = 0;
            for (int k = aOff[r]; k < aOff[r + 1]; ++k)
                for (int l = bOff[aIdx[k]]; l < bOff[aIdx[k] + 1]; ++l) {
                    Slot& s = slot[bIdx[l]];
                    if (s.mark != r)
                        s.mark = r, ++n;
                }
            sampleBound += (double)b;
            sampleActual += n;
        }
    }
    double fill = sampleBound > 0.0 ? sampleActual / sampleBound : 1.0;
    size_t estimate = (size_t)(bound * std::min(1.0, fill * 1.05)) + 1024;
    C.indices.reserve(estimate);
    C.weights.reserve(estimate);
    for (Slot& s : slot)
        s.mark = -1;
}

}  // namespace

// Row-by-row sparse product with a dense accumulator over B's columns and a
// list of touched columns, so each row costs what it produces.
//
// Speed (bench/, BENCHMARKS.md): the output is sized once from a sample of
// rows (growing a std::vector by doubling copies it and touches twice the
// pages), the accumulator and its row mark share one array, and the inner
// loop runs on raw pointers. The summation order is the one of the plain
// loop, so results are bit-identical to it.
SparseRows Compose(SparseRows const& A, SparseRows const& B, double dropTolerance) {
    FAR_POLAR_CHECK(A.numColumns == B.GetNumRows(), "Compose: inner dimensions differ");
    if (isIdentity(B))
        return composeWithIdentity(A, B.numColumns, dropTolerance);
    SparseRows C;
    C.numColumns = B.numColumns;
    int rows = A.GetNumRows();
    int const* aOff = A.offsets.data();
    int const* aIdx = A.indices.data();
    double const* aW = A.weights.data();
    int const* bOff = B.offsets.data();
    int const* bIdx = B.indices.data();
    double const* bW = B.weights.data();

    std::vector<Slot> slot((size_t)B.numColumns, Slot{0.0, -1});
    std::vector<int> touched;
    touched.reserve(256);
    reserveProduct(A, B, slot, C);

    C.offsets.resize((size_t)rows + 1);
    C.offsets[0] = 0;
    Slot* acc = slot.data();
    for (int r = 0; r < rows; ++r) {
        touched.clear();
        for (int k = aOff[r]; k < aOff[r + 1]; ++k) {
            double wa = aW[k];
            int br = aIdx[k];
            int const* ci = bIdx + bOff[br];
            int const* ce = bIdx + bOff[br + 1];
            double const* cw = bW + bOff[br];
            for (; ci != ce; ++ci, ++cw) {
                Slot& s = acc[*ci];
                if (s.mark != r) {
                    s.mark = r;
                    s.acc = 0.0;
                    touched.push_back(*ci);
                }
                s.acc += wa * *cw;
            }
        }
        for (int c : touched) {
            double w = acc[c].acc;
            if (keep(w, dropTolerance))
                C.Add(c, w);
        }
        C.offsets[(size_t)r + 1] = (int)C.indices.size();
    }
    return C;
}

}  // namespace far_polar
