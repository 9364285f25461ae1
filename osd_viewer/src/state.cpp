//
// far_polar osd_viewer -- names of the state's enums.
//
#include "state.h"

namespace far_polar {
namespace viewer {

namespace {
constexpr char const* kSchemeNames[] = {"c2ps", "catmark", "split"};
constexpr char const* kDisplayNames[] = {"cage", "wire", "shaded", "gauss", "mean", "lines"};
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
    for (int i = 0; i < 6; ++i)
        if (s == kDisplayNames[i]) {
            *out = DisplayMode(i);
            return true;
        }
    return false;
}

}  // namespace viewer
}  // namespace far_polar
