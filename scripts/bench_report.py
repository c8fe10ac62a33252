#!/usr/bin/env python3
"""The benchmark report: runs every benchmark of the project and writes one Markdown table per
group (figure, target, median, met or not). Called by scripts/bench-report.sh, which builds the
benchmarks first; see there for the options. Standard library only.

Each row is a figure of docs/performance.md, measured the way that page says:
Google Benchmark medians over --benchmark_repetitions (CPU time unless the row says wall), the
whole process timed over repeated runs, the explorer's QtTest benchmarks under xvfb-run at
1920x1080, median over repeated runs of their own medians.
"""
import argparse
import datetime
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

BEGIN = "<!-- bench-report:begin (scripts/bench-report.sh rewrites this block) -->"
END = "<!-- bench-report:end -->"


def log(message):
    print("bench-report: " + message, file=sys.stderr, flush=True)


class Report:
    def __init__(self):
        self.groups = []  # (title, note, rows); a row: (figure, target, median text, met)

    def group(self, title, note):
        rows = []
        self.groups.append((title, note, rows))
        return rows


def times(n, what):
    return f"{n} {what}" + ("" if n == 1 else "s")


def fmt(value, digits=3):
    if value is None:
        return "—"
    if value == 0:
        return "0"
    return f"{value:.{digits}g}" if abs(value) < 10 ** digits else f"{value:.0f}"


def met(ok):
    return "—" if ok is None else ("met" if ok else "**not met**")


# ---- Google Benchmark ---------------------------------------------------------------------------

def run_google_benchmark(exe, repetitions, min_time, filt=None):
    """{name: {"cpu_ms", "real_ms", counters...}} of the median aggregate (or the single run)."""
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        out = f.name
    cmd = [exe, f"--benchmark_repetitions={repetitions}", "--benchmark_out_format=json",
           f"--benchmark_out={out}", "--benchmark_report_aggregates_only=true",
           "--benchmark_format=console"]
    if min_time:
        cmd.append(f"--benchmark_min_time={min_time}")
    if filt:
        cmd.append(f"--benchmark_filter={filt}")
    log(" ".join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd)))
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        data = json.load(f)
    os.unlink(out)
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    results = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if b.get("error_occurred"):  # skipped, e.g. a kernel this processor lacks
            continue
        # "atlas/x/iterations:1/real_time" -> "atlas/x": the rows name the benchmark only.
        name = re.sub(r"/(iterations:\d+|real_time|min_time:[0-9.]+|repeats:\d+)", "", b.get("run_name", b["name"]))
        unit = scale[b.get("time_unit", "ns")]
        entry = {"cpu_ms": b["cpu_time"] * unit, "real_ms": b["real_time"] * unit}
        for k, v in b.items():
            if isinstance(v, (int, float)) and k not in entry:
                entry[k] = v
        # A median aggregate wins over a single iteration of the same name.
        if name not in results or b.get("run_type") == "aggregate":
            results[name] = entry
    return results


def core_rows(report, bindir, reps, min_time):
    r = run_google_benchmark(os.path.join(bindir, "bench_core"), reps, min_time)
    rows = report.group(
        "Core (`bench_core`)",
        f"Google Benchmark, median of {times(reps, 'repetition')}, CPU time, one core.")

    def rate(name):
        e = r.get(name)
        return e["steps/s"] / 1e6 if e and "steps/s" in e else None

    def ms(name, key="cpu_ms"):
        e = r.get(name)
        return e[key] if e else None

    sc = [rate("karnoppRK4/stiction_events_only"), rate("karnoppRK4/coulomb_events_only")]
    rows.append(("Karnopp band, RK4, stiction / Coulomb law", "≥ 20 M steps/s",
                 f"{fmt(sc[0])} / {fmt(sc[1])} M steps/s",
                 None if None in sc else min(sc) >= 20))
    ex = [rate("karnoppRK4/exponential_events_only"), rate("karnoppRK4/exponential_events_only_h1e-3")]
    rows.append(("Karnopp band, RK4, exponential law, `h = 1e-4` (`h = 1e-3`)", "≥ 20 M steps/s",
                 f"{fmt(ex[0])} M steps/s ({fmt(ex[1])} M)", None if ex[0] is None else ex[0] >= 20))
    a, b = ms("map36/karnopp_rk4_h1e-4"), ms("map36/karnopp_rk4_h1e-4_with_map_fixed_points")
    rows.append(("default 36-point map, Karnopp band, RK4 `h = 1e-4` (with the map's fixed points)",
                 "≤ 50 ms", f"{fmt(a)} ms ({fmt(b)} ms)", None if a is None else a <= 50))
    rows.append(("default 36-point map, Karnopp band, RK4 `h = 1e-3`", "",
                 f"{fmt(ms('map36/karnopp_rk4_h1e-3'))} ms", None))
    rows.append(("default 36-point map, Karnopp band, Dormand–Prince (event-located)", "",
                 f"{fmt(ms('map36/karnopp_dopri5'))} ms", None))
    a, b = ms("map36/ideal_exact"), ms("map36/ideal_exact_with_map_fixed_points")
    rows.append(("default 36-point map, ideal, exact propagator (with the map's fixed points)", "≤ 2 ms",
                 f"{fmt(a)} ms ({fmt(b)} ms)", None if a is None else a <= 2))
    rows.append(("default 36-point map, ideal, Dormand–Prince", "",
                 f"{fmt(ms('map36/ideal_dopri5'))} ms", None))
    a, b = ms("csvNumbers/formatShortG10"), ms("csvNumbers/to_chars_general_10")
    rows.append(("the samples CSV's 1,000,005 numbers at 10 digits (`simulate --step 1e-4 --t-end 20`): "
                 "`formatShortG10` / `std::to_chars`", "", f"{fmt(a)} / {fmt(b)} ms", None))


def process_rows(report, bindir, runs):
    exe = os.path.join(bindir, "stickslip")
    rows = report.group(
        "Whole process (`stickslip simulate`)",
        f"Wall time of the whole process, median of {times(runs, 'run')} (after one warm-up run).")
    with tempfile.TemporaryDirectory() as d:
        csv = os.path.join(d, "run.csv")
        cmd = [exe, "simulate", "--step", "1e-4", "--t-end", "20", "--csv", csv]
        log(" ".join(["stickslip"] + cmd[1:]) + f" × {runs}")
        subprocess.run(cmd, check=True)
        durations = []
        for _ in range(runs):
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True)
            durations.append((time.perf_counter() - t0) * 1e3)
        with open(csv) as f:
            n = sum(1 for _ in f) - 1
    m = statistics.median(durations)
    rows.append((f"`stickslip simulate --step 1e-4 --t-end 20 --csv FILE` ({n:,} rows)", "≤ 40 ms",
                 f"{fmt(m)} ms", m <= 40))


def analyses_rows(report, bindir, reps, min_time):
    r = run_google_benchmark(os.path.join(bindir, "bench_analyses"), reps, min_time)
    rows = report.group(
        "Analyses (`bench_analyses`)",
        f"Google Benchmark, median of {times(reps, 'repetition')}; wall time where the analysis runs on all "
        "cores, CPU time of the calling thread otherwise.")

    def get(name, key):
        e = r.get(name)
        return e[key] if e else None

    w = get("atlas/ideal_stiction_64x64_all_cores", "real_ms")
    rows.append(("64 × 64 atlas, ideal stiction, all cores", "≤ 5 s", f"{fmt(w / 1e3 if w else None)} s wall",
                 None if w is None else w <= 5000))
    w = get("atlas/karnopp_stiction_32x32_all_cores", "real_ms")
    c = get("atlas/karnopp_stiction_32x32_all_cores", "cpu_ms")
    rows.append(("32 × 32 atlas, Karnopp stiction (ideal run on cycling cells)", "",
                 f"{fmt(w / 1e3 if w else None)} s wall, {fmt(c / 1e3 if c else None)} s CPU on the calling thread", None))
    w = get("sweep/ideal_b_200_fixed_points", "real_ms")
    o = get("sweep/ideal_b_200_with_orbit_diagram", "real_ms")
    rows.append(("200-value sweep of the map's fixed points (`b`, ideal); with the orbit diagram", "≤ 1 s",
                 f"{fmt(w)} ms; {fmt(o)} ms wall", None if w is None else w <= 1000))
    k = get("sweep/karnopp_rk4_b_200_fixed_points", "real_ms")
    rows.append(("the same on the Karnopp band, RK4 `h = 1e-3`", "", f"{fmt(k / 1e3 if k else None)} s wall", None))
    m = [get(f"map36/{law}_rk4_h1e-4_one_core", "cpu_ms") for law in ("coulomb", "stiction", "exponential")]
    rows.append(("36-point Karnopp map, RK4 `h = 1e-4`, one core, Coulomb / stiction / exponential", "≤ 10 ms",
                 " / ".join(fmt(x) for x in m) + " ms", None if None in m else max(m) <= 10))
    wide, base = get("map36Kernel/exponential_avx512f", "cpu_ms"), get("map36Kernel/exponential_baseline", "cpu_ms")
    rows.append(("the exponential map's 36 starts on one kernel: AVX-512F lanes / Eigen's SSE2 lanes", "",
                 f"{fmt(wide) if wide is not None else 'no AVX-512F on this processor'} / {fmt(base)} ms", None))
    a, b = get("cycle/table4_karnopp_rk4", "cpu_ms"), get("cycle/table4_ideal_exact", "cpu_ms")
    rows.append(("`limitCycle` Table 4, Karnopp RK4 / ideal exact", "", f"{fmt(a)} / {fmt(b)} ms", None))
    a, b = get("origin/table4_stiction", "cpu_ms"), get("origin/table3_coulomb", "cpu_ms")
    rows.append(("\"real or the band's?\" Table 4 stiction / Table 3 Coulomb", "", f"{fmt(a)} / {fmt(b)} ms", None))


# ---- the explorer (QtTest benchmarks printing "median ..." lines) ------------------------------

def xvfb(cmd):
    if shutil.which("xvfb-run"):
        return ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24"] + cmd
    log("xvfb-run not found: running offscreen instead")
    return cmd


def run_text(cmd, env_extra=None):
    env = dict(os.environ)
    env.pop("QT_QPA_PLATFORM", None)
    if env_extra:
        env.update(env_extra)
    p = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    return p.stdout


def number_after(text, pattern):
    m = re.search(pattern, text)
    return float(m.group(1)) if m else None


def redraw_rows(report, bindir, runs):
    exe = os.path.join(bindir, "bench_redraw")
    rows = report.group(
        "Explorer (`bench_redraw`)",
        f"Under `xvfb-run` at 1920×1080, Table 2 PID scene, 20 s orbit, default window; each run's "
        f"own median of 21 changes of `K_i`, and the median of {times(runs, 'run')}.")
    per = {k: [] for k in ("total", "compute", "nomap", "gui", "lateness", "tick", "fps")}
    for i in range(runs):
        log(f"xvfb-run bench_redraw (run {i + 1} of {runs})")
        env = {} if shutil.which("xvfb-run") else {"QT_QPA_PLATFORM": "offscreen"}
        out = run_text(xvfb([exe]), env)
        for key, pattern in (
                ("total", r"median change->redraw ([0-9.]+) ms \((?:until|runs)"),
                ("compute", r"the worker's (?:own )?compute:? ([0-9.]+) ms"),
                ("tick", r"median playback tick, all [0-9]+ views visible at 1920x1080: ([0-9.]+) ms"),
                ("fps", r"median frames per second while a slider is dragged \(60 Hz steps\): ([0-9.]+)"),
                ("nomap", r"median change->redraw without the map view ([0-9.]+) ms"),
                ("gui", r"views and panel ([0-9.]+) ms\s+in all"),
                ("lateness", r"computes a 200-point map \(window shown\): ([0-9.]+) ms")):
            v = number_after(out, pattern)
            if v is not None:
                per[key].append(v)

    def med(key):
        return statistics.median(per[key]) if per[key] else None

    def spread(key):
        v = per[key]
        return f" (runs {fmt(min(v))}–{fmt(max(v))})" if len(v) > 1 else ""

    t = med("total")
    rows.append(("parameter change → all visible views redrawn (iteration map included)", "≤ 16 ms",
                 f"{fmt(t)} ms{spread('total')}", None if t is None else t <= 16))
    rows.append(("the worker's compute (trajectories, linear analysis, 36-point map)", "",
                 f"{fmt(med('compute'))} ms", None))
    rows.append(("the same change without the iteration-map view", "", f"{fmt(med('nomap'))} ms{spread('nomap')}", None))
    rows.append(("GUI thread per scene, all visible views and the panel (setScene + paint)", "",
                 f"{fmt(med('gui'))} ms", None))
    if per["fps"]:
        rows.append(("scenes a second painted while a slider is dragged at 60 Hz", "", f"{fmt(med('fps'))}", None))
    if per["tick"]:
        rows.append(("one playback tick, all views visible", "", f"{fmt(med('tick'))} ms", None))
    late = med("lateness")
    rows.append(("largest lateness of a 5 ms GUI timer while a 200-point map is computed",
                 "responsive (< 16 ms)", f"{fmt(late)} ms", None if late is None else late < 16))


def analysis_views_rows(report, bindir):
    exe = os.path.join(bindir, "bench_analysis_views")
    if not os.path.exists(exe):
        return
    rows = report.group("Sweep and atlas views (`bench_analysis_views`)",
                        "Offscreen, one run: QBENCHMARK's time per iteration.")
    log("bench_analysis_views")
    out = run_text([exe], {"QT_QPA_PLATFORM": "offscreen"})
    what = {"atlasPartialFrame": "one frame of a refining atlas (partial cells, colour bar, repaint)",
            "exportRender": "the finished view rendered at 1600×1000 (export)",
            "jobs": "the default job of Table 2 from Run to the result drawn"}
    for name, tag, ms in re.findall(
            r'RESULT : \w+::(\w+)\(\):(?:"([^"]*)")?:\s*\n\s*([0-9.,]+) msecs per iteration', out):
        # QtTest groups the digits of a figure of a second or more ("1,012 msecs").
        rows.append((f"{what.get(name, name)}: {tag}" if tag else what.get(name, name), "",
                     f"{fmt(float(ms.replace(',', '')))} ms", None))
    if not rows:
        rows.append(("the sweep and atlas views", "", "—", None))


def animation_rows(report, bindir):
    exe = os.path.join(bindir, "bench_animation")
    if not os.path.exists(exe):
        return
    rows = report.group("Animation (`bench_animation`)",
                        "Offscreen, one run: a playhead move with its redraw into an 800×600 image, "
                        "mean of 60 moves per view; 60 frames of mechanism+phase-xv exported.")
    log("bench_animation")
    out = run_text([exe], {"QT_QPA_PLATFORM": "offscreen"})
    moves = re.findall(r"^([a-z0-9-]+)\s+([0-9.]+)$", out, re.M)
    if moves:
        worst = max(moves, key=lambda m: float(m[1]))
        rows.append(("playhead move + redraw, per view (slowest: " + worst[0] + ")", "",
                     ", ".join(f"{n} {fmt(float(v))}" for n, v in moves) + " ms", None))
    for kind in ("GIF", "PNG frames"):
        v = number_after(out, re.escape(kind) + r": 60 frames of mechanism\+phase-xv 960x540 in [0-9]+ ms \(([0-9.]+) ms a frame\)")
        if v is not None:
            rows.append((f"{kind} export of mechanism+phase-xv at 960×540", "", f"{fmt(v)} ms a frame", None))


def polyline_rows(report, bindir):
    exe = os.path.join(bindir, "bench_polyline")
    if not os.path.exists(exe):
        return
    log("bench_polyline")
    out = run_text([exe], {"QT_QPA_PLATFORM": "offscreen"})
    runs = number_after(out, r"median of ([0-9]+) paints")
    rows = report.group("Drawing one orbit (`bench_polyline`)",
                        f"The 20 001-sample Table 2 orbit, 3 px antialiased, new data each time; "
                        f"median of {int(runs) if runs else '?'} paints, offscreen; every path of the "
                        f"decimated polygon includes its decimation.")
    for w, h, mine, aggressive, points, polyline, curve in re.findall(
            r"^\s*(\d+)x(\d+)\s+([0-9.]+) ms\s+([0-9.]+) ms\s+([0-9.]+) ms(?:\s+([0-9.]+) ms\s+([0-9.]+) ms)?",
            out, re.M):
        rows.append((f"{w}×{h}: the explorer's path (decimation + `PolylineRaster`) / `QwtPlotCurve` "
                     "FilterPointsAggressive / FilterPoints", "",
                     f"{fmt(float(mine))} / {fmt(float(aggressive))} / {fmt(float(points))} ms", None))
        # The same decimated polygon without PolylineRaster (decimation included).
        rows.append((f"{w}×{h}: the explorer's decimated polygon through `QPainter::drawPolyline` / "
                     "through `QwtPlotCurve`", "",
                     f"{fmt(float(polyline)) if polyline else '—'} / {fmt(float(curve)) if curve else '—'} ms",
                     None))
    if not rows:
        rows.append(("the explorer's path against QwtPlotCurve", "", "—", None))


# ---- output ------------------------------------------------------------------------------------

def markdown(report, quick):
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    lines = [BEGIN,
             f"Measured {datetime.date.today().isoformat()} by `scripts/bench-report.sh"
             f"{' --quick' if quick else ''}` on {os.cpu_count()} cores ({platform.machine()}), "
             f"load average {load:.1f} when it started.", ""]
    for title, note, rows in report.groups:
        lines += [f"**{title}.** {note}", "", "| figure | target | median | |", "|---|---|---|---|"]
        for figure, target, value, ok in rows:
            lines.append(f"| {figure} | {target} | {value} | {met(ok) if target else ''} |")
        lines.append("")
    lines.append(END)
    return "\n".join(lines) + "\n"


def write(path, block):
    """Into FILE between the markers when it has them (docs/performance.md), else the whole file."""
    if os.path.exists(path):
        with open(path) as f:
            text = f.read()
        if BEGIN in text and END in text:
            head, rest = text.split(BEGIN, 1)
            _, tail = rest.split(END, 1)
            text = head + block.rstrip("\n") + tail
            with open(path, "w") as f:
                f.write(text)
            return "rewrote the block in"
    with open(path, "w") as f:
        f.write(block)
    return "wrote"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="the build's bin/ folder")
    ap.add_argument("--output", required=True,
                    help="docs/performance.md or another file with the markers (rewrites its block), or a new file")
    ap.add_argument("--quick", action="store_true", help="fewer repetitions (CI: keeps the report alive)")
    a = ap.parse_args()
    reps, analyses_reps, runs, redraw_runs, min_time = (5, 3, 31, 5, None) if not a.quick else (2, 1, 5, 1, "0.05")
    start = time.time()
    report = Report()
    core_rows(report, a.bin, reps, min_time)
    process_rows(report, a.bin, runs)
    analyses_rows(report, a.bin, analyses_reps, min_time)
    if os.path.exists(os.path.join(a.bin, "bench_redraw")):
        redraw_rows(report, a.bin, redraw_runs)
    else:
        log("no bench_redraw (a build without the GUI): the explorer's rows are left out")
    polyline_rows(report, a.bin)
    analysis_views_rows(report, a.bin)
    animation_rows(report, a.bin)
    block = markdown(report, a.quick)
    missing = [r[0] for _, _, rows in report.groups for r in rows if "—" in r[2]]
    how = write(a.output, block)
    log(f"{how} {a.output} in {time.time() - start:.0f} s")
    if missing:
        log("FAILED: no figure for: " + "; ".join(missing) + " (a benchmark was renamed or its output changed)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
