//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// Far's explicit-array constructors are protected; these thin subclasses fill
// the tables (moving the arrays in where they can) and add nothing else, so the
// objects are plain Far tables to every consumer.
//
#ifndef FAR_POLAR_SRC_FAR_TABLES_H
#define FAR_POLAR_SRC_FAR_TABLES_H

#include "far_polar/polarStencilTableFactory.h"

#include <memory>
#include <vector>

namespace far_polar {
namespace internal {

template <typename REAL>
class OwnedStencilTable : public FarStencilTableReal<REAL> {
public:
    OwnedStencilTable(int numControl, std::vector<int>&& sizes, std::vector<int>&& offsets,
                      std::vector<int>&& indices, std::vector<REAL>&& weights) {
        this->_numControlVertices = numControl;
        this->_sizes = std::move(sizes);
        this->_offsets = std::move(offsets);
        this->_indices = std::move(indices);
        this->_weights = std::move(weights);
    }
};

template <typename REAL>
class OwnedLimitStencilTable : public FarLimitStencilTableReal<REAL> {
    using Base = FarLimitStencilTableReal<REAL>;

public:
    // Empty second-derivative arrays mean "not available".
    OwnedLimitStencilTable(int numControl, std::vector<int> const& sizes,
                           std::vector<int> const& offsets, std::vector<int> const& indices,
                           std::vector<REAL> const& weights, std::vector<REAL> const& du,
                           std::vector<REAL> const& dv, std::vector<REAL> const& duu,
                           std::vector<REAL> const& duv, std::vector<REAL> const& dvv)
        : Base(numControl, offsets, sizes, indices, weights, du, dv, duu, duv, dvv,
               // Not "true, 0": with includeCoarseVerts Far's copy loop jumps back
               // to firstOffset after numControlVerts stencils, which overruns the
               // arrays when there are more stencils than sources.
               /*includeCoarseVerts=*/false, /*firstOffset=*/0) {}
};

template <typename REAL>
std::vector<REAL> ToReal(std::vector<double> const& v) {
    return std::vector<REAL>(v.begin(), v.end());
}

/// Sizes and offsets of \p rows in Far's layout (one entry per row).
inline void FarRowLayout(SparseRows const& rows, std::vector<int>* sizes,
                         std::vector<int>* offsets) {
    int n = rows.GetNumRows();
    sizes->resize(n);
    offsets->assign(rows.offsets.begin(), rows.offsets.end() - 1);
    for (int r = 0; r < n; ++r)
        (*sizes)[r] = rows.GetRowSize(r);
}

/// Raw rows as a Far table with rows.numColumns source elements.
template <typename REAL>
std::unique_ptr<FarStencilTableReal<REAL> const> TableFromRows(SparseRows const& rows);

/// Raw rows (value + derivatives, same sparsity) as a Far limit table; the
/// second derivatives may be empty (then the table has none).
template <typename REAL>
std::unique_ptr<FarLimitStencilTableReal<REAL> const> LimitTableFromRows(
    SparseRows const& value, std::vector<double> const& du, std::vector<double> const& dv,
    std::vector<double> const& duu, std::vector<double> const& duv, std::vector<double> const& dvv);

}  // namespace internal
}  // namespace far_polar

#endif
