#!/usr/bin/env bash
# Build (scripts/build.sh), then run the test suite with ctest.
# Extra arguments go to ctest, e.g.  scripts/test.sh -R qwtsmoke
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/build.sh

export QT_QPA_PLATFORM=offscreen
rc=0
ctest --test-dir build --output-on-failure "$@" || rc=$?
exit "$rc"
