# examples/: programs that use far_polar's output but link OpenSubdiv only.
if(NOT FAR_POLAR_BUILD_EXAMPLES)
    return()
endif()

# consume_stencils: reads a stencil file (docs/stencil-format.md) with its own
# reader and evaluates it with Osd::CpuEvaluator; no far_polar header or library.
add_executable(consume_stencils consume_stencils/main.cpp)
target_link_libraries(consume_stencils PRIVATE OpenSubdiv::osdCPU far_polar_warnings)
