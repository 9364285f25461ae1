//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_STENCIL_IO_H
#define FAR_POLAR_STENCIL_IO_H

#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace far_polar {

/// \brief Which chain of tables a stencil file holds (docs/stencil-format.md).
enum class StencilFileLayout : uint32_t {
    Composed = 0,   ///< Fourier table (control -> level-0 moments), then S_0 -> level L
    Flattened = 1,  ///< one table, control -> level L (dense polar rows)
    PerLevel = 2,   ///< Fourier table, then S_m -> S_{m+1} for m = 0 .. L-1
};

/// \brief Weight precision of a stencil file.
enum class StencilPrecision : uint32_t {
    Float = 4,   ///< IEEE 754 binary32 weights, Far::StencilTable
    Double = 8,  ///< IEEE 754 binary64 weights, Far::StencilTableReal<double>
};

/// \brief Options of CreateStencilFile().
struct StencilExportOptions {
    StencilFileLayout layout = StencilFileLayout::Composed;  ///< which chain to export
    bool limit = false;          ///< add limit stencils (position, du, dv) of the level-L vertices
    double dropTolerance = 0.0;  ///< composed tables drop weights with |w| <= this
};

/// \brief One table of a chain: it reads the buffer at [srcOffset, srcOffset +
/// table->GetNumControlVertices()) and writes [dstOffset, dstOffset +
/// table->GetNumStencils()). Stencil indices are relative to srcOffset.
template <typename REAL>
struct StencilStageReal {
    std::unique_ptr<internal::FarStencilTableBase<REAL> const> table;  ///< never null
    int srcOffset = 0;  ///< first buffer element the table reads
    int dstOffset = 0;  ///< first buffer element the table writes
};

/// \brief The content of a stencil file: real Far tables and where they sit in
/// one chained buffer of GetBufferSize() elements (3D points, say).
///
/// Evaluation: put the control points in buffer elements [0, numControlVertices),
/// run the stages in order (each with Osd::CpuEvaluator::EvalStencils or Far's
/// UpdateValues at its offsets); the level-L vertices are then elements
/// [outputOffset, outputOffset + numOutputVertices). Limit stencils, when
/// present, read [limitSrcOffset, limitSrcOffset + limit->GetNumControlVertices())
/// of the evaluated buffer and give one position, du and dv per level-L vertex
/// (second derivatives are not stored).
template <typename REAL>
struct StencilFileReal {
    using Table = internal::FarStencilTableBase<REAL>;
    using LimitTable = internal::FarLimitStencilTableBase<REAL>;

    StencilFileLayout layout = StencilFileLayout::Composed;  ///< informational
    int level = 0;               ///< the refinement level L of the output
    int numControlVertices = 0;  ///< control points, buffer elements [0, numControlVertices)
    int bufferSize = 0;          ///< elements of the chained buffer
    int outputOffset = 0;        ///< first buffer element of the level-L vertices
    int numOutputVertices = 0;   ///< level-L vertices
    std::vector<StencilStageReal<REAL>> stages;  ///< in evaluation order
    std::unique_ptr<LimitTable const> limit;     ///< null when the file has no limit stencils
    int limitSrcOffset = 0;                      ///< first buffer element the limit table reads
    std::vector<int> faceSizes;                  ///< level-L faces: vertices per face
    std::vector<int> faceVertices;               ///< level-L vertex indices (0-based, relative
                                                 ///< to outputOffset), concatenated
    std::vector<uint8_t> poleTriangle;           ///< 1 for a face of a polar fan
};

using StencilFile = StencilFileReal<float>;

/// \brief What the fixed header of a stencil file says (see ReadStencilFileInfo()).
struct StencilFileInfo {
    uint32_t version = 0;  ///< 2 as written now; 1 for files of far_polar 0.1 (still read)
    StencilPrecision precision = StencilPrecision::Float;
    StencilFileLayout layout = StencilFileLayout::Composed;
    int level = 0;
    int numControlVertices = 0;
    int bufferSize = 0;
    int outputOffset = 0;
    int numOutputVertices = 0;
    int numTables = 0;
    bool hasLimit = false;
    int numFaces = 0;
    uint64_t fileSize = 0;  ///< bytes
};

/// \brief Builds the tables of \p refiner's level \p level in the chain
/// \p options.layout (see StencilFileLayout), plus limit stencils if asked.
///
/// @param[in] refiner  refined to at least \p level
/// @param[in] level    the output level L (default: refiner.GetMaxLevel())
/// @param[in] options  layout, limit stencils, drop tolerance
///
/// \note Stages with no stencils (the Fourier table of a mesh without poles)
///       are left out. Limit stencils are composed onto the buffer range the
///       layout holds: S_0 = [control | moments] for Composed, the control
///       points for Flattened, S_L for PerLevel. Throws far_polar::Error when
///       level is out of range.
template <typename REAL>
StencilFileReal<REAL> CreateStencilFile(PolarRefiner const& refiner, int level = -1,
                                        StencilExportOptions const& options = {});

/// \brief Writes \p file in the format of docs/stencil-format.md (little-endian),
/// atomically: a temporary file next to \p path is renamed over it.
/// \note Checks \p file as ReadStencils() checks a file read (offsets, index
///       ranges, evaluation order); throws far_polar::Error on failure and
///       leaves no file behind.
template <typename REAL>
void WriteStencils(std::string const& path, StencilFileReal<REAL> const& file);

/// \brief Reads and checks only the fixed header of \p path.
/// \note Throws far_polar::Error "PATH: problem" for a short file, a wrong
///       magic, an unknown version (this reader reads 1 and 2) or precision,
///       a file size field that disagrees with the file, an invalid layout,
///       hasLimit or level, a reserved field that is not 0, a count above
///       2^31-1, a buffer layout that does not add up. The CRC and the tables
///       are not checked (ReadStencils() checks them).
StencilFileInfo ReadStencilFileInfo(std::string const& path);

/// \brief Reads a stencil file into real Far tables (Far::StencilTable for
/// REAL = float, Far::StencilTableReal<double> for double). A round trip
/// through WriteStencils() is bit-exact.
///
/// Version-2 files (the writer's) carry a CRC of every byte but the CRC
/// field; version-1 files (far_polar 0.1, CRC of bytes [28, end)) are read
/// too, and checked as strictly.
///
/// \note Throws far_polar::Error "PATH: problem" when the file's precision is
///       not REAL's, and for any malformed file, with one message per problem
///       (docs/stencil-format.md, "Checks a reader must make"): wrong magic,
///       version or precision, a size field that disagrees with the file's
///       length, a CRC mismatch, an invalid layout, hasLimit or level (above
///       PolarRefiner::kMaxLevel), a reserved field set, counts or offsets
///       that do not add up, indices outside a table's source span; a table
///       that reads buffer elements no earlier table wrote (e.g. moments
///       without the Fourier table), that writes onto the control points, onto
///       its own source span or onto what an earlier table wrote; level-L
///       vertices left unwritten; a limit table of the wrong size or with
///       dstOffset not 0; non-finite weights; bad topology (face sizes below 3,
///       vertices out of range, a pole-triangle flag other than 0 and 1, or 1
///       on a face that is not a triangle). Nothing is read past the end of
///       the file.
template <typename REAL>
StencilFileReal<REAL> ReadStencils(std::string const& path);

/// \brief Evaluates the chain of \p file on \p control (3 values per control
/// point) with Far's UpdateValues, in REAL; returns the whole buffer (3 values
/// per element, bufferSize elements).
template <typename REAL>
std::vector<REAL> EvaluateStencilFile(StencilFileReal<REAL> const& file,
                                      std::vector<REAL> const& control);

/// \brief Bytes a file holding \p file takes (header, tables, limit, topology).
template <typename REAL>
uint64_t GetStencilFileSize(StencilFileReal<REAL> const& file);

}  // namespace far_polar

#endif  // FAR_POLAR_STENCIL_IO_H
