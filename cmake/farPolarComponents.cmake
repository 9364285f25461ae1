# The optional parts of far_polar and how they are switched on.
#
# Each component is a cache variable FAR_POLAR_BUILD_<NAME> with the value
# AUTO (default), ON or OFF:
#   AUTO  ON when the component's dependencies are found, else OFF with one
#         status line naming what is missing;
#   ON    required: configuring fails, naming what is missing;
#   OFF   left out (its dependencies are not even looked for).
# FAR_POLAR_REQUIRE_ALL=ON makes every AUTO component required (the README's
# scripts/main.sh and scripts/test.sh, which build and test everything).
# After far_polar_component(), FAR_POLAR_BUILD_<NAME> is a normal variable,
# ON or OFF, that shadows the cache entry for the rest of the configuration.
#
# The library, polar_refine, the examples and tutorials need OpenSubdiv only;
# the core tests GoogleTest.

option(FAR_POLAR_REQUIRE_ALL "Treat every AUTO component as ON (fail when a dependency is missing)" OFF)

# far_polar_component_wanted(<var> <name> <doc>): declares the cache entry of
# component <name> and sets <var> to FALSE when the user switched it OFF, so
# that its dependencies are not looked for.
function(far_polar_component_wanted var name doc)
    set(${name} AUTO CACHE STRING "${doc} (AUTO: ON when its dependencies are found; ON; OFF)")
    set_property(CACHE ${name} PROPERTY STRINGS AUTO ON OFF)
    string(TOUPPER "$CACHE{${name}}" _value)
    if(_value STREQUAL "AUTO" OR $CACHE{${name}})
        set(${var} TRUE PARENT_SCOPE)
    else()
        set(${var} FALSE PARENT_SCOPE)
    endif()
endfunction()

# far_polar_component(<name> <found> <missing>): resolves component <name>
# from its cache value and <found> (a boolean); <missing> says what is not
# there when <found> is false.
function(far_polar_component name found missing)
    string(TOUPPER "$CACHE{${name}}" _value)
    if(_value STREQUAL "AUTO" AND NOT FAR_POLAR_REQUIRE_ALL)
        if(found)
            set(_on ON)
        else()
            set(_on OFF)
            message(STATUS "far_polar: ${name} OFF: ${missing}")
        endif()
    elseif(_value STREQUAL "AUTO" OR $CACHE{${name}})
        if(NOT found)
            message(FATAL_ERROR "far_polar: ${name} is required (ON or FAR_POLAR_REQUIRE_ALL) "
                                "but ${missing}")
        endif()
        set(_on ON)
    else()
        set(_on OFF)
        message(STATUS "far_polar: ${name} OFF (switched off)")
    endif()
    set(${name} ${_on} PARENT_SCOPE)
    set_property(GLOBAL APPEND PROPERTY FAR_POLAR_COMPONENTS "${name}=${_on}")
endfunction()

# --- detection ---------------------------------------------------------------

# OpenMesh (Debian's libopenmesh-dev ships OpenMeshConfig.cmake: targets
# OpenMeshCore, OpenMeshTools): far_polar::openmesh, the OFF/PLY/STL/OM
# readers of ReadMeshFile(), and the benchmark's peer.
far_polar_component_wanted(_want FAR_POLAR_BUILD_OPENMESH
    "Build far_polar::openmesh and read OFF/PLY/STL/OM files (OpenMesh)")
set(_found FALSE)
if(_want)
    find_package(OpenMesh CONFIG QUIET)
    if(TARGET OpenMeshCore)
        set(_found TRUE)
    endif()
endif()
far_polar_component(FAR_POLAR_BUILD_OPENMESH ${_found} "OpenMesh not found (libopenmesh-dev)")

# GoogleTest: the test suite.
far_polar_component_wanted(_want FAR_POLAR_BUILD_TESTS "Build the GoogleTest suite")
set(_found FALSE)
if(_want)
    find_package(GTest QUIET)
    if(TARGET GTest::gtest_main)
        set(_found TRUE)
    endif()
endif()
far_polar_component(FAR_POLAR_BUILD_TESTS ${_found} "GoogleTest not found (libgtest-dev)")

# osd_viewer: GLFW, libpng, OSMesa's and GL's headers, libosdGPU.
far_polar_component_wanted(_want FAR_POLAR_BUILD_VIEWER "Build osd_viewer (GLFW + OSMesa)")
set(_missing "")
if(_want)
    find_package(glfw3 3.3 QUIET)
    find_package(PNG QUIET)
    find_path(FAR_POLAR_OSMESA_INCLUDE_DIR GL/osmesa.h)
    find_path(FAR_POLAR_GLCOREARB_INCLUDE_DIR GL/glcorearb.h)
    if(NOT TARGET glfw)
        list(APPEND _missing "GLFW 3.3 (libglfw3-dev)")
    endif()
    if(NOT PNG_FOUND)
        list(APPEND _missing "libpng (libpng-dev)")
    endif()
    if(NOT FAR_POLAR_OSMESA_INCLUDE_DIR)
        list(APPEND _missing "GL/osmesa.h (libosmesa6-dev)")
    endif()
    if(NOT FAR_POLAR_GLCOREARB_INCLUDE_DIR)
        list(APPEND _missing "GL/glcorearb.h (libgl-dev)")
    endif()
    if(NOT TARGET OpenSubdiv::osdGPU)
        list(APPEND _missing "libosdGPU (libosd-dev)")
    endif()
endif()
string(REPLACE ";" ", " _missing "${_missing}")
set(_found FALSE)
if(_want AND NOT _missing)
    set(_found TRUE)
endif()
far_polar_component(FAR_POLAR_BUILD_VIEWER ${_found} "not found: ${_missing}")

# polar_bench: Google Benchmark, and OpenMesh (its CatmullClarkT is a peer).
far_polar_component_wanted(_want FAR_POLAR_BUILD_BENCH "Build polar_bench (Google Benchmark)")
set(_missing "")
if(_want)
    find_package(benchmark QUIET)
    if(NOT TARGET benchmark::benchmark)
        list(APPEND _missing "Google Benchmark (libbenchmark-dev)")
    endif()
    if(NOT TARGET OpenMeshCore)
        list(APPEND _missing "OpenMesh (libopenmesh-dev)")
    endif()
endif()
string(REPLACE ";" ", " _missing "${_missing}")
set(_found FALSE)
if(_want AND NOT _missing)
    set(_found TRUE)
endif()
far_polar_component(FAR_POLAR_BUILD_BENCH ${_found} "not found: ${_missing}")

# The Python module: Debian's /usr/bin/python3 (3.11, the one Debian's
# blender embeds) with its headers, and pybind11.
far_polar_component_wanted(_want FAR_POLAR_BUILD_PYTHON
    "Build the Python module far_polar (pybind11) and its tests")
set(_missing "")
if(_want)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
    find_package(Python3 3.11 EXACT QUIET COMPONENTS Interpreter Development)
    if(NOT Python3_Development_FOUND)
        list(APPEND _missing "Python 3.11 with its headers (python3-dev)")
    else()
        find_package(pybind11 CONFIG QUIET)
        if(NOT pybind11_FOUND)
            list(APPEND _missing "pybind11 (pybind11-dev)")
        endif()
    endif()
endif()
string(REPLACE ";" ", " _missing "${_missing}")
set(_found FALSE)
if(_want AND NOT _missing)
    set(_found TRUE)
endif()
far_polar_component(FAR_POLAR_BUILD_PYTHON ${_found} "not found: ${_missing}")

# The headless Blender add-on test: the Python module, the test suite, blender.
far_polar_component_wanted(_want FAR_POLAR_BUILD_BLENDER_TESTS
    "Register the headless Blender add-on test (blender.addon)")
set(_missing "")
if(_want)
    find_program(FAR_POLAR_BLENDER blender)
    if(NOT FAR_POLAR_BUILD_PYTHON)
        list(APPEND _missing "the Python module (FAR_POLAR_BUILD_PYTHON is OFF)")
    endif()
    if(NOT FAR_POLAR_BUILD_TESTS)
        list(APPEND _missing "the test suite (FAR_POLAR_BUILD_TESTS is OFF)")
    endif()
    if(NOT FAR_POLAR_BLENDER)
        list(APPEND _missing "a blender executable (Debian's blender, scripts/deps-python.txt)")
    endif()
endif()
string(REPLACE ";" ", " _missing "${_missing}")
set(_found FALSE)
if(_want AND NOT _missing)
    set(_found TRUE)
endif()
far_polar_component(FAR_POLAR_BUILD_BLENDER_TESTS ${_found} "missing: ${_missing}")

unset(_want)
unset(_found)
unset(_missing)

# One status line with every component's value.
function(far_polar_report_components)
    get_property(_list GLOBAL PROPERTY FAR_POLAR_COMPONENTS)
    string(REPLACE ";" " " _list "${_list}")
    string(REPLACE "FAR_POLAR_BUILD_" "" _list "${_list}")
    message(STATUS "far_polar components: ${_list}")
endfunction()
