# libFuzzer target polar_fuzz: OBJ parse -> detect -> refine two levels ->
# tables (fuzzTarget.h). Off by default; scripts/fuzz.sh configures it:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
#         -DFAR_POLAR_BUILD_FUZZ=ON -DFAR_POLAR_SANITIZE=address,undefined
if(NOT FAR_POLAR_BUILD_FUZZ)
    return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FAR_POLAR_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

# Coverage instrumentation of the code under test; the sanitizers come from
# FAR_POLAR_SANITIZE (root CMakeLists) or, when it is empty, from here.
target_compile_options(far_polar PRIVATE -fsanitize=fuzzer-no-link)
if(NOT FAR_POLAR_SANITIZE)
    target_compile_options(far_polar PUBLIC -fsanitize=address,undefined
                           -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(far_polar INTERFACE -fsanitize=address,undefined)
endif()

add_executable(polar_fuzz polar_fuzz.cpp)
target_compile_options(polar_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(polar_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(polar_fuzz PRIVATE far_polar far_polar_warnings)

# stencil_fuzz: the stencil-file reader (stencilFuzzTarget.h).
add_executable(stencil_fuzz stencil_fuzz.cpp)
target_compile_options(stencil_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(stencil_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(stencil_fuzz PRIVATE far_polar far_polar_warnings)

# cli_fuzz: polar_refine's command line in process (cliFuzzTarget.h):
# far_polar::RunPolarRefine(), what the tool's main() calls.
add_executable(cli_fuzz cli_fuzz.cpp)
target_compile_options(cli_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(cli_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(cli_fuzz PRIVATE far_polar far_polar_warnings)
