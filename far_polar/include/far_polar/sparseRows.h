//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_SPARSE_ROWS_H
#define FAR_POLAR_SPARSE_ROWS_H

#include <cstddef>
#include <vector>

namespace far_polar {

/// \brief A row-compressed sparse matrix in double precision: the raw form of a
/// stencil table before it becomes a Far::StencilTableReal.
///
/// Row r has weights[offsets[r] .. offsets[r+1]) on columns indices[...].
/// Columns are distinct within a row.
struct SparseRows {
    int numColumns = 0;           ///< size of the source space
    std::vector<int> offsets{0};  ///< GetNumRows() + 1 entries
    std::vector<int> indices;     ///< column of each weight
    std::vector<double> weights;  ///< the weights

    /// \brief Number of rows (offsets.size() - 1).
    int GetNumRows() const { return (int)offsets.size() - 1; }
    /// \brief Number of weights in row \p r.
    /// @param r 0 <= r < GetNumRows() (not checked)
    int GetRowSize(int r) const { return offsets[r + 1] - offsets[r]; }
    /// \brief Number of weights in all rows.
    size_t GetNumWeights() const { return weights.size(); }

    /// \brief Appends one weight to the row being built (see EndRow()).
    /// @param column the source column, 0 <= column < numColumns
    /// @param weight its weight
    void Add(int column, double weight) {
        indices.push_back(column);
        weights.push_back(weight);
    }
    /// \brief Closes the row being built.
    void EndRow() { offsets.push_back((int)indices.size()); }

    /// \brief y = A x for \p stride-interleaved values (x has numColumns
    /// elements, y GetNumRows()).
    /// @param x numColumns values of \p stride doubles
    /// @param[out] y GetNumRows() values of \p stride doubles
    /// @param stride doubles per value
    void Apply(double const* x, double* y, int stride = 3) const;
};

/// \brief C = A * B (A's columns are B's rows); weights whose magnitude is at
/// most \p dropTolerance are dropped. Cost linear in the weights produced.
/// @param A the left factor (applied last)
/// @param B the right factor (applied first)
/// @param dropTolerance weights of at most this magnitude are dropped
/// \note Throws far_polar::Error when A.numColumns != B.GetNumRows().
SparseRows Compose(SparseRows const& A, SparseRows const& B, double dropTolerance = 0.0);

}  // namespace far_polar

#endif  // FAR_POLAR_SPARSE_ROWS_H
