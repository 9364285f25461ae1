#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer,
# from the repository root:
#   scripts/sanitize.sh
# Builds the core, the tools, the examples and the tests (viewer and benchmarks
# off) into build-asan/ with -fsanitize=address,undefined
# -fno-sanitize-recover=all (see below), runs ctest there,
# and fails on any failing test or any sanitizer report, including reports
# from child processes (polar_refine run by the tests): every report is
# logged under build-asan/sanitizer-logs/.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${ASAN_BUILD_DIR:-build-asan}
jobs=${JOBS:-2}
cxx=${CXX:-c++}

probe() {
    echo 'int main() { return 0; }' |
        "$cxx" -x c++ -fsanitize=address,undefined - -o /tmp/far_polar_asan_probe.$$ >/dev/null 2>&1
}
if ! probe; then
    echo "sanitize.sh: installing the sanitizer runtimes (libasan8, libubsan1)"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq libasan8 libubsan1 >/dev/null
    probe || { echo "sanitize.sh: $cxx cannot link -fsanitize=address,undefined"; exit 1; }
fi
rm -f /tmp/far_polar_asan_probe.$$

# The sanitizer flags go in through CXXFLAGS/LDFLAGS rather than
# FAR_POLAR_SANITIZE=address,undefined: the same flags, but also seen by the
# out-of-tree project that install_test configures (it inherits the
# environment), and no comma inside tests/install_test.cmake's $<BOOL:...>
# generator expression, which CMake refuses ("$<BOOL> expression requires
# exactly one parameter").
san="-fsanitize=address,undefined"
export CXXFLAGS="$san -fno-sanitize-recover=all -fno-omit-frame-pointer"
export CFLAGS="$CXXFLAGS"
export LDFLAGS="$san"
# -O1 -g1: line tables for the reports, at a fraction of -O2 -g's build time.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DFAR_POLAR_SANITIZE= \
    -DCMAKE_CXX_FLAGS="$CXXFLAGS" -DCMAKE_C_FLAGS="$CFLAGS" \
    -DCMAKE_EXE_LINKER_FLAGS="$LDFLAGS" -DCMAKE_SHARED_LINKER_FLAGS="$LDFLAGS" \
    -DFAR_POLAR_BUILD_TESTS=ON -DFAR_POLAR_BUILD_VIEWER=OFF -DFAR_POLAR_BUILD_BENCH=OFF \
    -DFAR_POLAR_BUILD_FUZZ=OFF >/dev/null
cmake --build "$build" -j"$jobs"

logs="$build/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:log_path=$PWD/$logs/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$PWD/$logs/ubsan"
export LSAN_OPTIONS="log_path=$PWD/$logs/lsan"

set +e
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 >"$build/ctest.log" 2>&1
status=$?
set -e
tail -n 30 "$build/ctest.log"

reports=$(find "$logs" -type f | wc -l)
if [ "$reports" -ne 0 ]; then
    echo "sanitize.sh: $reports sanitizer report(s):"
    for f in "$logs"/*; do
        echo "== $f"
        head -n 40 "$f"
    done
    exit 1
fi
if [ "$status" -ne 0 ]; then
    echo "sanitize.sh: ctest failed under ASan + UBSan (see $build/ctest.log)"
    exit 1
fi
echo "sanitize.sh: all tests pass under ASan + UBSan, no sanitizer reports"
