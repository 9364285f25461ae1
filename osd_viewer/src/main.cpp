//
// far_polar osd_viewer -- C2PS beside Catmull-Clark, drawn through Osd.
//
// Windowed (GLFW) or offscreen (--offscreen OUT.png, OSMesa). See --help.
// Exit status: 0 ok, 2 bad input (flags, unreadable or malformed OBJ),
// 1 anything else (no GL context, a shader that fails, a PNG that cannot be written).
//
#include "app.h"
#include "options.h"

#include <far_polar/error.h>

#include <cstdio>
#include <exception>

#ifndef FAR_POLAR_DATA_DIR
#define FAR_POLAR_DATA_DIR "data"
#endif

int main(int argc, char** argv) {
    using namespace far_polar::viewer;
    AppOptions options;
    try {
        options = ParseOptions(argc, argv, FAR_POLAR_DATA_DIR);
    } catch (UsageError const& e) {
        std::fprintf(stderr, "osd_viewer: %s\n", e.what());
        return 2;
    }
    if (options.help) {
        std::fputs(HelpText().c_str(), stdout);
        return 0;
    }
    try {
        if (options.offscreen.empty())
            RunWindow(options);
        else
            RunOffscreen(options);
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "osd_viewer: %s\n", e.what());
        return 2;
    } catch (std::exception const& e) {
        std::fprintf(stderr, "osd_viewer: %s\n", e.what());
        return 1;
    }
    return 0;
}
