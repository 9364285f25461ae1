# ctest Components.LibraryAloneConfigures: configures this source tree in
# BINARY_DIR with every optional package hidden (as on a machine with only
# libosd-dev, cmake, a compiler and GoogleTest) and checks that the optional
# components come out OFF, each with its status line, while the library,
# polar_refine and the core tests stay in. Configure only (a few seconds);
# scripts/check-library-alone.sh also builds and runs them.
#   cmake -DCMAKE_COMMAND=... -DSOURCE_DIR=... -DBINARY_DIR=... -DGENERATOR=... -P libraryAlone.cmake
foreach(_v CMAKE_COMMAND SOURCE_DIR BINARY_DIR GENERATOR)
    if(NOT DEFINED ${_v})
        message(FATAL_ERROR "libraryAlone.cmake: -D${_v}=... missing")
    endif()
endforeach()
file(REMOVE_RECURSE "${BINARY_DIR}")
set(_hidden OpenMesh glfw3 PNG benchmark Python3 pybind11)
set(_args -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release)
foreach(_p IN LISTS _hidden)
    list(APPEND _args -DCMAKE_DISABLE_FIND_PACKAGE_${_p}=ON)
endforeach()
execute_process(COMMAND "${CMAKE_COMMAND}" ${_args} RESULT_VARIABLE _rc
                OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "configuring the library alone failed (${_rc}):\n${_out}${_err}")
endif()
set(_problems "")
foreach(_line
        "far_polar components: OPENMESH=OFF TESTS=ON VIEWER=OFF BENCH=OFF PYTHON=OFF BLENDER_TESTS=OFF"
        "FAR_POLAR_BUILD_OPENMESH OFF: OpenMesh not found"
        "FAR_POLAR_BUILD_VIEWER OFF: not found: GLFW"
        "FAR_POLAR_BUILD_BENCH OFF: not found: Google Benchmark (libbenchmark-dev), OpenMesh"
        "FAR_POLAR_BUILD_PYTHON OFF: not found: Python"
        "FAR_POLAR_BUILD_BLENDER_TESTS OFF: missing: the Python module")
    string(FIND "${_out}" "${_line}" _at)
    if(_at LESS 0)
        string(APPEND _problems "  no status line '${_line}'\n")
    endif()
endforeach()
# Targets in the generated build system (CMakeFiles/<target>.dir, any generator).
foreach(_t far_polar/CMakeFiles/far_polar.dir far_polar/CMakeFiles/polar_refine.dir
           tests/CMakeFiles/objIO_test.dir tests/CMakeFiles/polarRefiner_test.dir
           tests/CMakeFiles/farParity_test.dir tests/CMakeFiles/install_test.dir)
    if(NOT IS_DIRECTORY "${BINARY_DIR}/${_t}")
        string(APPEND _problems "  missing target ${_t}\n")
    endif()
endforeach()
foreach(_t bench/CMakeFiles/polar_bench.dir osd_viewer/CMakeFiles/osd_viewer.dir
           python/CMakeFiles/far_polar_python.dir tests/CMakeFiles/openmesh_test.dir
           far_polar/openmesh)
    if(EXISTS "${BINARY_DIR}/${_t}")
        string(APPEND _problems "  unexpected ${_t}\n")
    endif()
endforeach()
if(_problems)
    message(FATAL_ERROR "library-alone configuration:\n${_problems}\n${_out}${_err}")
endif()
file(REMOVE_RECURSE "${BINARY_DIR}")
message(STATUS "library alone: configured with ${_hidden} hidden; optional components OFF")
