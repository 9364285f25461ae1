# install_test installs this build tree and builds tests/install_project against it.
add_dependencies(install_test far_polar polar_refine)
target_compile_definitions(install_test PRIVATE
    FAR_POLAR_CMAKE_COMMAND="${CMAKE_COMMAND}"
    FAR_POLAR_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    # A sanitized far_polar needs the sanitizer runtime in the consumer's link too.
    FAR_POLAR_SANITIZE_FLAGS="$<$<BOOL:${FAR_POLAR_SANITIZE}>:-fsanitize=${FAR_POLAR_SANITIZE}>")
