# tutorials/: one small program per idea, in the manner of OpenSubdiv's
# tutorials (a description block on top). Each is a ctest test that checks its
# own output against an independent computation and exits non-zero when wrong.
if(NOT FAR_POLAR_BUILD_TUTORIALS)
    return()
endif()

set(FAR_POLAR_TUTORIALS
    tutorial_1_1_polar_cap
    tutorial_1_2_osd_evaluate
    tutorial_1_3_export
    tutorial_2_1_evaluate_surfaces
    tutorial_2_2_ptex_limits
    far_tutorial_1_1_polar
    far_tutorial_2_2_polar
    far_tutorial_4_1_polar
    osd_tutorial_0_polar
    bfr_tutorial_1_3_polar
    far_tutorial_5_1_polar)
foreach(_name ${FAR_POLAR_TUTORIALS})
    add_executable(${_name} ${_name}.cpp)
    target_link_libraries(${_name} PRIVATE far_polar far_polar_warnings)
    set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tutorials")
endforeach()

if(FAR_POLAR_BUILD_TESTS)
    add_test(NAME tutorial_1_1_polar_cap COMMAND tutorial_1_1_polar_cap)
    add_test(NAME tutorial_1_2_osd_evaluate
             COMMAND tutorial_1_2_osd_evaluate "${PROJECT_SOURCE_DIR}/data/globe.obj")
    add_test(NAME tutorial_1_3_export
             COMMAND tutorial_1_3_export "${PROJECT_SOURCE_DIR}/data/catmark_bishop.obj"
                     "${CMAKE_CURRENT_BINARY_DIR}/tutorial_1_3.fps")
    add_test(NAME tutorial_2_1_evaluate_surfaces
             COMMAND tutorial_2_1_evaluate_surfaces "${PROJECT_SOURCE_DIR}/data/globe.obj")
    add_test(NAME tutorial_2_1_evaluate_surfaces_bishop
             COMMAND tutorial_2_1_evaluate_surfaces "${PROJECT_SOURCE_DIR}/data/catmark_bishop.obj")
    foreach(_uvMesh dome_uv globe_uv cylinder_uv)
        add_test(NAME bfr_tutorial_1_3_polar_${_uvMesh}
                 COMMAND bfr_tutorial_1_3_polar "${PROJECT_SOURCE_DIR}/data/${_uvMesh}.obj")
    endforeach()
    add_test(NAME tutorial_2_2_ptex_limits
             COMMAND tutorial_2_2_ptex_limits "${PROJECT_SOURCE_DIR}/data/globe.obj")
    # Ports of OpenSubdiv's far_tutorial_1_1, far_tutorial_2_2,
    # far_tutorial_4_1 and osd_tutorial_0 to a mesh with poles; each checks
    # its buffers against double-precision references.
    foreach(_port far_tutorial_1_1_polar far_tutorial_2_2_polar far_tutorial_4_1_polar
                  far_tutorial_5_1_polar osd_tutorial_0_polar)
        add_test(NAME ${_port} COMMAND ${_port})
    endforeach()
    # docs/using-the-library.md's code block is the readme-snippet region
    # of tutorial_1_1_polar_cap.cpp, which the test above compiles and runs.
    find_package(Python3 COMPONENTS Interpreter)
    if(Python3_Interpreter_FOUND)
        add_test(NAME tutorial_readme_snippet
                 COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/checkReadmeSnippet.py"
                         "${PROJECT_SOURCE_DIR}/docs/using-the-library.md"
                         "${CMAKE_CURRENT_SOURCE_DIR}/tutorial_1_1_polar_cap.cpp")
    endif()
endif()
