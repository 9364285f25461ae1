#!/usr/bin/env bash
# The README's test command: installs missing packages, builds everything into
# build/, runs the whole GoogleTest/ctest suite, then the sanitizer build
# (ASan + UBSan, build-asan/) and a short bounded fuzz run.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)

scripts/setup-deps.sh

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFAR_POLAR_REQUIRE_ALL=ON
cmake --build build -j"$jobs"

set +e
ctest --test-dir build --output-on-failure -j"$jobs" 2>&1 | tee build/ctest.log
status=${PIPESTATUS[0]}
set -e
total=$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\2/p' build/ctest.log | tail -1)
failed=$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\1/p' build/ctest.log | tail -1)
total=${total:-0}
failed=${failed:-0}
if [ "$status" -ne 0 ] || [ "$total" -eq 0 ]; then
    echo "test.sh: ctest failed ($failed of $total tests failed)"
    echo "tests: $((total - failed)) passed, $failed failed"
    exit 1
fi

extra_passed=0
for step in sanitize fuzz; do
    if [ -x "scripts/$step.sh" ]; then
        echo "== scripts/$step.sh"
        "scripts/$step.sh"
        extra_passed=$((extra_passed + 1))
    fi
done

echo "test.sh: done in $(( $(date +%s) - start )) s"
echo "tests: $((total + extra_passed)) passed, 0 failed"
