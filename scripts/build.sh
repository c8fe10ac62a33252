#!/usr/bin/env bash
# Install missing dependencies (scripts/install-deps.sh), then configure and
# build stickslip into build/ (Release). Extra arguments go to the CMake
# configure step, e.g.  scripts/build.sh -DSTICKSLIP_BENCHMARKS=OFF
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

deps_out="$(bash scripts/install-deps.sh)"
QWT_PREFIX="$(printf '%s\n' "$deps_out" | sed -n 's/^QWT_PREFIX=//p' | tail -n 1)"
if [[ -z $QWT_PREFIX ]]; then
    echo "build.sh: install-deps.sh did not report a Qwt prefix" >&2
    exit 1
fi

BUILD_DIR="$ROOT/build"
echo "build.sh: configuring $BUILD_DIR (Release, QWT_ROOT=$QWT_PREFIX)" >&2
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DQWT_ROOT="$QWT_PREFIX" "$@"

echo "build.sh: building with $(nproc) jobs" >&2
cmake --build "$BUILD_DIR" -j"$(nproc)"
