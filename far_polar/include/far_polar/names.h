//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The names of far_polar's and Sdc's options, one table for every front end
// (polar_refine, the Python module, osd_viewer, the Blender add-on through
// the module).
//
#ifndef FAR_POLAR_NAMES_H
#define FAR_POLAR_NAMES_H

#include "far_polar/controlMesh.h"
#include "far_polar/error.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"

#include <opensubdiv/sdc/options.h>

#include <string>
#include <vector>

namespace far_polar {

/// \brief Sdc's options, whose enums are named here.
using SdcOptions = OpenSubdiv::Sdc::Options;

/// \brief The name of a value: lower case, words joined by '-'.
///
/// Schemes: "c2ps", "catmark". Stencil layouts: "composed", "flattened",
/// "per-level". Face-varying interpolation (Sdc::Options::FVarLinearInterpolation):
/// "none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all".
/// Boundary interpolation: "none", "edge-only", "edge-and-corner". Creasing:
/// "uniform", "chaikin". Triangle subdivision: "catmark", "smooth".
/// @param value the value to name
/// \return a static string (never null; not to be freed)
/// \note A value outside the enum gives "?".
char const* ToString(SubdivisionScheme value);
char const* ToString(StencilLayout value);  ///< \copydoc ToString(SubdivisionScheme)
char const* ToString(
    SdcOptions::FVarLinearInterpolation value);  ///< \copydoc ToString(SubdivisionScheme)
char const* ToString(
    SdcOptions::VtxBoundaryInterpolation value);         ///< \copydoc ToString(SubdivisionScheme)
char const* ToString(SdcOptions::CreasingMethod value);  ///< \copydoc ToString(SubdivisionScheme)
char const* ToString(
    SdcOptions::TriangleSubdivision value);  ///< \copydoc ToString(SubdivisionScheme)

/// \brief Parses one of ToString()'s names (exactly, case-sensitive).
/// @param[in]  name  the name
/// @param[out] out   the value, set only when \p name is known
/// @return whether \p name is one of the type's names
bool Parse(std::string const& name, SubdivisionScheme* out);
bool Parse(std::string const& name,
           StencilLayout* out);  ///< \copydoc Parse(std::string const&, SubdivisionScheme*)
bool Parse(std::string const& name,
           SdcOptions::FVarLinearInterpolation*
               out);  ///< \copydoc Parse(std::string const&, SubdivisionScheme*)
bool Parse(std::string const& name,
           SdcOptions::VtxBoundaryInterpolation*
               out);  ///< \copydoc Parse(std::string const&, SubdivisionScheme*)
bool Parse(
    std::string const& name,
    SdcOptions::CreasingMethod* out);  ///< \copydoc Parse(std::string const&, SubdivisionScheme*)
bool Parse(std::string const& name,
           SdcOptions::TriangleSubdivision*
               out);  ///< \copydoc Parse(std::string const&, SubdivisionScheme*)

/// \brief Every name of enum \p E, in the enum's order (one of the six types above).
template <typename E>
std::vector<std::string> GetNames();
/// \cond SPECIALIZATIONS
template <>
std::vector<std::string> GetNames<SubdivisionScheme>();
template <>
std::vector<std::string> GetNames<StencilLayout>();
template <>
std::vector<std::string> GetNames<SdcOptions::FVarLinearInterpolation>();
template <>
std::vector<std::string> GetNames<SdcOptions::VtxBoundaryInterpolation>();
template <>
std::vector<std::string> GetNames<SdcOptions::CreasingMethod>();
template <>
std::vector<std::string> GetNames<SdcOptions::TriangleSubdivision>();
/// \endcond

/// \brief GetNames<E>() as a phrase: "a, b or c".
template <typename E>
std::string DescribeNames() {
    std::vector<std::string> names = GetNames<E>();
    std::string s;
    for (size_t i = 0; i < names.size(); ++i)
        s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return s;
}

/// \brief Parse() that throws.
/// @param[in] name  the name
/// @param[in] what  the option's name in the message (a flag, a keyword)
/// \return the value named
/// \note Throws far_polar::Error "unknown WHAT 'NAME' (a, b or c)" when
///       \p name is none of GetNames<E>().
template <typename E>
E ParseOrThrow(std::string const& name, std::string const& what) {
    E value{};
    if (!Parse(name, &value))
        throw Error("unknown " + what + " '" + name + "' (" + DescribeNames<E>() + ")");
    return value;
}

/// \brief The defaults of every front end, from the library's own defaults:
/// PolarRefinerOptions, StencilExportOptions and ControlMesh::DefaultSdcOptions()
/// (what ReadObj() gives a file without tags).
struct FrontEndDefaults {
    /// \brief PolarRefinerOptions::scheme's default.
    static SubdivisionScheme Scheme() { return PolarRefinerOptions().scheme; }
    /// \brief PolarStencilTableFactoryReal::Options::layout's default.
    static StencilLayout Layout() { return PolarStencilTableFactoryReal<double>::Options().layout; }
    /// \brief The default Sdc face-varying interpolation.
    static SdcOptions::FVarLinearInterpolation FVarInterpolation() {
        return ControlMesh::DefaultSdcOptions().GetFVarLinearInterpolation();
    }
    /// \brief The default Sdc boundary interpolation (edge-only).
    static SdcOptions::VtxBoundaryInterpolation Boundary() {
        return ControlMesh::DefaultSdcOptions().GetVtxBoundaryInterpolation();
    }
    /// \brief The default Sdc creasing method.
    static SdcOptions::CreasingMethod Creasing() {
        return ControlMesh::DefaultSdcOptions().GetCreasingMethod();
    }
    /// \brief The default Sdc triangle subdivision.
    static SdcOptions::TriangleSubdivision TriangleSubdivision() {
        return ControlMesh::DefaultSdcOptions().GetTriangleSubdivision();
    }
};

}  // namespace far_polar

#endif  // FAR_POLAR_NAMES_H
