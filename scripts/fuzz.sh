#!/usr/bin/env bash
# Short, bounded libFuzzer run of fuzz/polar_fuzz (OBJ parse -> detect ->
# refine two levels -> tables), with ASan + UBSan, from the repository root:
#   scripts/fuzz.sh              # FUZZ_SECONDS (default 45, at most 60)
# Builds into build-fuzz/ with clang. Seeds: fuzz/corpus (committed findings
# and minimized inputs), data/, tests/data/opensubdiv-shapes, tests/data/bad.
# Exits non-zero on any finding; the crashing input is copied into
# fuzz/corpus/ (commit it with the fix: it then replays in every run and in
# robustness_test's FuzzCorpus test).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${FUZZ_SECONDS:-45}
if [ "$seconds" -gt 60 ]; then seconds=60; fi
build=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${JOBS:-2}

# clang with libFuzzer and the sanitizer runtimes (Debian: clang, libclang-rt-14-dev).
probe() {
    echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' |
        clang++ -x c++ -fsanitize=fuzzer,address,undefined - -o /tmp/far_polar_fuzz_probe.$$ \
            >/dev/null 2>&1
}
if ! command -v clang++ >/dev/null 2>&1 || ! probe; then
    echo "fuzz.sh: installing clang and libclang-rt-14-dev"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq clang libclang-rt-14-dev >/dev/null
    probe || { echo "fuzz.sh: clang cannot build a libFuzzer target"; exit 1; }
fi
rm -f /tmp/far_polar_fuzz_probe.$$

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DFAR_POLAR_BUILD_FUZZ=ON -DFAR_POLAR_SANITIZE=address,undefined \
    -DFAR_POLAR_BUILD_TESTS=OFF -DFAR_POLAR_BUILD_VIEWER=OFF \
    -DFAR_POLAR_BUILD_BENCH=OFF -DFAR_POLAR_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" -j"$jobs" --target polar_fuzz

work="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
mkdir -p "$work" "$artifacts"
rm -f "$artifacts"/*
seeds=()
for d in fuzz/corpus data tests/data/opensubdiv-shapes tests/data/bad; do
    [ -d "$d" ] && seeds+=("$d")
done

log="$build/fuzz.log"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
set +e
"$build/bin/polar_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=32768 -dict=fuzz/obj.dict -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$work" "${seeds[@]}" >"$log" 2>&1
status=$?
set -e

execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
cov=$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
ft=$(echo "$last" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
units=$(echo "$last" | sed -n 's/.*corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p')
echo "fuzz.sh: ${seconds}s, executions: ${execs:-?}, coverage: ${cov:-?} edges, features: ${ft:-?}, corpus: ${units:-?}"

found=$(ls "$artifacts" 2>/dev/null | wc -l)
if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    echo "fuzz.sh: FINDING (libFuzzer exit $status); log: $log"
    grep -E 'ERROR|SUMMARY|finding|runtime error|Test unit written' "$log" | head -20 || true
    for a in "$artifacts"/*; do
        [ -f "$a" ] || continue
        cp "$a" "fuzz/corpus/$(basename "$a")"
        echo "fuzz.sh: added fuzz/corpus/$(basename "$a") (reproduce: $build/bin/polar_fuzz $a)"
    done
    exit 1
fi
echo "fuzz.sh: no findings"
