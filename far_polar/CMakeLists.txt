# The far_polar library and the polar_refine tool.

file(GLOB FAR_POLAR_PUBLIC_HEADERS CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/include/far_polar/*.h")
file(GLOB FAR_POLAR_PRIVATE_HEADERS CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/src/*.h")
file(GLOB FAR_POLAR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")

add_library(far_polar ${FAR_POLAR_SOURCES} ${FAR_POLAR_PUBLIC_HEADERS} ${FAR_POLAR_PRIVATE_HEADERS})
add_library(far_polar::far_polar ALIAS far_polar)
target_include_directories(far_polar PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(far_polar
    PUBLIC OpenSubdiv::osdCPU
    PRIVATE $<BUILD_INTERFACE:far_polar_warnings>)
# The public headers need C++14 (std::conditional_t); the library itself is
# built as C++17 (CMAKE_CXX_STANDARD). Consumers of the installed package get
# the requirement from far_polarTargets.cmake.
target_compile_features(far_polar PUBLIC cxx_std_14)
# The library needs OpenSubdiv only. With FAR_POLAR_BUILD_OPENMESH,
# ReadMeshFile() (src/meshFile.cpp) also reads OFF/PLY/STL/OM through
# OpenMesh::IO, with far_polar/openmesh/include's conversions (private: no
# OpenMesh header in far_polar/include).
if(FAR_POLAR_BUILD_OPENMESH)
    target_link_libraries(far_polar PRIVATE OpenMeshCore)
    # Only meshFile.cpp sees OpenMesh. GCC 12's -Wmaybe-uninitialized inside
    # OpenMesh's property containers (Property.hh pushes default-constructed
    # VectorT) is OpenMesh's.
    set_source_files_properties(src/meshFile.cpp PROPERTIES
        COMPILE_DEFINITIONS FAR_POLAR_HAVE_OPENMESH=1
        INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/openmesh/include"
        COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()
set_target_properties(far_polar PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    PUBLIC_HEADER "${FAR_POLAR_PUBLIC_HEADERS}")

add_executable(polar_refine tools/polar_refine.cpp)
target_link_libraries(polar_refine PRIVATE far_polar far_polar_warnings)

if(EXISTS "${PROJECT_SOURCE_DIR}/cmake/install.cmake")
    include("${PROJECT_SOURCE_DIR}/cmake/install.cmake")
endif()

# PUBLIC_HEADER flattens paths: the internal/ headers that public ones include
# keep their folder.
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/include/far_polar/internal"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/far_polar" COMPONENT far_polar
        FILES_MATCHING PATTERN "*.h")
