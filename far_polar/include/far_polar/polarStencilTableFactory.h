//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_STENCIL_TABLE_FACTORY_H
#define FAR_POLAR_POLAR_STENCIL_TABLE_FACTORY_H

#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

#include <opensubdiv/far/stencilTable.h>

#include <memory>
#include <type_traits>
#include <vector>

namespace far_polar {

namespace internal {
template <typename REAL>
using FarStencilTableBase =
    std::conditional_t<std::is_same<REAL, float>::value, OpenSubdiv::Far::StencilTable,
                       OpenSubdiv::Far::StencilTableReal<REAL>>;
template <typename REAL>
using FarLimitStencilTableBase =
    std::conditional_t<std::is_same<REAL, float>::value, OpenSubdiv::Far::LimitStencilTable,
                       OpenSubdiv::Far::LimitStencilTableReal<REAL>>;
}  // namespace internal

/// \brief Where each level's extended space sits in one chained buffer
/// [S_0 | S_1 | ... | S_L], S_m = [level-m vertices | level-m moments]: the
/// layout in which the Fourier table and the per-level tables evaluate one
/// after the other in a single Osd vertex buffer.
struct PolarBufferLayout {
    std::vector<int> levelOffset;  ///< first element of S_m
    std::vector<int> numVertices;  ///< vertices of level m (S_m starts with them)
    std::vector<int> numMoments;   ///< moment rows of level m (follow the vertices)
    int totalSize = 0;             ///< elements in the whole chain

    explicit PolarBufferLayout(PolarRefiner const& refiner, int level = -1);
};

/// \brief Options of PolarStencilTableFactoryReal::CreateComposedTable().
struct PolarStencilTableOptions {
    bool flattenMoments = false;  ///< composed table over control vertices alone (O(n) polar rows)
    double dropTolerance = 0.0;   ///< weights with |w| <= this are dropped when composing
};

/// \brief Builds real Far stencil tables from a refined PolarRefiner.
///
/// Three kinds of tables, all Far::StencilTableReal<REAL> (Far::StencilTable
/// for float) that Osd::CpuEvaluator::EvalStencils and Far's UpdateValues take
/// unchanged:
///  - the Fourier table: control vertices -> the five 1-link moments of every
///    pole (the only O(n) rows; 5 rows per pole);
///  - per-level tables: S_m -> S_{m+1} (level m+1 vertices, then its moments),
///    each polar row a handful of weights on the pole and the moments, so a
///    level costs O(its size) at any valence;
///  - the composed table: S_0 = [control vertices | moments] -> level-L
///    vertices; or, with Options::flattenMoments, control vertices -> level-L
///    vertices directly (then polar rows are dense, O(n) weights).
template <typename REAL>
class PolarStencilTableFactoryReal {
public:
    using Table = internal::FarStencilTableBase<REAL>;
    using LimitTable = internal::FarLimitStencilTableBase<REAL>;

    using Options = PolarStencilTableOptions;

    /// \brief Control vertices -> level-0 moments; rows = 5 * GetNumPoles()
    /// (an empty table when there are no poles).
    static std::unique_ptr<Table const> CreateFourierTable(PolarRefiner const& refiner);

    /// \brief S_m -> S_{m+1}; GetNumControlVertices() = |S_m|.
    /// \note Refine first: 0 <= m < refiner.GetMaxLevel().
    static std::unique_ptr<Table const> CreateLevelTable(PolarRefiner const& refiner, int m);

    /// \brief All per-level tables, m = 0 .. GetMaxLevel()-1.
    static std::vector<std::unique_ptr<Table const>> CreateLevelTables(PolarRefiner const& refiner);

    /// \brief S_0 -> level-L vertices (L = \p level, default the refiner's
    /// max level), or control -> level-L with Options::flattenMoments.
    static std::unique_ptr<Table const> CreateComposedTable(PolarRefiner const& refiner,
                                                            int level = -1,
                                                            Options options = Options());

    /// \brief One limit stencil per pole (position, du, dv, duu, duv, dvv of
    /// eq. 32, see PoleJet) over the control vertices alone.
    static std::unique_ptr<LimitTable const> CreatePoleLimitTable(PolarRefiner const& refiner);

    /// \brief Converts raw rows into a Far table with \p numControl source elements.
    static std::unique_ptr<Table const> FromRows(SparseRows const& rows);

    /// \brief Converts raw rows (value + five derivatives, same sparsity) into
    /// a Far limit table.
    static std::unique_ptr<LimitTable const> FromLimitRows(SparseRows const& value,
                                                           std::vector<double> const& du,
                                                           std::vector<double> const& dv,
                                                           std::vector<double> const& duu,
                                                           std::vector<double> const& duv,
                                                           std::vector<double> const& dvv);
};

using PolarStencilTableFactory = PolarStencilTableFactoryReal<float>;

/// \brief The composed operator S_0 -> S_L (level-L vertices and moments) in
/// double precision; the composed table is its first numVertices rows.
SparseRows ComposeLevels(PolarRefiner const& refiner, int level, double dropTolerance = 0.0);

/// \brief Control vertices -> S_0: identity rows, then the Fourier rows.
SparseRows ExtendedControlOperator(PolarRefiner const& refiner);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_STENCIL_TABLE_FACTORY_H
