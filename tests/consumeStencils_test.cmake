# The test runs polar_refine and consume_stencils from ${PROJECT_BINARY_DIR}/bin
# (examples/ is configured after tests/, so test the option, not the target).
add_dependencies(consumeStencils_test polar_refine)
if(FAR_POLAR_BUILD_EXAMPLES AND EXISTS "${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt")
    add_dependencies(consumeStencils_test consume_stencils)
endif()
