# GoogleTest suite: every tests/<module>_test.cpp is one executable, its tests
# discovered by ctest. A tests/<module>_test.cmake beside it, if present, is
# included after the target exists (extra dependencies, properties). Tests of
# an optional component are left out with it (FAR_POLAR_TESTS_OF_<component>).
find_package(GTest REQUIRED)
include(GoogleTest)

set(FAR_POLAR_TESTS_OF_FAR_POLAR_BUILD_OPENMESH openmesh_test)

file(GLOB FAR_POLAR_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(_src ${FAR_POLAR_TEST_SOURCES})
    get_filename_component(_name ${_src} NAME_WE)
    set(_skip FALSE)
    foreach(_component FAR_POLAR_BUILD_OPENMESH)
        if(NOT ${_component} AND _name IN_LIST FAR_POLAR_TESTS_OF_${_component})
            set(_skip TRUE)
        endif()
    endforeach()
    if(_skip)
        continue()
    endif()
    add_executable(${_name} ${_src})
    target_link_libraries(${_name} PRIVATE far_polar GTest::gtest_main far_polar_warnings)
    target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${_name} PRIVATE
        FAR_POLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        FAR_POLAR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cmake")
        include("${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cmake")
    endif()
    gtest_discover_tests(${_name} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                         DISCOVERY_TIMEOUT 60)
endforeach()

# The library alone (no optional package found) still configures, with the
# core tests (tests/libraryAlone.cmake; configure only).
add_test(NAME Components.LibraryAloneConfigures
    COMMAND ${CMAKE_COMMAND} -DCMAKE_COMMAND=${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/library_alone
        -DGENERATOR=${CMAKE_GENERATOR}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/libraryAlone.cmake)
set_tests_properties(Components.LibraryAloneConfigures PROPERTIES TIMEOUT 120)
