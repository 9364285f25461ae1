//
// far_polar osd_viewer -- the viewer's state as plain data (no GL, no Osd).
//
// ui.* edits it, the scene and renderer read it. Changes that need a rebuild
// are recorded in the dirty flags and handled in one place (Scene::Update()).
//
#ifndef FAR_POLAR_VIEWER_STATE_H
#define FAR_POLAR_VIEWER_STATE_H

#include <array>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

/// Which refinement rules are shown.
enum class SchemeMode { C2PS, Catmark, Split };

/// What is drawn on the surface (Texture: a checker through face-varying channel 0).
enum class DisplayMode { Cage, Wire, Shaded, Gauss, Mean, Lines, Limit, Texture };
constexpr int kNumDisplayModes = 8;

/// \brief The face-varying interpolation of channel 0 when none is asked for
/// (--fvar-interpolation): the file's `t facevaryinginterpolateboundary` tag,
/// or else FVAR_LINEAR_NONE (so the texture display shows C2PS on the UVs
/// where they are continuous at a pole).
constexpr int kFVarFromFile = -1;
constexpr int kNumFVarModes = 6;  ///< Sdc::Options::FVarLinearInterpolation 0..5

/// How the limit display draws the patches: GLSL tessellation shaders (where
/// the context has them) or the CPU tessellation.
enum class LimitDraw { Glsl, Cpu };

/// How the limit display (the patch table's surface) is coloured.
enum class LimitColor { Gauss, Mean, Shaded };

/// Which Osd evaluator refines the positions that are drawn.
enum class EvaluatorKind { Cpu, GLCompute };

constexpr int kMinLevel = 0;
constexpr int kMaxLevel = 6;

/// \brief An orbit camera around a target point (angles in degrees).
struct Camera {
    float yaw = 30.0f;      ///< rotation about the up (y) axis
    float pitch = 40.0f;    ///< elevation above the xz plane
    float distance = 3.0f;  ///< eye to target
    std::array<float, 3> target{0.0f, 0.0f, 0.0f};
    float fovY = 35.0f;  ///< vertical field of view
    int upAxis = 1;      ///< the mesh axis shown upwards: 1 = y, 2 = z
};

/// \brief Everything the user can change, plus what must be rebuilt.
struct ViewerState {
    std::vector<std::string> meshPaths;  ///< the mesh list (command line, or data/*.obj)
    int meshIndex = 0;                   ///< the mesh shown
    int level = 3;                       ///< uniform refinement level, kMinLevel..kMaxLevel
    SchemeMode scheme = SchemeMode::Split;
    DisplayMode display = DisplayMode::Shaded;
    EvaluatorKind evaluator = EvaluatorKind::Cpu;
    LimitColor limitColor = LimitColor::Gauss;  ///< colouring of DisplayMode::Limit
    LimitDraw limitDraw = LimitDraw::Glsl;      ///< how DisplayMode::Limit is drawn
    /// DisplayMode::Texture on the limit surface (the patch table's CPU
    /// tessellation, UVs from its face-varying patches) instead of the refined mesh.
    bool textureOnLimit = false;
    /// Sdc::Options::FVarLinearInterpolation of face-varying channel 0 (0..5),
    /// or kFVarFromFile: the file's tag, FVAR_LINEAR_NONE without one.
    int fvarInterpolation = kFVarFromFile;
    Camera camera;
    int focusPole = -1;  ///< frame this polar configuration (-1: the whole mesh)
    /// The C2PS surfaces prepare the poles first (PolarRefinerOptions::preparePoles:
    /// level 0 is the prepared cage, the control points stay the original ones);
    /// the Catmull-Clark surfaces stay on the original cage.
    bool preparePoles = false;
    bool animate = false;  ///< move the control points every frame (glViewer's "animate vertices")
    bool showHud = true;
    bool showHelp = false;
    bool showCageOverlay = false;  ///< the control cage over any display mode
    int frame = 0;                 ///< frames drawn (animation time is frame / 60 s)
    /// A window: a mesh whose patch table is refused switches the limit
    /// display to gauss (with a note) instead of ending the viewer.
    bool interactive = false;

    // Requests and dirty flags, consumed by Scene::Update() / the app loop.
    bool meshDirty = true;       ///< load meshPaths[meshIndex]
    bool levelDirty = true;      ///< rebuild refiners and tables
    bool frameRequested = true;  ///< fit the camera to the mesh
    bool screenshotRequested = false;
    bool quit = false;
};

char const* ToString(SchemeMode s);
char const* ToString(DisplayMode d);
char const* ToString(EvaluatorKind e);
char const* ToString(LimitColor c);

/// \brief The limit display's tessellation rate (segments per ptex face edge) at \p level.
int LimitTessellationRate(int level);

/// \brief Whether the surfaces shown are limit (patch table) surfaces: the
/// limit display, and the texture display with ViewerState::textureOnLimit.
inline bool ShowsLimitSurfaces(ViewerState const& s) {
    return s.display == DisplayMode::Limit ||
           (s.display == DisplayMode::Texture && s.textureOnLimit);
}

/// \brief Parses "c2ps", "catmark", "split" (false when unknown).
bool ParseScheme(std::string const& s, SchemeMode* out);
/// \brief Parses "cage", "wire", "shaded", "gauss", "mean", "lines", "limit" (false when unknown).
bool ParseDisplay(std::string const& s, DisplayMode* out);
/// \brief Parses "gauss", "mean", "shaded" (false when unknown).
bool ParseLimitColor(std::string const& s, LimitColor* out);
/// \brief Parses "glsl", "cpu" (false when unknown).
bool ParseLimitDraw(std::string const& s, LimitDraw* out);

/// \brief The flag name of Sdc::Options::FVarLinearInterpolation \p mode (0..5):
/// none, corners-only, corners-plus1, corners-plus2, boundaries, all (polar_refine's names).
char const* FVarInterpolationName(int mode);
/// \brief Parses one of FVarInterpolationName()'s names into 0..5 (false when unknown).
bool ParseFVarInterpolation(std::string const& s, int* out);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_STATE_H
