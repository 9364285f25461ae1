//
// far_polar osd_viewer -- the frame loop, windowed or offscreen.
//
#ifndef FAR_POLAR_VIEWER_APP_H
#define FAR_POLAR_VIEWER_APP_H

#include "options.h"

namespace far_polar {
namespace viewer {

/// \brief Opens a GLFW window and runs until it closes (or --frames N).
/// \note Throws far_polar::Error (bad mesh) or std::runtime_error (GL).
void RunWindow(AppOptions options);

/// \brief Renders through OSMesa and writes options.offscreen atomically.
/// The mesh is read and refined before any GL work, so bad input writes nothing.
void RunOffscreen(AppOptions options);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_APP_H
