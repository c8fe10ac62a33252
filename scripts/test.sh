#!/usr/bin/env bash
# Build (scripts/build.sh), then run the test suite with ctest. With CI=true the build treats
# warnings in the project's code as errors (-DSTICKSLIP_WERROR=ON).
# Extra arguments go to ctest, e.g.  scripts/test.sh -R qwtsmoke
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# In CI (CI=true, as .ci/run and CI services set it) warnings in the project's code are errors.
build_args=()
if [[ ${CI:-} == true ]]; then
    build_args+=(-DSTICKSLIP_WERROR=ON)
fi
bash scripts/build.sh "${build_args[@]}"

export QT_QPA_PLATFORM=offscreen
rc=0
ctest --test-dir build --output-on-failure "$@" || rc=$?
exit "$rc"
