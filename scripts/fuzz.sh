#!/usr/bin/env bash
# Fuzzes the parsers for a bounded time: configures build-fuzz/ with clang 14
# (STICKSLIP_FUZZ=ON: libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer), builds the
# fuzz targets of tests/fuzz and runs each for its share of the time, starting from the seed
# corpus in tests/fuzz/corpus/<target>/ (new inputs go to build-fuzz/corpus/, the repository's
# corpus is not changed).
#
#   scripts/fuzz.sh [SECONDS]     total time for all targets (default 60, or $STICKSLIP_FUZZ_SECONDS)
#
# A crash stops the run with status 1 and names the input (build-fuzz/crashes/<target>/...):
# copy it to tests/fuzz/regressions/<target>/, where every build's ctest replays it, then fix it.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

total=${1:-${STICKSLIP_FUZZ_SECONDS:-60}}
[[ $total =~ ^[0-9]+$ && $total -ge 4 ]] || { echo "fuzz.sh: SECONDS must be a whole number >= 4, got '$total'" >&2; exit 2; }

CXX_FUZZ=$(command -v clang++-14 || command -v clang++ || true)
[[ -n $CXX_FUZZ ]] || { echo "fuzz.sh: clang++ (14) not found; scripts/install-deps.sh installs it" >&2; exit 1; }

deps_out="$(bash scripts/install-deps.sh)"
QWT_PREFIX="$(printf '%s\n' "$deps_out" | sed -n 's/^QWT_PREFIX=//p' | tail -n 1)"

BUILD_DIR="$ROOT/build-fuzz"
echo "fuzz.sh: configuring $BUILD_DIR ($(basename "$CXX_FUZZ"), libFuzzer + ASan + UBSan)" >&2
# -O1 with line tables only: stack traces name file and line, at a fraction of -g's compile time
# (the ui library the explorer's parser links is large).
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX_FUZZ" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DSTICKSLIP_FUZZ=ON -DSTICKSLIP_BENCHMARKS=OFF -DQWT_ROOT="$QWT_PREFIX" >/dev/null
echo "fuzz.sh: building the fuzz targets" >&2
cmake --build "$BUILD_DIR" -j"$(nproc)" --target stickslip_fuzzers >&2

mapfile -t targets < <(cd "$BUILD_DIR/bin" && ls fuzz_* 2>/dev/null | sort)
[[ ${#targets[@]} -gt 0 ]] || { echo "fuzz.sh: no fuzz targets were built" >&2; exit 1; }
each=$((total / ${#targets[@]}))
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export QT_QPA_PLATFORM=offscreen

status=0
for exe in "${targets[@]}"; do
    name=${exe#fuzz_}
    seeds="$ROOT/tests/fuzz/corpus/$name"
    work="$BUILD_DIR/corpus/$name"
    crashes="$BUILD_DIR/crashes/$name"
    mkdir -p "$work" "$crashes"
    log="$BUILD_DIR/fuzz-$name.log"
    echo "fuzz.sh: $exe for $each s (seeds: tests/fuzz/corpus/$name, log: ${log#$ROOT/})" >&2
    if "$BUILD_DIR/bin/$exe" -max_total_time="$each" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
            -print_final_stats=1 -artifact_prefix="$crashes/" "$work" "$seeds" >"$log" 2>&1; then
        stats=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
        cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -n1)
        echo "fuzz.sh: $exe: ${stats:-?} runs, ${cov:-cov: ?}, no crash" >&2
    else
        status=1
        echo "fuzz.sh: $exe FAILED; the end of its log:" >&2
        tail -n 40 "$log" >&2
        for f in "$crashes"/*; do
            [[ -f $f ]] && echo "fuzz.sh: input: ${f#$ROOT/} (copy it to tests/fuzz/regressions/$name/)" >&2
        done
    fi
done
[[ $status -eq 0 ]] && echo "fuzz.sh: ${#targets[@]} targets, $total s, no crash" >&2
exit "$status"
