#include "usage.h"

#include "core/presets.h"

#ifndef STICKSLIP_VERSION
#define STICKSLIP_VERSION "0.0.0"
#endif

namespace stickslip::cli {

std::string versionText() { return std::string("stickslip ") + STICKSLIP_VERSION + "\n"; }

std::string usageText() {
    std::string text = R"(Usage:
  stickslip simulate [model options] [--ic Y,X,V] [--t-end T] [--csv FILE] [--events FILE]
  stickslip map      [model options] [--from X] [--to X] [--points N] [--json]
  stickslip tables   [--json]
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
            fixed points with slope and stability (|slope| < 1: stable limit cycle).
              --from X, --to X  range of x_i in m (default [F_s/(4 K_p), 9 F_s/(8 K_p)])
              --points N        number of evenly spaced x_i, at least 3 (default 36)
              --json            one JSON object instead of the table
  tables    Recompute the paper's Tables 1, 3, 4 and 5 for the Karnopp band and the ideal
            formulation, beside the paper's values. --json: one object instead.

Model options (defaults: Table 2 of the paper, stiction, PID, Karnopp band):
  --preset NAME        start from a named preset (below): its parameters, integrator, step,
                       initial state and (simulate) end time; explicit options override it
  --model coulomb|stiction|exponential   slip law, each + viscous b·v
  --control pid|pd     controller (PD ignores K_i)
  --formulation karnopp|ideal   Karnopp band |v| <= alpha, or ideal stick/slip modes
  --integrator rk4|dopri5|exact|auto   auto (default): rk4 for the Karnopp band, exact
                       for ideal Coulomb and stiction, dopri5 for ideal exponential
  --step H             s, RK4 step or output sample spacing (default 0.001)
  --m M                kg, mass (1)
  --fs FS              N, static friction level F_s (4)
  --fk FK              N, kinetic friction level F_k (2)
  --b B                N·s/m, viscous damping (0)
  --v0 V0              m/s, velocity constant of the exponential law (0.1)
  --kp KP              N/m, proportional gain (10)
  --ki KI              N/(m·s), integral gain (100)
  --kd KD              N·s/m, derivative gain (10)
  --alpha A            m/s, half-width of the Karnopp band (0.001)
  Options are written "--name value" or "--name=value".

Exit status: 0 success; 2 bad input (unknown option or command, a value that is not a
finite number or is out of range, an unwritable file), with one line "stickslip: ..." on
standard error and no output file written; 1 the run failed (e.g. a write error).
)";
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
