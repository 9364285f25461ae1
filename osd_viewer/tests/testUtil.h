//
// osd_viewer tests: running the executable and reading its PNGs.
//
#ifndef FAR_POLAR_VIEWER_TEST_UTIL_H
#define FAR_POLAR_VIEWER_TEST_UTIL_H

#include <far_polar/controlMesh.h>
#include <far_polar/objIO.h>

#include <sys/wait.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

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

/// \brief A UV sphere as Blender's primitive makes it (no UVs): \p n
/// segments, \p rings - 1 latitude rings of n vertices between two poles of
/// valence n (fans of triangles), radius 1, the poles on z.
inline ControlMesh UvSphere(int n, int rings) {
    ControlMesh m;
    m.name = "uvsphere" + std::to_string(n) + "x" + std::to_string(rings);
    int const R = rings - 1, south = 1 + R * n;
    auto vid = [n](int i, int j) { return 1 + (i - 1) * n + ((j % n) + n) % n; };  // i = 1..R
    m.numVertices = 2 + R * n;
    m.positions = {0.0, 0.0, 1.0};
    for (int i = 1; i <= R; ++i)
        for (int j = 0; j < n; ++j) {
            double phi = M_PI * i / rings, t = 2.0 * M_PI * j / n;
            m.positions.insert(m.positions.end(), {std::sin(phi) * std::cos(t),
                                                   std::sin(phi) * std::sin(t), std::cos(phi)});
        }
    m.positions.insert(m.positions.end(), {0.0, 0.0, -1.0});
    for (int j = 0; j < n; ++j) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {0, vid(1, j), vid(1, j + 1)});
    }
    for (int i = 1; i < R; ++i)
        for (int j = 0; j < n; ++j) {
            m.faceSizes.push_back(4);
            m.faceVertices.insert(m.faceVertices.end(),
                                  {vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)});
        }
    for (int j = 0; j < n; ++j) {
        m.faceSizes.push_back(3);
        m.faceVertices.insert(m.faceVertices.end(), {south, vid(R, j + 1), vid(R, j)});
    }
    return m;
}

/// \brief UvSphere(\p n, \p rings) written to \p path (OBJ).
inline void WriteUvSphere(std::string const& path, int n, int rings) {
    ControlMesh m = UvSphere(n, rings);
    WriteObj(path, m.positions, m.faceSizes, m.faceVertices);
}

}  // namespace test
}  // namespace viewer
}  // namespace far_polar

#endif
