#!/usr/bin/env bash
# Builds and tests far_polar as on a machine with only libosd-dev, cmake, a
# compiler and GoogleTest: every optional package is hidden from CMake
# (CMAKE_DISABLE_FIND_PACKAGE_*), so the optional components come out OFF;
# the library, polar_refine and the core tests are built in build-alone/ and
# run. ctest's Components.LibraryAloneConfigures checks the configuration
# alone; this script is the full proof (minutes: it compiles the library).
#
#   scripts/check-library-alone.sh                 the default core tests
#   scripts/check-library-alone.sh objIO_test ...  these test binaries
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD:-build-alone}"
jobs="${JOBS:-2}"
tests=("$@")
[ ${#tests[@]} -gt 0 ] || tests=(objIO_test polarRefiner_test polarRefineTool_test farParity_test
                                  polarStencilTableFactory_test install_test)
hidden=()
for p in OpenMesh glfw3 PNG benchmark Python3 pybind11; do
    hidden+=("-DCMAKE_DISABLE_FIND_PACKAGE_$p=ON")
done
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${hidden[@]}" ${CMAKE_ARGS:-} | grep "far_polar"
cmake --build "$build" -j"$jobs" --target far_polar polar_refine "${tests[@]}"
if ldd "$build/bin/polar_refine" | grep -Ei "openmesh|glfw|png|python"; then
    echo "check-library-alone: polar_refine links an optional library" >&2
    exit 1
fi
"$build/bin/polar_refine" data/globe.obj --level 2 --report >/dev/null
for t in "${tests[@]}"; do
    echo "== $t"
    "$build/tests/$t" --gtest_brief=1
done
echo "check-library-alone: far_polar, polar_refine and ${#tests[@]} test binaries built and passed"
