#!/usr/bin/env bash
# Renews the screenshots the AppStream metainfo names (resources/screenshots/*.png) from the
# built explorer: the whole window under xvfb-run at 1600x1000, and two views exported headless.
# Publish them at the address the metainfo gives (resources/io.github.stickslip.Explorer.metainfo.xml).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
exe=build/bin/stickslip-explorer
[[ -x $exe ]] || { echo "screenshots.sh: build the explorer first (scripts/build.sh)" >&2; exit 1; }
out=resources/screenshots
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" --preset table4-b0 --screenshot "$out/phase-plane-and-map.png"
QT_QPA_PLATFORM=offscreen "$exe" --export "$out/iteration-map.png" --view iteration-map --preset table4-b0 --size 1600x1000
xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" --preset fig6-pid --presentation --screenshot "$out/presentation.png"
file "$out"/*.png
