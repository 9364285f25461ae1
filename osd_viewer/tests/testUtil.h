//
// osd_viewer tests: running the executable and reading its PNGs.
//
#ifndef FAR_POLAR_VIEWER_TEST_UTIL_H
#define FAR_POLAR_VIEWER_TEST_UTIL_H

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace far_polar {
namespace viewer {
namespace test {

/// \brief Runs osd_viewer with \p args (shell words), stderr to \p errFile; the exit status.
inline int RunViewer(std::string const& args, std::string const& errFile = "/dev/null") {
    std::string cmd = std::string("'") + OSD_VIEWER_EXE + "' " + args + " 2>'" + errFile + "'";
    int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// \brief A fresh scratch folder for one test.
inline std::string TempDir(std::string const& name) {
    std::string d = std::string(OSD_VIEWER_TEST_TMP) + "/" + name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

inline std::string DataMesh(std::string const& name) {
    return std::string(OSD_VIEWER_DATA_DIR) + "/" + name;
}

}  // namespace test
}  // namespace viewer
}  // namespace far_polar

#endif
