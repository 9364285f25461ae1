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
# The library needs OpenSubdiv only (the OBJ reader no longer assembles
# through OpenMesh, which stays the benchmark's peer in bench/).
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
