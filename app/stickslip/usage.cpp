#include "usage.h"

#include "model_options.h"

#include "core/presets.h"

#ifndef STICKSLIP_VERSION
#define STICKSLIP_VERSION "0.0.0"
#endif

namespace stickslip::cli {

std::string versionText() { return std::string("stickslip ") + STICKSLIP_VERSION + "\n"; }

namespace {

// "  --fs FS              N, static friction level F_s (default 4)", wrapped at 92 columns.
std::string modelOptionsHelp() {
    constexpr std::size_t indent = 23, width = 92;
    std::string text;
    for (const ModelOptionSpec& o : modelOptionSpecs()) {
        std::string line = "  --" + o.name + " " + o.valueName;
        line += line.size() + 1 < indent ? std::string(indent - line.size(), ' ')
                                         : "\n" + std::string(indent, ' ');
        std::size_t column = line.size() - (line.rfind('\n') + 1);
        std::size_t start = 0;
        while (start < o.help.size()) {
            std::size_t end = o.help.find(' ', start);
            if (end == std::string::npos) end = o.help.size();
            const std::string word = o.help.substr(start, end - start);
            if (column + word.size() > width && column > indent) {
                line.back() = '\n';
                line += std::string(indent, ' ');
                column = indent;
            }
            line += word + " ";
            column += word.size() + 1;
            start = end + 1;
        }
        line.pop_back();
        text += line + "\n";
    }
    return text;
}

}  // namespace

std::string usageText() {
    std::string text = R"(Usage:
  stickslip simulate [model options] [--ic Y,X,V] [--t-end T] [--csv FILE] [--events FILE]
  stickslip map      [model options] [--from X] [--to X] [--points N] [--json]
  stickslip tables   [--json]
  stickslip cycle    [model options] [--ic Y,X,V] [--json]
  stickslip sweep    [model options] --param NAME --from A --to B [--points N] [--log] [--json]
  stickslip atlas    [model options] [--ic Y,X,V] [--x NAME] [--y NAME] [--x-range A,B]
                     [--y-range A,B] [--nx N] [--ny N] [--x-log] [--y-log] [--json|--csv]
  stickslip --help | -h | --version

Stick-slip friction under PD/PID position control (the paper "A Property of Stick-Slip
Friction Models which Promotes Limit Cycle Generation"). State (y, x, v) with y = ∫x dt.

Commands:
  simulate  Integrate one trajectory and write CSV "t,y,x,v,friction,mode" (mode: stick,
            slip+, slip-), one row per sample, numbers with 10 significant digits.
              --ic Y,X,V      initial state in m·s, m, m/s (default 0,0.2,0)
              --t-end T       end time in s (default 20)
              --csv FILE      samples file; "-" or no --csv is standard output
              --events FILE   events CSV "t,kind,y,x,v" (kind: stick, breakfree, reversal),
                              full precision; "-" is standard output
            A run that diverges or exceeds the event limit (chattering) is a result, not an
            error: the files are written, one line on standard error says why the run
            stopped, and the exit status is 0.
  map       The iteration map x_i -> x_{i+1} between stick entries in S1, its quadratic fit
            x_{i+1} = a0 + a1 x_i + a2 x_i^2, the fit's fixed point x ± ε, and the map's own
            fixed points with slope and stability (|slope| < 1: stable limit cycle); then
            every fixed point over a range wide enough to hold them all (found adaptively
            beyond the paper's window) and, on the Karnopp band, the motion's own cycles
            (each stick is left creeping at α, where the paper's map restarts at v = 0).
              --from X, --to X  range of x_i in m (default [F_s/(4 K_p), 9 F_s/(8 K_p)])
              --points N        number of evenly spaced x_i, at least 3 (default 36)
              --json            one JSON object instead of the table
  tables    Recompute the paper's Tables 1, 3, 4 and 5 for the Karnopp band and the ideal
            formulation, beside the paper's values. --json: one object instead.
  cycle     From the initial state (--ic, default 0,0.2,0): the motion itself, as simulate
            computes it, with every stick followed to its end. Verdicts: "settles" only when
            the mass sticks for good in E_PD/E_PID, lands in E_PID, or its sections contract
            to 0; "limit cycle" when the section (x at the end of positive motion) repeats
            (amplitude, period, dwell and slip times, peaks, multiplier, turns); "unstable"
            only when the amplitudes grow; "undecided" with its reason (step noise: a fixed-
            step pattern of a few steps). Then every attractor whatever the start: the fixed
            points of the motion's section map, stable and unstable, the basins in words. On
            the Karnopp band, a sweep of α down to 1e-6 m/s beside the ideal formulation says
            whether the cycle is physical or the band's.
  sweep     The map's fixed points along one parameter NAME (m, Fs, Fk, b, v0, alpha, Kp,
            Ki, Kd; key or option name) over --points values (default 50) from A to B,
            --log for geometric spacing: g(x) = map(x) - x scanned at every value for x from
            F_s/(1000 K_p) to 2 F_s/K_p, every root kept, and the roots linked into branches
            (continued both ways; |slope| < 1 is a stable limit cycle). Folds, where a
            stable and an unstable cycle meet and vanish (hunting appears or ends there),
            are located to 1e-4 relative on the smooth engines (exact, dopri5), between two
            values on RK4. Beside them the orbit diagram (the map's iterates after 60
            transients): returns, settles, diverges, or no return in time.
  atlas     A plane of two parameters (default --x Kp --x-range 1,40 --y Ki --y-range 10,400,
            32 × 32 cells, ends included), each cell the verdict of the motion from --ic
            (default 0,0.2,0): settles (.), limit cycle (o), the band's cycle (b: the ideal
            model has no stable cycle there), unstable (#), undecided (?); and multistable
            (m) where the section map has two attractors or more, whatever the start (the
            motion's own verdict is the CSV/JSON "motion"). Computed on all cores, at most
            65536 cells. --csv: one row per cell; --json adds the Routh–Hurwitz boundary
            K_d K_p = m K_i as polylines and the fold lines (cell edges where the fixed
            points change by a pair: hunting appears or ends there).

Model options (defaults: Table 2 of the paper, stiction, PID, Karnopp band), the same for
stickslip-explorer:
@MODEL_OPTIONS@  Options are written "--name value" or "--name=value", each at most once.

Files are written all or nothing: on a failure or a signal the old file is untouched and no
temporary file remains; a device or FIFO (/dev/null, a pipe) is written in place, never replaced.

Exit status: 0 success; 2 bad input (unknown or repeated option or command, a value that is not
a finite number or is out of range, an unwritable file), with one line "stickslip: ..." on
standard error and no output file written; 1 the run failed (e.g. no space left on device);
130 / 143 interrupted by SIGINT / SIGTERM.
)";
    text.replace(text.find("@MODEL_OPTIONS@"), 15, modelOptionsHelp());
    text += "\nPresets:\n";
    for (const Preset& preset : presets()) {
        std::string line = "  " + preset.name;
        if (line.size() < 22) line.append(22 - line.size(), ' ');
        else line += ' ';
        text += line + preset.description + "\n";
    }
    return text;
}

}  // namespace stickslip::cli
