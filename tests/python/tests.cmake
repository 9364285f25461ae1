# ctest registration of the Python module's pytest suite, the installed-module
# check and the headless Blender add-on test (included by python/CMakeLists.txt).
#   ctest --test-dir build -L python     pytest over tests/python/
#   ctest --test-dir build -L blender    tests/blender/test_addon.py in blender --background
set(_py_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "FAR_POLAR_POLAR_REFINE=$<TARGET_FILE:polar_refine>"
    "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_LIST_DIR}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${_py_env}")

# cmake --install into a temporary prefix, then import the installed module
# (and nothing from the build tree) and refine a globe.
add_test(NAME python.installed_module_imports
    COMMAND ${CMAKE_COMMAND}
        -DCMAKE_COMMAND=${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
        -DPYTHON=${Python3_EXECUTABLE} -DPYDIR=${FAR_POLAR_INSTALL_PYTHONDIR}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -P "${CMAKE_CURRENT_LIST_DIR}/installed_module.cmake")
set_tests_properties(python.installed_module_imports PROPERTIES LABELS python TIMEOUT 120)

# The Blender add-on, headless (FAR_POLAR_BUILD_BLENDER_TESTS: ON when blender
# is found; scripts/test.sh requires it, FAR_POLAR_REQUIRE_ALL).
if(FAR_POLAR_BUILD_BLENDER_TESTS)
    add_test(NAME blender.addon
        COMMAND ${FAR_POLAR_BLENDER} --background --factory-startup --python-exit-code 1
            --python "${PROJECT_SOURCE_DIR}/tests/blender/test_addon.py"
            -- --module-path "${PROJECT_BINARY_DIR}/python"
               --polar-refine "$<TARGET_FILE:polar_refine>"
        WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(blender.addon PROPERTIES LABELS blender TIMEOUT 240
        ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
