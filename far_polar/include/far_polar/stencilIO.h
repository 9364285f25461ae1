//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_STENCIL_IO_H
#define FAR_POLAR_STENCIL_IO_H

#include "far_polar/error.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"

#include <opensubdiv/sdc/options.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace far_polar {

/// \brief Which chain of tables a stencil file holds (docs/stencil-format.md).
using StencilFileLayout = StencilLayout;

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
    /// add every face-varying channel of the control mesh (its chain, control
    /// values and level-L value indices; StencilFVarChannelReal)
    bool faceVarying = true;
};

/// \brief One table of a stencil file's chain (see PolarStencilStageReal).
template <typename REAL>
using StencilStageReal = PolarStencilStageReal<REAL>;

/// \brief One face-varying channel of a stencil file (version 3): the chain
/// PolarStencilTableFactoryReal::Create() builds with
/// Options::interpolationMode = INTERPOLATE_FACE_VARYING (same layout and
/// precision as the vertex chain, no limit table), the channel's control
/// values and the level-L value topology.
///
/// The chain's control points are the channel's control values (buffer
/// elements [0, chain.numControlVertices), width components each); its
/// output, elements [chain.outputOffset, chain.outputOffset +
/// chain.numOutputVertices), are the level-L values, numbered as
/// internal::PolarLevel::fvar[channel] numbers them.
///
/// \note Ownership: the channel owns its chain, and the chain owns its
///       tables (std::unique_ptr), so a channel is move-only, like
///       PolarStencilChainReal: moving it moves the tables, nothing is
///       copied, and pointers to the tables stay valid after a move.
template <typename REAL>
struct StencilFVarChannelReal {
    /// the channel's tables and buffer offsets (interpolationMode
    /// INTERPOLATE_FACE_VARYING, fvarChannel the channel's index; no limit table)
    PolarStencilChainReal<REAL> chain;
    int width = 2;  ///< components per value (2 for texture coordinates)
    /// the Sdc face-varying interpolation the tables were built with (informational)
    OpenSubdiv::Sdc::Options::FVarLinearInterpolation fvarInterpolation =
        OpenSubdiv::Sdc::Options::FVAR_LINEAR_ALL;
    std::vector<double> controlValues;  ///< width * chain.numControlVertices components
    /// one level-L value index per face-vertex, parallel to
    /// StencilFileReal::faceVertices (relative to chain.outputOffset)
    std::vector<int> valueIndices;
};

/// \brief The content of a stencil file: a chain of real Far tables
/// (PolarStencilChainReal: stages, buffer offsets, optional limit table), the
/// level-L topology and the face-varying channels.
///
/// Evaluate it as a chain (chain.Evaluate(), or EvaluateStencilFile()). Limit
/// stencils in a file give one position, du and dv per level-L vertex (second
/// derivatives are not stored).
///
/// \note Ownership: the file owns its vertex chain and its channels, and each
///       chain owns its tables (std::unique_ptr), so a StencilFileReal is
///       move-only: return it by value and std::move() it, read its tables
///       through chain.stages[i].table and chain.limit (valid while the file
///       lives, and after the file is moved).
template <typename REAL>
struct StencilFileReal {
    /// the vertex chain: layout, level, buffer offsets, stages, optional limit table
    PolarStencilChainReal<REAL> chain;
    std::vector<int> faceSizes;         ///< level-L faces: vertices per face
    std::vector<int> faceVertices;      ///< level-L vertex indices (0-based, relative
                                        ///< to chain.outputOffset), concatenated
    std::vector<uint8_t> poleTriangle;  ///< 1 for a face of a polar fan
    /// face-varying channels, as ControlMesh::fvarChannels (none in files of
    /// versions 1 and 2)
    std::vector<StencilFVarChannelReal<REAL>> fvarChannels;
};

using StencilFile = StencilFileReal<float>;

/// \brief What the fixed header of a stencil file says (see ReadStencilFileInfo()).
struct StencilFileInfo {
    /// 3 as written now; 2 (no face-varying channels) and 1 (far_polar 0.1) are still read
    uint32_t version = 0;
    StencilPrecision precision = StencilPrecision::Float;    ///< float or double weights
    StencilFileLayout layout = StencilFileLayout::Composed;  ///< which chain of tables
    int level = 0;                                           ///< refinement level L of the output
    int numControlVertices = 0;  ///< control points, buffer elements [0, numControlVertices)
    int bufferSize = 0;          ///< elements of the chained buffer
    int outputOffset = 0;        ///< first buffer element of the level-L vertices
    int numOutputVertices = 0;   ///< level-L vertices
    int numTables = 0;           ///< stencil tables in the chain
    bool hasLimit = false;       ///< whether limit stencils follow the tables
    int numFaces = 0;            ///< level-L faces of the topology section
    int numFVarChannels = 0;     ///< face-varying channel sections (version 3; else 0)
    uint64_t fileSize = 0;       ///< bytes
};

/// \brief The chain PolarStencilTableFactoryReal::Create() builds for
/// \p options (layout, limit stencils of position, du and dv, drop tolerance),
/// with \p refiner's level-L topology: what a stencil file holds.
///
/// @param[in] refiner  refined to at least \p level; not referenced after the
///                     call (the file owns copies of everything it holds)
/// @param[in] level    the output level L (a negative value: refiner.GetMaxLevel())
/// @param[in] options  layout, limit stencils, drop tolerance, face-varying channels
/// @return the file's content, owned by the caller (move-only, see StencilFileReal)
///
/// \note Stages with no stencils (the Fourier table of a mesh without poles)
///       are left out. Limit stencils are composed onto the buffer range the
///       layout holds: S_0 = [control | moments] for Composed, the control
///       points for Flattened, S_L for PerLevel. With options.faceVarying
///       every channel of the control mesh gets its own chain in the same
///       layout (StencilFVarChannelReal).
/// \note Throws far_polar::Error when \p level is above refiner.GetMaxLevel(),
///       and whatever PolarStencilTableFactoryReal::Create() throws.
template <typename REAL>
StencilFileReal<REAL> CreateStencilFile(PolarRefiner const& refiner, int level = -1,
                                        StencilExportOptions const& options = {});

/// \brief Writes \p file in the format of docs/stencil-format.md (little-endian),
/// atomically: a temporary file next to \p path is renamed over it.
///
/// @param[in] path  the file to write (replaced if it exists)
/// @param[in] file  what to write; only read (the tables stay the caller's)
///
/// \note Checks \p file as ReadStencils() checks a file read (offsets, index
///       ranges, evaluation order) and throws far_polar::Error on failure, on
///       a null table, on a channel whose controlValues or valueIndices have
///       the wrong size, and when the file cannot be written; a failed call
///       leaves no file (neither \p path nor the temporary) behind.
template <typename REAL>
void WriteStencils(std::string const& path, StencilFileReal<REAL> const& file);

/// \brief Reads and checks only the fixed header of \p path.
///
/// @param[in] path  the stencil file to read
/// @return the header's fields
///
/// \note Throws far_polar::Error "PATH: problem" when the file cannot be
///       opened or read, for a short file, a wrong magic, an unknown version
///       (this reader reads 1 to 3) or precision, a file size field that
///       disagrees with the file, an invalid layout, hasLimit or level, a
///       reserved field that is not 0 (field 68 in versions 1 and 2;
///       numFVarChannels in version 3), a count above 2^31-1, a buffer layout
///       that does not add up. The CRC and the tables are not checked
///       (ReadStencils() checks them).
StencilFileInfo ReadStencilFileInfo(std::string const& path);

/// \brief Reads a stencil file into real Far tables (Far::StencilTable for
/// REAL = float, Far::StencilTableReal<double> for double). A round trip
/// through WriteStencils() is bit-exact.
///
/// Version-3 files (the writer's) carry a CRC of every byte but the CRC
/// field and may hold face-varying channels; version-2 files (the same
/// without channels) and version-1 files (far_polar 0.1, CRC of bytes
/// [28, end)) are read too, and checked as strictly.
///
/// @param[in] path  the stencil file to read; its precision must be REAL's
/// @return the file's content, owned by the caller (move-only, see StencilFileReal)
///
/// \note Throws far_polar::Error "PATH: problem" when the file cannot be
///       opened or read, when the file's precision is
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
///       on a face that is not a triangle); in a channel section a width of 0
///       or above 64, an interpolation above 5, non-finite control values,
///       the chain checks above on the channel's own buffer, value indices
///       outside the level-L values. Nothing is read past the end of the file.
template <typename REAL>
StencilFileReal<REAL> ReadStencils(std::string const& path);

/// \brief Evaluates the vertex chain of \p file on \p control (3 values per
/// control point) in REAL (PolarStencilChainReal::Evaluate()).
///
/// @param[in] file     the file whose file.chain is evaluated
/// @param[in] control  3 * file.chain.numControlVertices values (x, y, z per point)
/// @return the whole buffer: 3 values per element, file.chain.bufferSize elements
///         (the level-L vertices start at element file.chain.outputOffset)
///
/// \note Throws far_polar::Error when \p control does not hold 3 values per
///       control point.
template <typename REAL>
std::vector<REAL> EvaluateStencilFile(StencilFileReal<REAL> const& file,
                                      std::vector<REAL> const& control);

/// \brief Evaluates channel \p channel's chain of \p file on its control
/// values (StencilFVarChannelReal::controlValues rounded to REAL).
///
/// @param[in] file     the file holding the channel
/// @param[in] channel  index into file.fvarChannels
/// @return the level-L values, width components each (chain.numOutputVertices values)
///
/// \note Throws far_polar::Error when the file has no such channel.
template <typename REAL>
std::vector<REAL> EvaluateStencilFileChannel(StencilFileReal<REAL> const& file, int channel);

/// \brief Bytes a file holding \p file takes (header, tables, limit, topology, channels).
///
/// @param[in] file  the content WriteStencils() would write
/// @return the size of the file WriteStencils() writes, in bytes
///
/// \note Throws far_polar::Error on a null table (as WriteStencils() does).
template <typename REAL>
uint64_t GetStencilFileSize(StencilFileReal<REAL> const& file);

}  // namespace far_polar

#endif  // FAR_POLAR_STENCIL_IO_H
