#!/usr/bin/env bash
# Short, bounded libFuzzer runs, with ASan + UBSan, from the repository root:
#   scripts/fuzz.sh     # FUZZ_SECONDS (default 45, at most 60) shared by three targets:
#     polar_fuzz    (OBJ parse -> detect -> refine two levels -> tables)   20/45 of it
#     stencil_fuzz  (stencil-file reader -> evaluation)                    15/45
#     cli_fuzz      (polar_refine's command line, in process)              10/45
# Builds into build-fuzz/ with clang. Seeds: fuzz/corpus (committed findings
# and minimized inputs of polar_fuzz), data/, tests/data/opensubdiv-shapes,
# tests/data/bad, tests/data/nonmanifold; fuzz/corpus-stencil and
# fuzz/corpus-cli for the other two targets. Exits non-zero on any finding;
# the crashing input is copied into the target's corpus directory (commit it
# with the fix: it then replays in every run and in robustness_test's
# FuzzCorpus tests).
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
cmake --build "$build" -j"$jobs" --target polar_fuzz stencil_fuzz cli_fuzz

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0

# run_target NAME SECONDS CORPUS_DIR SEED_DIRS... : one bounded run.
run_target() {
    local name=$1 secs=$2 keep=$3
    shift 3
    local work="$build/fuzz-corpus-$name" artifacts="$build/fuzz-artifacts-$name"
    mkdir -p "$work" "$artifacts"
    rm -f "$artifacts"/*
    local seeds=()
    for d in "$@"; do
        [ -d "$d" ] && seeds+=("$d")
    done
    local log="$build/fuzz-$name.log" extra=()
    [ "$name" = polar_fuzz ] && extra=(-dict=fuzz/obj.dict -max_len=32768)
    [ "$name" = stencil_fuzz ] && extra=(-max_len=65536)
    [ "$name" = cli_fuzz ] && extra=(-dict=fuzz/cli.dict -max_len=4096)
    set +e
    "$build/bin/$name" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
        "${extra[@]}" -print_final_stats=1 \
        -artifact_prefix="$artifacts/" "$work" "${seeds[@]}" >"$log" 2>&1
    local status=$?
    set -e
    local execs last cov ft units
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
    cov=$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
    ft=$(echo "$last" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
    units=$(echo "$last" | sed -n 's/.*corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p')
    echo "fuzz.sh: $name ${secs}s, executions: ${execs:-?}, coverage: ${cov:-?} edges, features: ${ft:-?}, corpus: ${units:-?}"
    local found
    found=$(ls "$artifacts" 2>/dev/null | wc -l)
    if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
        echo "fuzz.sh: $name FINDING (libFuzzer exit $status); log: $log"
        grep -E 'ERROR|SUMMARY|finding|runtime error|Test unit written' "$log" | head -20 || true
        mkdir -p "$keep"
        for a in "$artifacts"/*; do
            [ -f "$a" ] || continue
            cp "$a" "$keep/$(basename "$a")"
            echo "fuzz.sh: added $keep/$(basename "$a") (reproduce: $build/bin/$name $a)"
        done
        failed=1
    fi
}

s_obj=$((seconds * 20 / 45)); s_fps=$((seconds * 15 / 45)); s_cli=$((seconds - s_obj - s_fps))
[ "$s_obj" -ge 1 ] || s_obj=1
[ "$s_fps" -ge 1 ] || s_fps=1
[ "$s_cli" -ge 1 ] || s_cli=1
run_target polar_fuzz "$s_obj" fuzz/corpus \
    fuzz/corpus data tests/data/opensubdiv-shapes tests/data/bad tests/data/nonmanifold
run_target stencil_fuzz "$s_fps" fuzz/corpus-stencil fuzz/corpus-stencil
run_target cli_fuzz "$s_cli" fuzz/corpus-cli fuzz/corpus-cli

if [ "$failed" -ne 0 ]; then
    exit 1
fi
echo "fuzz.sh: no findings"
