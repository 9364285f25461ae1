# The Python module far_polar (pybind11), built into build/python/:
#   PYTHONPATH=build/python /usr/bin/python3 -c "import far_polar"
# and installed by `cmake --install` (component far_polar) into
# ${FAR_POLAR_INSTALL_PYTHONDIR} (default lib/python3/dist-packages, Debian's
# site directory for /usr/bin/python3 under the prefix).
#
if(NOT FAR_POLAR_BUILD_PYTHON)
    return()
endif()
# An extension module built with -fsanitize cannot be loaded by an
# unsanitized interpreter (the ASan runtime must come first): the sanitizer
# build (scripts/sanitize.sh) leaves the module and its tests out.
if(FAR_POLAR_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    message(STATUS "far_polar: Python module and its tests off in a sanitizer build")
    return()
endif()

# The interpreter is Debian's /usr/bin/python3 (3.11, the one Debian's blender
# embeds), not whatever python3 comes first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
find_package(Python3 3.11 EXACT REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no LTO (GCC's lto-wrapper warns on this build) and no stripping.
pybind11_add_module(far_polar_python NO_EXTRAS far_polar_module.cpp)
target_link_libraries(far_polar_python PRIVATE far_polar far_polar_warnings)
set_target_properties(far_polar_python PROPERTIES
    OUTPUT_NAME far_polar
    LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python")

include(GNUInstallDirs)
set(FAR_POLAR_INSTALL_PYTHONDIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
    CACHE STRING "Where the far_polar Python module is installed, relative to the prefix")
install(TARGETS far_polar_python
    LIBRARY DESTINATION "${FAR_POLAR_INSTALL_PYTHONDIR}" COMPONENT far_polar)

if(FAR_POLAR_BUILD_TESTS)
    include("${PROJECT_SOURCE_DIR}/tests/python/tests.cmake")
endif()
