cmake_minimum_required(VERSION 3.25)
project(far_polar VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Bi-3 C2 polar subdivision (Myles & Peters 2009) on OpenSubdiv Far")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FAR_POLAR_BUILD_EXAMPLES "Build examples/ (OpenSubdiv-only consumers)" ON)
option(FAR_POLAR_BUILD_TUTORIALS "Build tutorials/ (small programs, each a ctest test)" ON)
option(FAR_POLAR_BUILD_FUZZ "Build the libFuzzer target (needs clang)" OFF)
set(FAR_POLAR_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

if(FAR_POLAR_SANITIZE)
    add_compile_options(-fsanitize=${FAR_POLAR_SANITIZE} -fno-omit-frame-pointer
                        -fno-sanitize-recover=all)
    add_link_options(-fsanitize=${FAR_POLAR_SANITIZE})
endif()

# Warnings for our own targets only (see far_polar_warnings()).
add_library(far_polar_warnings INTERFACE)
target_compile_options(far_polar_warnings INTERFACE -Wall -Wextra)

# The library needs OpenSubdiv only. Every other dependency belongs to a
# component (FAR_POLAR_BUILD_TESTS, _VIEWER, _BENCH, _PYTHON, _BLENDER_TESTS,
# _OPENMESH: AUTO, ON or OFF; see cmake/farPolarComponents.cmake).
find_package(OpenSubdiv REQUIRED)
include(farPolarComponents)
far_polar_report_components()

add_subdirectory(far_polar)
if(FAR_POLAR_BUILD_OPENMESH)
    add_subdirectory(far_polar/openmesh)
endif()

if(FAR_POLAR_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
foreach(_dir osd_viewer bench examples fuzz docs tutorials python)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt")
        add_subdirectory(${_dir})
    endif()
endforeach()
