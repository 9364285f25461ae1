# install_test installs this build tree and builds tests/install_project against it.
add_dependencies(install_test far_polar polar_refine)
# A sanitized far_polar needs the sanitizer runtime in the consumer's link too.
# (Computed here: a generator expression would split FAR_POLAR_SANITIZE at its commas.)
set(_install_test_sanitize "")
if(FAR_POLAR_SANITIZE)
    set(_install_test_sanitize "-fsanitize=${FAR_POLAR_SANITIZE}")
endif()
target_compile_definitions(install_test PRIVATE
    FAR_POLAR_CMAKE_COMMAND="${CMAKE_COMMAND}"
    FAR_POLAR_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    FAR_POLAR_SANITIZE_FLAGS="${_install_test_sanitize}"
    FAR_POLAR_WITH_OPENMESH=$<BOOL:${FAR_POLAR_BUILD_OPENMESH}>)
