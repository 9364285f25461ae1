# The Doxygen reference of the public headers (docs/Doxyfile), built into the
# build tree (BUILD/docs/html). `cmake --build BUILD --target docs` builds it;
# the ctest test doxygen_public_headers fails on any Doxygen warning.
find_program(FAR_POLAR_DOXYGEN doxygen)
if(NOT FAR_POLAR_DOXYGEN)
    message(STATUS "far_polar: doxygen not found, no docs target and no doxygen_public_headers test")
    return()
endif()

set(_doxy_cmd "${CMAKE_COMMAND}"
    -DDOXYGEN=${FAR_POLAR_DOXYGEN}
    -DDOXYFILE=${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/runDoxygen.cmake)
add_custom_target(docs COMMAND ${_doxy_cmd} VERBATIM
                  COMMENT "Doxygen over far_polar/include/far_polar/ into ${CMAKE_CURRENT_BINARY_DIR}/html")
if(FAR_POLAR_BUILD_TESTS)
    add_test(NAME doxygen_public_headers COMMAND ${_doxy_cmd})
endif()
