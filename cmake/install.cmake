# Installation and the CMake package far_polar (find_package(far_polar)).
#
#   cmake --install BUILD [--prefix PREFIX]
#
# installs the library, the public headers (include/far_polar/*.h; internal/
# from far_polar/CMakeLists.txt; with OpenMesh also openmesh.h and
# far_polar::openmesh, see far_polar/openmesh/CMakeLists.txt), polar_refine,
# far_polarConfig.cmake + far_polarConfigVersion.cmake + far_polarTargets.cmake
# and the FindOpenSubdiv.cmake module the config needs (Debian's
# OpenSubdivConfig.cmake is broken) under lib/cmake/far_polar. Everything is in
# the component "far_polar" (cmake --install BUILD --component far_polar).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FAR_POLAR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/far_polar"
    CACHE STRING "Where far_polarConfig.cmake is installed, relative to the prefix")

# polar_refine finds libfar_polar (when shared) next to itself after install.
set_target_properties(polar_refine PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS far_polar polar_refine
    EXPORT far_polarTargets
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT far_polar
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT far_polar
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT far_polar
    PUBLIC_HEADER DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/far_polar" COMPONENT far_polar
    INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

install(EXPORT far_polarTargets
    NAMESPACE far_polar::
    DESTINATION "${FAR_POLAR_INSTALL_CMAKEDIR}"
    COMPONENT far_polar)

configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/far_polarConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/far_polarConfig.cmake"
    INSTALL_DESTINATION "${FAR_POLAR_INSTALL_CMAKEDIR}")
write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/far_polarConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}"
    COMPATIBILITY SameMajorVersion)
install(FILES
    "${PROJECT_BINARY_DIR}/far_polarConfig.cmake"
    "${PROJECT_BINARY_DIR}/far_polarConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/FindOpenSubdiv.cmake"
    DESTINATION "${FAR_POLAR_INSTALL_CMAKEDIR}"
    COMPONENT far_polar)
