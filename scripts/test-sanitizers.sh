#!/usr/bin/env bash
# The core and the command line under AddressSanitizer + UndefinedBehaviorSanitizer: configures
# build-asan/ (STICKSLIP_SANITIZE=ON, no GUI, no benchmarks), builds it and runs its test suites
# (core and cli) with ctest. The first memory error or undefined behaviour fails the test.
# Randomized tests run at STICKSLIP_TEST_SCALE (default here 0.2) of their size.
# Extra arguments go to ctest, e.g.  scripts/test-sanitizers.sh -R tst_simulation
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/install-deps.sh >/dev/null

BUILD_DIR="$ROOT/build-asan"
echo "test-sanitizers.sh: configuring $BUILD_DIR (ASan + UBSan, core and command line)" >&2
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSTICKSLIP_SANITIZE=ON -DSTICKSLIP_GUI=OFF -DSTICKSLIP_BENCHMARKS=OFF
echo "test-sanitizers.sh: building with $(nproc) jobs" >&2
cmake --build "$BUILD_DIR" -j"$(nproc)"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export STICKSLIP_TEST_SCALE="${STICKSLIP_TEST_SCALE:-0.2}"
export QT_QPA_PLATFORM=offscreen
rc=0
ctest --test-dir "$BUILD_DIR" --output-on-failure "$@" || rc=$?
exit "$rc"
