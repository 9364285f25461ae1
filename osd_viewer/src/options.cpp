//
// far_polar osd_viewer -- command-line flags.
//
#include "options.h"
#include "hud.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace far_polar {
namespace viewer {

namespace {

int parseInt(std::string const& flag, std::string const& value, int lo, int hi) {
    char* end = nullptr;
    long v = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || v < lo || v > hi)
        throw UsageError(flag + " expects an integer in " + std::to_string(lo) + ".." +
                         std::to_string(hi) + ", got '" + value + "'");
    return int(v);
}

float parseFloat(std::string const& flag, std::string const& value) {
    char* end = nullptr;
    float v = std::strtof(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
        throw UsageError(flag + " expects a number, got '" + value + "'");
    return v;
}

}  // namespace

std::string HelpText() {
    std::string s =
        "usage: osd_viewer [flags] [IN.obj ...]\n"
        "  C2PS (Myles & Peters 2009) beside Catmull-Clark, refined by far_polar's stencil\n"
        "  tables evaluated through Osd. Without IN.obj, cycles through data/*.obj.\n"
        "\n"
        "flags:\n"
        "  --offscreen OUT.png        render through OSMesa (no display) and write a PNG\n"
        "  --screenshot OUT.png       window: write the last frame on exit (with --frames N)\n"
        "  --width W --height H       framebuffer size (default 1280 x 720)\n"
        "  --level L                  refinement level 0..6 (default 3)\n"
        "  --scheme c2ps|catmark|split  (default split: both, one shared camera)\n"
        "  --display cage|wire|shaded|gauss|mean|lines|limit|texture  (default shaded;\n"
        "                             limit: the patch table's limit surface; texture: a\n"
        "                             checker through the UVs, face-varying channel 0)\n"
        "  --fvar-interpolation none|corners-only|corners-plus1|corners-plus2|boundaries|all\n"
        "                             Sdc face-varying interpolation of the UVs (default: the\n"
        "                             file's t facevaryinginterpolateboundary, else none)\n"
        "  --texture-surface refined|limit  --display texture on the refined mesh (default) or\n"
        "                             on the limit surface (the patch table's CPU tessellation,\n"
        "                             UVs from its face-varying patches)\n"
        "  --limit-color gauss|mean|shaded  colouring of --display limit (default gauss)\n"
        "  --limit-draw glsl|cpu      --display limit drawn by GLSL tessellation shaders (Osd's\n"
        "                             patch basis, float; default where the context has them)\n"
        "                             or from the CPU tessellation (polar derivatives in double)\n"
        "  --frames N                 stop after N frames (offscreen: the last one is written)\n"
        "  --animate                  animate the control points (re-evaluated every frame)\n"
        "  --yaw DEG --pitch DEG      camera angles about the mesh centre (default 30, 40)\n"
        "  --up y|z                   the mesh axis shown upwards (default y)\n"
        "  --pole K                   frame polar configuration K (0-based) instead of the mesh\n"
        "  --zoom F                   camera distance times F after framing (default 1)\n"
        "  --supersample S            render S times larger and filter (default 2 offscreen)\n"
        "  --evaluator cpu|glcompute  Osd evaluator for the drawn positions (window only)\n"
        "  --prepare-poles            C2PS side: prepare the poles first (n-gon caps poked,\n"
        "                             quad poles split, new links; PolarRefinerOptions::\n"
        "                             preparePoles); Catmull-Clark stays on the original cage\n"
        "  --cage                     draw the control cage over any display\n"
        "  --no-hud                   hide the HUD text (labels and colour bar stay)\n"
        "  --help                     this text\n"
        "\n"
        "keys:\n";
    for (auto const& k : KeyHelp())
        s += "  " + k + "\n";
    s += "\nBad input (unreadable or malformed OBJ, bad flag values) exits with status 2.\n";
    return s;
}

namespace {

/// Reads one value of the flag being parsed (argv[i + 1]).
struct FlagValue {
    int argc;
    char** argv;
    int& i;
    std::string const& flag;
    std::string operator()() const {
        if (i + 1 >= argc)
            throw UsageError(flag + " needs a value");
        return argv[++i];
    }
};

/// Output flags (files, sizes, frames); false when \p a is none of them.
bool parseOutputFlag(std::string const& a, FlagValue const& value, AppOptions& o) {
    if (a == "--offscreen") {
        o.offscreen = value();
        if (o.offscreen.empty())
            throw UsageError("--offscreen needs a file name");
    } else if (a == "--screenshot") {
        o.screenshot = value();
        if (o.screenshot.empty())
            throw UsageError("--screenshot needs a file name");
    } else if (a == "--width") {
        o.width = parseInt(a, value(), 16, 8192);
    } else if (a == "--height") {
        o.height = parseInt(a, value(), 16, 8192);
    } else if (a == "--frames") {
        o.frames = parseInt(a, value(), 1, 1000000);
    } else if (a == "--supersample") {
        o.supersample = parseInt(a, value(), 1, 4);
    } else {
        return false;
    }
    return true;
}

/// What is shown: level, scheme, display and its colouring; false when \p a
/// is none of them.
bool parseDisplayFlag(std::string const& a, FlagValue const& value, ViewerState& s) {
    if (a == "--level") {
        s.level = parseInt(a, value(), kMinLevel, kMaxLevel);
    } else if (a == "--scheme") {
        std::string v = value();
        if (!ParseScheme(v, &s.scheme))
            throw UsageError("--scheme expects c2ps, catmark or split, got '" + v + "'");
    } else if (a == "--display") {
        std::string v = value();
        if (!ParseDisplay(v, &s.display))
            throw UsageError(
                "--display expects cage, wire, shaded, gauss, mean, lines, limit or texture, "
                "got '" +
                v + "'");
    } else if (a == "--fvar-interpolation") {
        std::string v = value();
        if (!ParseFVarInterpolation(v, &s.fvarInterpolation))
            throw UsageError(
                "--fvar-interpolation expects none, corners-only, corners-plus1, "
                "corners-plus2, boundaries or all, got '" +
                v + "'");
    } else if (a == "--limit-color") {
        std::string v = value();
        if (!ParseLimitColor(v, &s.limitColor))
            throw UsageError("--limit-color expects gauss, mean or shaded, got '" + v + "'");
    } else if (a == "--texture-surface") {
        std::string v = value();
        if (v != "refined" && v != "limit")
            throw UsageError("--texture-surface expects refined or limit, got '" + v + "'");
        s.textureOnLimit = v == "limit";
    } else if (a == "--limit-draw") {
        std::string v = value();
        if (!ParseLimitDraw(v, &s.limitDraw))
            throw UsageError("--limit-draw expects cpu or glsl, got '" + v + "'");
    } else if (a == "--evaluator") {
        std::string v = value();
        if (v == "cpu")
            s.evaluator = EvaluatorKind::Cpu;
        else if (v == "glcompute")
            s.evaluator = EvaluatorKind::GLCompute;
        else
            throw UsageError("--evaluator expects cpu or glcompute, got '" + v + "'");
    } else if (a == "--prepare-poles") {
        s.preparePoles = true;
    } else if (a == "--cage") {
        s.showCageOverlay = true;
    } else if (a == "--no-hud") {
        s.showHud = false;
    } else if (a == "--animate") {
        s.animate = true;
    } else {
        return false;
    }
    return true;
}

/// The camera: yaw, pitch, up axis, pole to frame, zoom; false when \p a is
/// none of them.
bool parseCameraFlag(std::string const& a, FlagValue const& value, ViewerState& s, float& zoom) {
    if (a == "--yaw") {
        s.camera.yaw = parseFloat(a, value());
    } else if (a == "--pitch") {
        s.camera.pitch = std::clamp(parseFloat(a, value()), -89.0f, 89.0f);
    } else if (a == "--up") {
        std::string v = value();
        if (v != "y" && v != "z")
            throw UsageError("--up expects y or z, got '" + v + "'");
        s.camera.upAxis = v == "z" ? 2 : 1;
    } else if (a == "--pole") {
        s.focusPole = parseInt(a, value(), 0, 1000000);
    } else if (a == "--zoom") {
        zoom = parseFloat(a, value());
        if (!(zoom > 0))
            throw UsageError("--zoom expects a positive number");
    } else {
        return false;
    }
    return true;
}

/// The meshes (every *.obj of \p dataDir when none is given) and the checks
/// that need all flags.
void finishOptions(AppOptions& o, std::string const& dataDir) {
    ViewerState& s = o.state;
    if (s.meshPaths.empty()) {
        std::error_code ec;
        for (auto const& e : std::filesystem::directory_iterator(dataDir, ec))
            if (e.path().extension() == ".obj")
                s.meshPaths.push_back(e.path().string());
        std::sort(s.meshPaths.begin(), s.meshPaths.end());
        if (s.meshPaths.empty())
            throw UsageError("no IN.obj given and no *.obj in " + dataDir);
    }
    if (!o.offscreen.empty() && s.meshPaths.size() != 1)
        throw UsageError("--offscreen renders exactly one IN.obj");
    if (o.supersample == 0)
        o.supersample = o.offscreen.empty() ? 1 : 2;
}

}  // namespace

AppOptions ParseOptions(int argc, char** argv, std::string const& dataDir) {
    AppOptions o;
    ViewerState& s = o.state;
    float zoom = 1.0f;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        FlagValue value{argc, argv, i, a};
        if (a == "--help" || a == "-h")
            o.help = true;
        else if (parseOutputFlag(a, value, o) || parseDisplayFlag(a, value, s) ||
                 parseCameraFlag(a, value, s, zoom))
            continue;
        else if (!a.empty() && a[0] == '-')
            throw UsageError("unknown flag '" + a + "' (see --help)");
        else
            s.meshPaths.push_back(a);
    }
    o.zoom = zoom;
    if (o.help)
        return o;
    finishOptions(o, dataDir);
    return o;
}

}  // namespace viewer
}  // namespace far_polar
