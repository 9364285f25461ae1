# polar_bench: Google Benchmark of far_polar against Far's Catmull-Clark and
# OpenMesh's CatmullClarkT (see BENCHMARKS.md). Not part of the test suite,
# except for one smoke run that checks every case kind builds and runs once.
if(NOT FAR_POLAR_BUILD_BENCH)
    return()
endif()
find_package(benchmark REQUIRED)

add_executable(polar_bench polar_bench.cpp patch_bench.cpp benchMeshes.cpp benchMeshes.h)
target_link_libraries(polar_bench PRIVATE far_polar OpenMeshCore OpenMeshTools
                      benchmark::benchmark far_polar_warnings)
# OpenMesh's headers are not ours: keep their warnings out of our build.
foreach(_om OpenMeshCore OpenMeshTools)
    get_target_property(_om_inc ${_om} INTERFACE_INCLUDE_DIRECTORIES)
    if(_om_inc)
        target_include_directories(polar_bench SYSTEM PRIVATE ${_om_inc})
    endif()
endforeach()
# GCC 12's false -Wmaybe-uninitialized inside OpenMesh's property containers
# (OpenMesh/Core/Utils/Property.hh), as for far_polar/src/objIO.cpp.
set_source_files_properties(polar_bench.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
# Osd::OmpEvaluator lives in libosdCPU (built with OpenMP); linking OpenMP
# ourselves only lets the EvaluateOmp cases report omp_get_max_threads().
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
    target_link_libraries(polar_bench PRIVATE OpenMP::OpenMP_CXX)
    target_compile_definitions(polar_bench PRIVATE FAR_POLAR_BENCH_OPENMP=1)
endif()
target_compile_definitions(polar_bench PRIVATE
    FAR_POLAR_SHAPES_DIR="${PROJECT_SOURCE_DIR}/../shared/data/opensubdiv-shapes")

# farTopology_bench: the cost per vertex of building the refined levels as the
# polar valence grows (full Far topology against face-list rebuilds, and Far).
add_executable(farTopology_bench farTopology_bench.cpp benchMeshes.cpp benchMeshes.h)
target_link_libraries(farTopology_bench PRIVATE far_polar benchmark::benchmark far_polar_warnings)
target_include_directories(farTopology_bench PRIVATE "${PROJECT_SOURCE_DIR}/far_polar/src")

if(FAR_POLAR_BUILD_TESTS)
    # One iteration of every case kind on a tiny matrix (level 1, small globes).
    add_test(NAME polar_bench_smoke
             COMMAND polar_bench --smoke --benchmark_min_time=0)
    set_tests_properties(polar_bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
    add_test(NAME farTopology_bench_smoke
             COMMAND farTopology_bench --smoke --benchmark_min_time=0)
    set_tests_properties(farTopology_bench_smoke PROPERTIES TIMEOUT 120 LABELS bench)
endif()

# surface_bench: PolarSurfaceFactory + Surface against Bfr on the same meshes.
add_executable(surface_bench surface_bench.cpp benchMeshes.cpp benchMeshes.h)
target_link_libraries(surface_bench PRIVATE far_polar benchmark::benchmark far_polar_warnings)
target_compile_definitions(surface_bench PRIVATE
    FAR_POLAR_SHAPES_DIR="${PROJECT_SOURCE_DIR}/tests/data/opensubdiv-shapes")
if(FAR_POLAR_BUILD_TESTS)
    add_test(NAME surface_bench_smoke COMMAND surface_bench --smoke --benchmark_min_time=0)
    set_tests_properties(surface_bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endif()

# primvar_bench: far_polar's PrimvarRefiner and StencilTableFactory (Far's
# interfaces) against Far's own, same meshes, same run.
add_executable(primvar_bench primvar_bench.cpp)
target_link_libraries(primvar_bench PRIVATE far_polar benchmark::benchmark far_polar_warnings)
target_compile_definitions(primvar_bench PRIVATE FAR_POLAR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# fvar_bench: texture coordinates on the limit (face-varying EvalPatches and
# face-varying surfaces) against Far's and Bfr's, same meshes, same run.
add_executable(fvar_bench fvar_bench.cpp benchMeshes.cpp benchMeshes.h)
target_link_libraries(fvar_bench PRIVATE far_polar benchmark::benchmark far_polar_warnings)
if(FAR_POLAR_BUILD_TESTS)
    add_test(NAME fvar_bench_smoke COMMAND fvar_bench --smoke --benchmark_min_time=0)
    set_tests_properties(fvar_bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endif()
