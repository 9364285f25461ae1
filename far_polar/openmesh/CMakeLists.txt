# far_polar::openmesh (built when OpenMesh is found, FAR_POLAR_BUILD_OPENMESH):
# the header far_polar/openmesh.h, ControlMesh <-> OpenMesh conversions and
# PolarSubdividerT, templates over the mesh type (as OpenMesh's own
# subdividers are). Linking it brings far_polar and OpenMeshCore.
add_library(far_polar_openmesh INTERFACE)
add_library(far_polar::openmesh ALIAS far_polar_openmesh)
set_target_properties(far_polar_openmesh PROPERTIES EXPORT_NAME openmesh)
target_include_directories(far_polar_openmesh INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(far_polar_openmesh INTERFACE far_polar OpenMeshCore)
# GCC 12's -Wmaybe-uninitialized inside OpenMesh's property containers
# (Property.hh pushes default-constructed VectorT), for our own targets.
target_compile_options(far_polar_openmesh INTERFACE
    $<BUILD_INTERFACE:$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>>)

# Installed with the library (component far_polar): the header beside
# far_polar's, the target in far_polarTargets.cmake as far_polar::openmesh
# (far_polarConfig.cmake finds OpenMesh when the package was built with it).
include(GNUInstallDirs)
install(TARGETS far_polar_openmesh EXPORT far_polarTargets COMPONENT far_polar)
install(FILES include/far_polar/openmesh.h
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/far_polar" COMPONENT far_polar)
