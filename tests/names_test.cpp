//
// Tests of far_polar/names.h: one name per value of every option enum, derived
// from OpenSubdiv's own enumerator names; Parse() inverts ToString() and
// nothing else; the front ends' defaults are the library's.
//
#include "far_polar/names.h"

#include "far_polar/objIO.h"
#include "far_polar/stencilIO.h"

#include "testUtils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace far_polar;

namespace {

using Opt = SdcOptions;

// An enumerator's identifier without its prefix, lower case, '_' -> '-':
// FVAR_LINEAR_CORNERS_PLUS1 -> "corners-plus1".
std::string Spelled(std::string id) {
    for (char& c : id)
        c = c == '_' ? '-' : (char)std::tolower((unsigned char)c);
    return id;
}

#define FP_ENUMERATOR(scope, prefix, e) std::make_pair(scope::prefix##e, Spelled(#e))

// Every value of the enum, with the name OpenSubdiv's (or far_polar's)
// identifier gives it.
template <typename E>
void ExpectNames(std::vector<std::pair<E, std::string>> const& values) {
    std::vector<std::string> names = GetNames<E>();
    ASSERT_EQ(names.size(), values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        E v = values[i].first;
        SCOPED_TRACE(values[i].second);
        EXPECT_EQ(ToString(v), values[i].second);
        EXPECT_EQ(names[i], values[i].second);  // in the enum's order
        E back{};
        ASSERT_TRUE(Parse(values[i].second, &back));
        EXPECT_EQ(back, v);
    }
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

}  // namespace

TEST(Names, SdcEnumsAreNamedAfterOpenSubdivsEnumerators) {
    ExpectNames<Opt::FVarLinearInterpolation>({
        FP_ENUMERATOR(Opt, FVAR_LINEAR_, NONE),
        FP_ENUMERATOR(Opt, FVAR_LINEAR_, CORNERS_ONLY),
        FP_ENUMERATOR(Opt, FVAR_LINEAR_, CORNERS_PLUS1),
        FP_ENUMERATOR(Opt, FVAR_LINEAR_, CORNERS_PLUS2),
        FP_ENUMERATOR(Opt, FVAR_LINEAR_, BOUNDARIES),
        FP_ENUMERATOR(Opt, FVAR_LINEAR_, ALL),
    });
    ExpectNames<Opt::VtxBoundaryInterpolation>({
        FP_ENUMERATOR(Opt, VTX_BOUNDARY_, NONE),
        FP_ENUMERATOR(Opt, VTX_BOUNDARY_, EDGE_ONLY),
        FP_ENUMERATOR(Opt, VTX_BOUNDARY_, EDGE_AND_CORNER),
    });
    ExpectNames<Opt::CreasingMethod>({
        FP_ENUMERATOR(Opt, CREASE_, UNIFORM),
        FP_ENUMERATOR(Opt, CREASE_, CHAIKIN),
    });
    ExpectNames<Opt::TriangleSubdivision>({
        FP_ENUMERATOR(Opt, TRI_SUB_, CATMARK),
        FP_ENUMERATOR(Opt, TRI_SUB_, SMOOTH),
    });
    // Sdc's enums hold exactly these values (ALL, EDGE_AND_CORNER, ... last).
    EXPECT_EQ(int(Opt::FVAR_LINEAR_ALL), 5);
    EXPECT_EQ(int(Opt::VTX_BOUNDARY_EDGE_AND_CORNER), 2);
    EXPECT_EQ(int(Opt::CREASE_CHAIKIN), 1);
    EXPECT_EQ(int(Opt::TRI_SUB_SMOOTH), 1);
}

TEST(Names, FarPolarEnumsAreNamedAfterTheirEnumerators) {
    ExpectNames<SubdivisionScheme>({
        FP_ENUMERATOR(SubdivisionScheme, , C2PS),
        FP_ENUMERATOR(SubdivisionScheme, , Catmark),
    });
    // PerLevel is "per-level": words joined by '-', as everywhere.
    ExpectNames<StencilLayout>({
        FP_ENUMERATOR(StencilLayout, , Composed),
        FP_ENUMERATOR(StencilLayout, , Flattened),
        std::make_pair(StencilLayout::PerLevel, std::string("per-level")),
    });
}

// The OBJ tag's integer (OpenSubdiv's shape convention: 0 none .. 5 all) and
// the name of the mode it sets agree with the name list's order.
TEST(Names, ObjTagValuesFollowTheNameOrder) {
    std::vector<std::string> names = GetNames<Opt::FVarLinearInterpolation>();
    std::string const quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    for (int k = 0; k < 6; ++k) {
        ControlMesh m = ReadObjFromString(
            quad + "t facevaryinginterpolateboundary 1/0/0 " + std::to_string(k) + "\n", "q.obj");
        EXPECT_EQ(ToString(m.sdcOptions.GetFVarLinearInterpolation()), names[(size_t)k]);
    }
    ControlMesh untagged = ReadObjFromString(quad, "q.obj");
    EXPECT_EQ(ToString(untagged.sdcOptions.GetVtxBoundaryInterpolation()),
              std::string("edge-only"));
}

TEST(Names, ParseAcceptsOnlyTheNames) {
    Opt::FVarLinearInterpolation mode = Opt::FVAR_LINEAR_BOUNDARIES;
    for (char const* s :
         {"ALL", "All", "corners_only", "cornersonly", "", " all", "all ", "linear"})
        EXPECT_FALSE(Parse(s, &mode)) << s;
    EXPECT_EQ(mode, Opt::FVAR_LINEAR_BOUNDARIES);  // untouched when refused
    StencilLayout layout = StencilLayout::Flattened;
    EXPECT_FALSE(Parse("per_level", &layout));
    EXPECT_FALSE(Parse("perlevel", &layout));
    EXPECT_EQ(layout, StencilLayout::Flattened);
    SubdivisionScheme scheme = SubdivisionScheme::Catmark;
    EXPECT_FALSE(Parse("loop", &scheme));
    EXPECT_FALSE(Parse("C2PS", &scheme));
    EXPECT_EQ(ToString(Opt::FVarLinearInterpolation(17)), std::string("?"));
}

TEST(Names, ParseOrThrowNamesTheChoices) {
    EXPECT_EQ(ParseOrThrow<Opt::CreasingMethod>("chaikin", "creasing"), Opt::CREASE_CHAIKIN);
    try {
        ParseOrThrow<Opt::FVarLinearInterpolation>("linear", "--fvar-interpolation");
        ADD_FAILURE() << "accepted 'linear'";
    } catch (Error const& e) {
        EXPECT_STREQ(e.what(),
                     "unknown --fvar-interpolation 'linear' (none, corners-only, corners-plus1, "
                     "corners-plus2, boundaries or all)");
    }
    EXPECT_EQ(DescribeNames<SubdivisionScheme>(), "c2ps or catmark");
    EXPECT_EQ(DescribeNames<StencilLayout>(), "composed, flattened or per-level");
}

// The defaults every front end shows are the library's: what a refiner, a
// stencil export and an OBJ file without tags get.
TEST(Names, FrontEndDefaultsAreTheLibrarys) {
    EXPECT_EQ(FrontEndDefaults::Scheme(), PolarRefinerOptions().scheme);
    EXPECT_EQ(FrontEndDefaults::Layout(), StencilExportOptions().layout);
    EXPECT_EQ(FrontEndDefaults::Layout(), StencilLayout::Composed);
    ControlMesh untagged =
        ReadObjFromString("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "q.obj");
    Opt const& sdc = untagged.sdcOptions;
    EXPECT_EQ(FrontEndDefaults::FVarInterpolation(), sdc.GetFVarLinearInterpolation());
    EXPECT_EQ(FrontEndDefaults::Boundary(), sdc.GetVtxBoundaryInterpolation());
    EXPECT_EQ(FrontEndDefaults::Creasing(), sdc.GetCreasingMethod());
    EXPECT_EQ(FrontEndDefaults::TriangleSubdivision(), sdc.GetTriangleSubdivision());
    // Far's own defaults, except the boundary (Sdc's is none; OpenSubdiv's
    // shapes and far_polar use edge-only).
    Opt far;
    EXPECT_EQ(FrontEndDefaults::FVarInterpolation(), far.GetFVarLinearInterpolation());
    EXPECT_EQ(FrontEndDefaults::Creasing(), far.GetCreasingMethod());
    EXPECT_EQ(FrontEndDefaults::TriangleSubdivision(), far.GetTriangleSubdivision());
}
