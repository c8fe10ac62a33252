#!/usr/bin/env bash
# The benchmark report, one command: builds the benchmarks in build/ (scripts/build.sh), runs
# every one of them (bench_core; bench_analyses: atlas, sweep, one-core map, cycle; the
# whole-process `stickslip simulate`; bench_redraw under xvfb-run at 1920x1080; bench_polyline,
# bench_analysis_views, bench_animation offscreen)
# and writes the Markdown tables (figure, target, median, met or not) into docs/performance.md
# between its bench-report markers (scripts/bench_report.py says how each figure is measured).
#
#   scripts/bench-report.sh            5 repetitions (core), 3 (analyses), 31 process runs,
#                                      5 redraw runs: about ten minutes on 2 cores;
#                                      into docs/performance.md
#   scripts/bench-report.sh --quick    fewer repetitions, into a temporary file (docs/performance.md
#                                      untouched): what .ci/run does, so that the report cannot rot
#   --output FILE                      write there instead (a file with the markers gets its
#                                      block rewritten, any other is overwritten)
#   --no-build                         use build/bin as it is
#
# Run it on an idle machine: the figures are of this machine and its load at the time (the
# report says the load average when it started).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

quick=0 build=1 output=""
while [[ $# -gt 0 ]]; do
    case $1 in
        --quick) quick=1 ;;
        --no-build) build=0 ;;
        --output) [[ $# -ge 2 ]] || { echo "bench-report.sh: --output needs a FILE" >&2; exit 2; }
                  output=$2; shift ;;
        *) echo "bench-report.sh: unknown argument '$1' (expected --quick, --output FILE, --no-build;" \
                "without --output the report goes into docs/performance.md, with --quick to a temporary file)" >&2
           exit 2 ;;
    esac
    shift
done

if [[ $build -eq 1 ]]; then
    bash scripts/build.sh -DSTICKSLIP_BENCHMARKS=ON >&2
fi
for exe in bench_core bench_analyses stickslip; do
    [[ -x build/bin/$exe ]] || { echo "bench-report.sh: build/bin/$exe is missing (is libbenchmark-dev installed?)" >&2; exit 1; }
done

tmp=""
if [[ -z $output ]]; then
    if [[ $quick -eq 1 ]]; then
        tmp=$(mktemp "${TMPDIR:-/tmp}/stickslip-bench.XXXXXX.md")
        output=$tmp
    else
        output=$ROOT/docs/performance.md
        # The page's prose is around the tables: without its markers the whole page would be
        # replaced by them.
        grep -qF '<!-- bench-report:begin' "$output" 2>/dev/null || {
            echo "bench-report.sh: $output has no bench-report markers (use --output FILE)" >&2; exit 1; }
    fi
fi
args=(--bin "$ROOT/build/bin" --output "$output")
[[ $quick -eq 1 ]] && args+=(--quick)
python3 "$ROOT/scripts/bench_report.py" "${args[@]}"
if [[ -n $tmp ]]; then
    cat "$tmp"
    rm -f "$tmp"
fi
