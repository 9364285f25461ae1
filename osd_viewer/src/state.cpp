//
// far_polar osd_viewer -- names of the state's enums.
//
#include "state.h"

#include "far_polar/names.h"

#include <algorithm>

namespace far_polar {
namespace viewer {

namespace {
constexpr char const* kSchemeNames[] = {"c2ps", "catmark", "split"};
constexpr char const* kDisplayNames[] = {"cage", "wire",  "shaded", "gauss",
                                         "mean", "lines", "limit",  "texture"};
constexpr char const* kLimitColorNames[] = {"gauss", "mean", "shaded"};
// The face-varying modes are named by far_polar/names.h (polar_refine's
// --fvar-interpolation names); Sdc's enum holds kNumFVarModes of them.
using FVarMode = SdcOptions::FVarLinearInterpolation;
static_assert(int(SdcOptions::FVAR_LINEAR_ALL) + 1 == kNumFVarModes, "six Sdc modes");
}  // namespace

char const* ToString(SchemeMode s) {
    return kSchemeNames[int(s)];
}
char const* ToString(DisplayMode d) {
    return kDisplayNames[int(d)];
}
char const* ToString(EvaluatorKind e) {
    return e == EvaluatorKind::Cpu ? "Osd::CpuEvaluator" : "Osd::GLComputeEvaluator";
}

bool ParseScheme(std::string const& s, SchemeMode* out) {
    for (int i = 0; i < 3; ++i)
        if (s == kSchemeNames[i]) {
            *out = SchemeMode(i);
            return true;
        }
    return false;
}

bool ParseDisplay(std::string const& s, DisplayMode* out) {
    for (int i = 0; i < kNumDisplayModes; ++i)
        if (s == kDisplayNames[i]) {
            *out = DisplayMode(i);
            return true;
        }
    return false;
}

char const* ToString(LimitColor c) {
    return kLimitColorNames[int(c)];
}

bool ParseLimitColor(std::string const& s, LimitColor* out) {
    for (int i = 0; i < 3; ++i)
        if (s == kLimitColorNames[i]) {
            *out = LimitColor(i);
            return true;
        }
    return false;
}

bool ParseLimitDraw(std::string const& s, LimitDraw* out) {
    if (s == "glsl" || s == "cpu") {
        *out = s == "glsl" ? LimitDraw::Glsl : LimitDraw::Cpu;
        return true;
    }
    return false;
}

char const* FVarInterpolationName(int mode) {
    return mode >= 0 && mode < kNumFVarModes ? far_polar::ToString(FVarMode(mode)) : "?";
}

bool ParseFVarInterpolation(std::string const& s, int* out) {
    FVarMode mode;
    if (!far_polar::Parse(s, &mode))
        return false;
    *out = int(mode);
    return true;
}

int LimitTessellationRate(int level) {
    // 2^level segments, as many as uniform refinement to that level has edges
    // along a control face's side, but at least 4 (level 0..2 would be too coarse).
    return std::max(4, 1 << level);
}

}  // namespace viewer
}  // namespace far_polar
