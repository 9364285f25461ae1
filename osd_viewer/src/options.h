//
// far_polar osd_viewer -- command-line flags.
//
#ifndef FAR_POLAR_VIEWER_OPTIONS_H
#define FAR_POLAR_VIEWER_OPTIONS_H

#include "state.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

/// \brief Thrown for a bad flag or value (main prints it and exits 2).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct AppOptions {
    std::string offscreen;   ///< PNG to write; empty: open a window
    std::string screenshot;  ///< window: PNG of the last frame, written on exit
    int width = 1280, height = 720;
    int frames = 0;  ///< stop after this many frames (0: window runs until closed; offscreen 1)
    int supersample =
        0;  ///< render this many times larger and filter down (0: 2 offscreen, 1 window)
    float zoom = 1.0f;  ///< camera distance factor after framing
    bool help = false;
    ViewerState state;  ///< initial state (mesh list, level, scheme, display, camera)
};

/// \brief Parses argv; with no OBJ given, lists \p dataDir's *.obj files (sorted).
/// \note Throws UsageError for an unknown flag, a bad value, a level outside 0..6,
///       or no mesh at all.
AppOptions ParseOptions(int argc, char** argv, std::string const& dataDir);

/// \brief The --help text: usage, flags and keys.
std::string HelpText();

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_OPTIONS_H
