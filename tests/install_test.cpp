//
// far_polar tests -- the CMake package: `cmake --install` this build into a
// temporary prefix, then configure, build and run tests/install_project (a
// tiny project using find_package(far_polar) and far_polar::far_polar).
//
#include "far_polar/objIO.h"
#include "far_polar/polarRefiner.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace far_polar {
namespace {

std::string Quote(std::string const& s) {
    return "'" + s + "'";
}

// Runs \p cmd with its output in \p log; returns the exit status.
int Shell(std::string const& cmd, std::string const& log) {
    int rc = std::system((cmd + " >" + Quote(log) + " 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string ReadText(std::string const& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(InstallPackage, FindPackageBuildsAndRunsAnOutOfTreeProject) {
    std::string const cmake = FAR_POLAR_CMAKE_COMMAND;
    std::string const root =
        ::testing::TempDir() + "/far_polar_install_" + std::to_string(getpid());
    std::string const prefix = root + "/prefix", build = root + "/build", log = root + "/log.txt";
    ASSERT_EQ(0, std::system(("rm -rf " + Quote(root) + " && mkdir -p " + Quote(root)).c_str()));

    ASSERT_EQ(0, Shell(cmake + " --install " + Quote(FAR_POLAR_BINARY_DIR) + " --prefix " +
                           Quote(prefix) + " --component far_polar",
                       log))
        << ReadText(log);
    for (char const* f : {"include/far_polar/stencilIO.h", "include/far_polar/polarRefiner.h",
                          "include/far_polar/internal/polarLevel.h",
                          "lib/cmake/far_polar/far_polarConfig.cmake",
                          "lib/cmake/far_polar/far_polarConfigVersion.cmake",
                          "lib/cmake/far_polar/FindOpenSubdiv.cmake", "bin/polar_refine"})
        EXPECT_EQ(0, access((prefix + "/" + f).c_str(), F_OK)) << f;

    // The package declares the C++ standard its headers need (install_project
    // asks for C++11 and compiles them as C++14 through it).
    std::string const targets = ReadText(prefix + "/lib/cmake/far_polar/far_polarTargets.cmake");
    EXPECT_NE(targets.find("INTERFACE_COMPILE_FEATURES \"cxx_std_14\""), std::string::npos);
    bool const withOpenMesh = FAR_POLAR_WITH_OPENMESH;
    EXPECT_EQ(withOpenMesh, access((prefix + "/include/far_polar/openmesh.h").c_str(), F_OK) == 0);
    EXPECT_EQ(withOpenMesh, targets.find("far_polar::openmesh") != std::string::npos);

    std::string const flags = FAR_POLAR_SANITIZE_FLAGS;
    std::string const sanitize = flags.empty() ? std::string()
                                               : " -DCMAKE_CXX_FLAGS=" + Quote(flags) +
                                                     " -DCMAKE_EXE_LINKER_FLAGS=" + Quote(flags);
    // Configure against the prefix alone (the build tree is not on any path).
    ASSERT_EQ(0, Shell(cmake + " -S " +
                           Quote(std::string(FAR_POLAR_SOURCE_DIR) + "/tests/install_project") +
                           " -B " + Quote(build) + " -DCMAKE_BUILD_TYPE=Release" +
                           " -DCMAKE_CXX_COMPILER=" + Quote(FAR_POLAR_CXX_COMPILER) +
                           " -DCMAKE_PREFIX_PATH=" + Quote(prefix) +
                           " -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON" + sanitize,
                       log))
        << ReadText(log);
    ASSERT_EQ(0, Shell(cmake + " --build " + Quote(build) + " -j2", log)) << ReadText(log);

    // The app's refinement agrees with this process's.
    std::string const shape = test::ShapePath("catmark_bishop.obj");
    ASSERT_EQ(0, Shell(Quote(build + "/app") + " " + Quote(shape) + " 2", log)) << ReadText(log);
    ControlMesh mesh = ReadObj(shape);
    PolarRefiner r(mesh);
    r.RefineUniform(2);
    int vertices = 0, faces = 0, poles = 0;
    double maxdiff = 1.0;
    std::string out = ReadText(log);
    ASSERT_EQ(4, std::sscanf(out.c_str(), "vertices %d faces %d poles %d maxdiff %lf", &vertices,
                             &faces, &poles, &maxdiff))
        << out;
    EXPECT_EQ(vertices, r.GetLevelData(2).numVertices);
    EXPECT_EQ(faces, r.GetLevelData(2).GetNumFaces());
    EXPECT_EQ(poles, r.GetNumPoles());
    EXPECT_LT(maxdiff, 1e-12);

    // far_polar::openmesh from the prefix: PolarSubdividerT on an OpenMesh mesh.
    if (withOpenMesh) {
        ASSERT_EQ(0, Shell(Quote(build + "/app_openmesh") + " " + Quote(shape) + " 2", log))
            << ReadText(log);
        std::vector<int> sizes, faceVertices;
        GetVisibleFaces(r.GetLevelData(2), sizes, faceVertices);
        out = ReadText(log);
        ASSERT_EQ(3, std::sscanf(out.c_str(), "vertices %d faces %d poles %d", &vertices, &faces,
                                 &poles))
            << out;
        EXPECT_EQ(vertices, r.GetLevelData(2).numVertices);
        EXPECT_EQ(faces, (int)sizes.size());
        EXPECT_EQ(poles, r.GetNumPoles());
    }

    // The installed tool runs from the prefix.
    EXPECT_EQ(0, Shell(Quote(prefix + "/bin/polar_refine") + " --help", log)) << ReadText(log);
    EXPECT_NE(ReadText(log).find("--stencils"), std::string::npos);

    std::system(("rm -rf " + Quote(root)).c_str());
}

}  // namespace
}  // namespace far_polar
