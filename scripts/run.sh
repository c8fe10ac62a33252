#!/usr/bin/env bash
# Install what is missing, build, and start the explorer. Arguments go to stickslip-explorer,
# e.g.  scripts/run.sh --preset table4-b2
# Without a display the explorer says so and how to export its views headless.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/build.sh
exec "$ROOT/build/bin/stickslip-explorer" "$@"
