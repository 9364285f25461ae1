//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_STENCIL_TABLE_FACTORY_H
#define FAR_POLAR_POLAR_STENCIL_TABLE_FACTORY_H

#include "far_polar/error.h"
#include "far_polar/levelOperators.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>

#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

namespace far_polar {

/// \brief Far's stencil table type for \p REAL: Far::StencilTable for float,
/// Far::StencilTableReal<REAL> otherwise.
template <typename REAL>
using FarStencilTableReal =
    std::conditional_t<std::is_same<REAL, float>::value, OpenSubdiv::Far::StencilTable,
                       OpenSubdiv::Far::StencilTableReal<REAL>>;

/// \brief Far's limit stencil table type for \p REAL (Far::LimitStencilTable for float).
template <typename REAL>
using FarLimitStencilTableReal =
    std::conditional_t<std::is_same<REAL, float>::value, OpenSubdiv::Far::LimitStencilTable,
                       OpenSubdiv::Far::LimitStencilTableReal<REAL>>;

/// \brief Where each level's extended space sits in one chained buffer
/// [S_0 | S_1 | ... | S_L], S_m = [level-m vertices | level-m moments]: the
/// layout in which the Fourier table and the per-level tables evaluate one
/// after the other in a single Osd vertex buffer.
struct PolarBufferLayout {
    std::vector<int> levelOffset;  ///< first element of S_m
    std::vector<int> numVertices;  ///< vertices of level m (S_m starts with them)
    std::vector<int> numMoments;   ///< moment rows of level m (follow the vertices)
    int totalSize = 0;             ///< elements in the whole chain

    /// \brief The layout of levels 0 .. \p level (-1: the refiner's max level).
    /// @param refiner the refiner
    /// @param level the last level, or -1
    /// \note Throws far_polar::Error when the level is not refined.
    explicit PolarBufferLayout(PolarRefiner const& refiner, int level = -1);
};

/// \brief Which chain of tables takes the control points to level L.
///
/// The values are those of the stencil file format (docs/stencil-format.md).
enum class StencilLayout : uint32_t {
    Composed =
        0,  ///< Fourier table (control -> level-0 moments), then [control | moments] -> level L
    Flattened = 1,  ///< one table, control -> level L (polar rows dense, O(n) weights)
    PerLevel = 2,   ///< Fourier table, then S_m -> S_{m+1} for m = 0 .. L-1 (PolarBufferLayout)
};

/// \brief One table of a chain: it reads the buffer at [srcOffset, srcOffset +
/// table->GetNumControlVertices()) and writes [dstOffset, dstOffset +
/// table->GetNumStencils()). Stencil indices are relative to srcOffset.
template <typename REAL>
struct PolarStencilStageReal {
    std::unique_ptr<FarStencilTableReal<REAL> const> table;  ///< never null
    int srcOffset = 0;                                       ///< first buffer element read
    int dstOffset = 0;                                       ///< first buffer element written
};

/// \brief The tables that take control points to level L, in evaluation
/// order, with their places in one buffer of bufferSize elements.
///
/// Evaluation: put the control points in buffer elements [0, numControlVertices),
/// run the stages in order (each with Osd::CpuEvaluator::EvalStencils, any Osd
/// evaluator, or Far's UpdateValues at its offsets); the level-L vertices are
/// then elements [outputOffset, outputOffset + numOutputVertices). The limit
/// table, when present, reads [limitSrcOffset, limitSrcOffset +
/// limit->GetNumControlVertices()) of the evaluated buffer and gives one
/// position and its derivatives per level-L vertex.
template <typename REAL>
struct PolarStencilChainReal {
    using Table = FarStencilTableReal<REAL>;            ///< Far's stencil table in REAL
    using LimitTable = FarLimitStencilTableReal<REAL>;  ///< Far's limit stencil table in REAL
    using Stage = PolarStencilStageReal<REAL>;          ///< one table and its offsets

    /// Far's interpolation modes (Far::StencilTableFactory::Mode).
    using Mode = typename OpenSubdiv::Far::StencilTableFactoryReal<REAL>::Mode;

    StencilLayout layout = StencilLayout::Composed;     ///< which chain
    int level = 0;                                      ///< the refinement level L of the output
    Mode interpolationMode = Mode::INTERPOLATE_VERTEX;  ///< what the chain refines
    int fvarChannel = 0;  ///< with INTERPOLATE_FACE_VARYING: the channel
    /// control points, buffer elements [0, numControlVertices): control
    /// vertices, or the channel's control values with INTERPOLATE_FACE_VARYING
    int numControlVertices = 0;
    int bufferSize = 0;         ///< elements of the chained buffer
    int outputOffset = 0;       ///< first buffer element of the level-L vertices
    int numOutputVertices = 0;  ///< level-L vertices (or face-varying values)
    std::vector<Stage> stages;  ///< in evaluation order (tables without stencils left out)
    std::unique_ptr<LimitTable const> limit;  ///< null unless limit stencils were asked for
    int limitSrcOffset = 0;                   ///< first buffer element the limit table reads
    std::vector<LimitKind> limitKind;         ///< with limit: how each row was obtained

    /// \brief Evaluates the stages on \p control (\p stride values per point)
    /// in REAL, summing each stencil in order as Far's UpdateValues does;
    /// returns the whole buffer, bufferSize * stride values.
    /// @param control numControlVertices * stride values
    /// @param stride values per point (> 0)
    /// \note Throws far_polar::Error when control has another size or stride <= 0.
    std::vector<REAL> Evaluate(std::vector<REAL> const& control, int stride = 3) const;

    /// \brief The level-L vertices of Evaluate(): numOutputVertices * stride values.
    /// @param control numControlVertices * stride values
    /// @param stride values per point (> 0)
    /// \note Throws far_polar::Error as Evaluate().
    std::vector<REAL> EvaluateOutput(std::vector<REAL> const& control, int stride = 3) const;
};

/// \brief PolarStencilChainReal in float (Far::StencilTable tables).
using PolarStencilChain = PolarStencilChainReal<float>;

/// \brief Builds real Far stencil tables from a refined PolarRefiner.
///
/// Every table is a Far::StencilTableReal<REAL> (Far::StencilTable for float)
/// that Osd::CpuEvaluator::EvalStencils, the other Osd evaluators and Far's
/// UpdateValues take unchanged. Create() returns a whole chain
/// (PolarStencilChainReal) in one of three layouts:
///  - Composed: the Fourier table (control vertices -> the five 1-link
///    moments of every pole; the only O(n) rows, 5 per pole), then one table
///    S_0 = [control vertices | moments] -> level-L vertices;
///  - PerLevel: the Fourier table, then S_m -> S_{m+1} (level m+1 vertices,
///    then its moments) for every level, each polar row a handful of weights on
///    the pole and the moments, so a level costs O(its size) at any valence;
///  - Flattened: one table, control vertices -> level-L vertices (polar rows
///    dense, O(n) weights).
/// Optionally the chain carries limit stencils of the level-L vertices
/// (CreateLimitRows()) composed onto the range the layout keeps.
template <typename REAL>
class PolarStencilTableFactoryReal {
public:
    using Table = FarStencilTableReal<REAL>;            ///< Far's stencil table in REAL
    using LimitTable = FarLimitStencilTableReal<REAL>;  ///< Far's limit stencil table in REAL
    using Chain = PolarStencilChainReal<REAL>;          ///< what Create() returns

    /// \brief Options of Create().
    struct Options {
        using Layout = StencilLayout;  ///< see StencilLayout
        /// Far's interpolation modes, as in Far::StencilTableFactory::Options.
        using Mode = typename OpenSubdiv::Far::StencilTableFactoryReal<REAL>::Mode;
        Layout layout = Layout::Composed;  ///< which chain of tables
        /// INTERPOLATE_VERTEX (positions: C^2PS at the poles), INTERPOLATE_VARYING
        /// (Far's linear weights; PolarRefiner::Options::varying) or
        /// INTERPOLATE_FACE_VARYING (channel fvarChannel's values, numbered as
        /// internal::PolarFVarLevel numbers them; its moments where it is continuous at a pole).
        Mode interpolationMode = Mode::INTERPOLATE_VERTEX;
        int fvarChannel = 0;                  ///< the face-varying channel
        int level = -1;                       ///< output level L; -1: the refiner's max level
        bool limitStencils = false;           ///< add limit stencils of the level-L vertices
        bool limitSecondDerivatives = false;  ///< with limitStencils: duu, duv, dvv as well
        double dropTolerance = 0.0;           ///< composed tables drop weights with |w| <= this
    };

    /// \brief The chain of tables from the control points to level L.
    /// @param refiner the refiner, refined to options.level
    /// @param options the layout, mode, level and limit stencils
    /// \return the chain; it owns its tables (std::unique_ptr)
    /// \note Throws far_polar::Error when the level is not refined yet, the
    ///       channel does not exist, varying data was not recorded, the layout
    ///       or interpolation mode is unknown, or limit stencils are asked for
    ///       other than vertex data.
    static Chain Create(PolarRefiner const& refiner, Options const& options = Options());

    /// \brief One limit stencil per pole (position, du, dv, duu, duv, dvv of
    /// eq. 32, see PoleJet) over the control vertices alone.
    /// @param refiner the refiner (level 0 is enough)
    /// \note The caller owns the table (std::unique_ptr).
    static std::unique_ptr<LimitTable const> CreatePoleLimitTable(PolarRefiner const& refiner);
};

/// \brief PolarStencilTableFactoryReal in float.
using PolarStencilTableFactory = PolarStencilTableFactoryReal<float>;

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_STENCIL_TABLE_FACTORY_H
