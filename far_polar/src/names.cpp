//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The one table of option names (far_polar/names.h).
//
#include "far_polar/names.h"

#include <cstddef>

namespace far_polar {

namespace {

template <typename E>
struct Named {
    char const* name;
    E value;
};

using Opt = SdcOptions;

Named<SubdivisionScheme> const kScheme[] = {
    {"c2ps", SubdivisionScheme::C2PS},
    {"catmark", SubdivisionScheme::Catmark},
};
Named<StencilLayout> const kLayout[] = {
    {"composed", StencilLayout::Composed},
    {"flattened", StencilLayout::Flattened},
    {"per-level", StencilLayout::PerLevel},
};
// In Sdc's order, FVAR_LINEAR_NONE .. FVAR_LINEAR_ALL.
Named<Opt::FVarLinearInterpolation> const kFVar[] = {
    {"none", Opt::FVAR_LINEAR_NONE},
    {"corners-only", Opt::FVAR_LINEAR_CORNERS_ONLY},
    {"corners-plus1", Opt::FVAR_LINEAR_CORNERS_PLUS1},
    {"corners-plus2", Opt::FVAR_LINEAR_CORNERS_PLUS2},
    {"boundaries", Opt::FVAR_LINEAR_BOUNDARIES},
    {"all", Opt::FVAR_LINEAR_ALL},
};
Named<Opt::VtxBoundaryInterpolation> const kBoundary[] = {
    {"none", Opt::VTX_BOUNDARY_NONE},
    {"edge-only", Opt::VTX_BOUNDARY_EDGE_ONLY},
    {"edge-and-corner", Opt::VTX_BOUNDARY_EDGE_AND_CORNER},
};
Named<Opt::CreasingMethod> const kCreasing[] = {
    {"uniform", Opt::CREASE_UNIFORM},
    {"chaikin", Opt::CREASE_CHAIKIN},
};
Named<Opt::TriangleSubdivision> const kTriangle[] = {
    {"catmark", Opt::TRI_SUB_CATMARK},
    {"smooth", Opt::TRI_SUB_SMOOTH},
};

template <typename E, size_t N>
char const* nameOf(Named<E> const (&table)[N], E value) {
    for (Named<E> const& t : table)
        if (t.value == value)
            return t.name;
    return "?";
}

template <typename E, size_t N>
bool parse(Named<E> const (&table)[N], std::string const& name, E* out) {
    for (Named<E> const& t : table)
        if (name == t.name) {
            *out = t.value;
            return true;
        }
    return false;
}

template <typename E, size_t N>
std::vector<std::string> names(Named<E> const (&table)[N]) {
    std::vector<std::string> v;
    for (Named<E> const& t : table)
        v.push_back(t.name);
    return v;
}

}  // namespace

char const* ToString(SubdivisionScheme v) {
    return nameOf(kScheme, v);
}
char const* ToString(StencilLayout v) {
    return nameOf(kLayout, v);
}
char const* ToString(Opt::FVarLinearInterpolation v) {
    return nameOf(kFVar, v);
}
char const* ToString(Opt::VtxBoundaryInterpolation v) {
    return nameOf(kBoundary, v);
}
char const* ToString(Opt::CreasingMethod v) {
    return nameOf(kCreasing, v);
}
char const* ToString(Opt::TriangleSubdivision v) {
    return nameOf(kTriangle, v);
}

bool Parse(std::string const& s, SubdivisionScheme* out) {
    return parse(kScheme, s, out);
}
bool Parse(std::string const& s, StencilLayout* out) {
    return parse(kLayout, s, out);
}
bool Parse(std::string const& s, Opt::FVarLinearInterpolation* out) {
    return parse(kFVar, s, out);
}
bool Parse(std::string const& s, Opt::VtxBoundaryInterpolation* out) {
    return parse(kBoundary, s, out);
}
bool Parse(std::string const& s, Opt::CreasingMethod* out) {
    return parse(kCreasing, s, out);
}
bool Parse(std::string const& s, Opt::TriangleSubdivision* out) {
    return parse(kTriangle, s, out);
}

template <>
std::vector<std::string> GetNames<SubdivisionScheme>() {
    return names(kScheme);
}
template <>
std::vector<std::string> GetNames<StencilLayout>() {
    return names(kLayout);
}
template <>
std::vector<std::string> GetNames<Opt::FVarLinearInterpolation>() {
    return names(kFVar);
}
template <>
std::vector<std::string> GetNames<Opt::VtxBoundaryInterpolation>() {
    return names(kBoundary);
}
template <>
std::vector<std::string> GetNames<Opt::CreasingMethod>() {
    return names(kCreasing);
}
template <>
std::vector<std::string> GetNames<Opt::TriangleSubdivision>() {
    return names(kTriangle);
}

}  // namespace far_polar
