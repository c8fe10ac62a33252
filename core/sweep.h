// Sweeps along one parameter: the iteration map's fixed points, stable and unstable, continued from
// value to value (the bifurcation diagram of hunting), and the brute-force orbit diagram (the
// map's iterates after transients), which shows what continuation misses.
//
// Numerical contract
// - Values: `points` values from `from` to `to`, evenly spaced, or geometrically with
//   `logarithmic` (then both ends > 0).
// - Fixed points are roots of g(x) = map(x) - x (core/iteration_map.h) on the map range of each
//   value ([F_s/(40 K_p), 1.5 F_s/K_p] unless given). At the first value and every
//   `rescanEvery` values, the map is scanned on `scanPoints` points and every sign change of g is
//   refined by Brent's method (iterationMap). In between, each branch is continued: its next
//   root is predicted by linear extrapolation, bracketed within a few per cent of the prediction,
//   and refined by Brent. A branch ends where no bracket is found (a fold, or the root leaves
//   the range) or where it runs into another branch. A scanned root that no branch reached
//   starts a new branch. Stability: |map'(x)| < 1 (mapSlope of core/cycle.h).
// - Orbit diagram: from orbitStart (default the middle of the map range) the map is iterated
//   `transients` times, then `orbitSamples` iterates are kept; iteration stops where the motion
//   no longer returns to S1 (it diverges, or stays stuck) or the iterate falls below 1e-6 m.
// - Values whose parameters fail validate() are listed in `skipped` with the message.
#pragma once

#include "core/cancel.h"
#include "core/parameter_table.h"
#include "core/parameters.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stickslip {

// The rows a sweep or an atlas may vary: the plant and controller numbers of the parameter table
// (m, Fs, Fk, b, v0, alpha, Kp, Ki, Kd), found by key ("Kp") or command-line option ("kp").
// nullptr for any other name.
const ParameterRow* findSweepRow(std::string_view name);
// "m, Fs, Fk, b, v0, alpha, Kp, Ki, Kd"
std::string sweepRowList();

// The values of a sweep (linear or logarithmic), exactly `from` and `to` at the ends.
std::vector<double> sweepValues(double from, double to, int points, bool logarithmic);

struct SweepOptions {
    const ParameterRow* row = nullptr;  // findSweepRow
    double from = 0.0, to = 1.0;
    int points = 50;                    // >= 2, <= kMaxSweepPoints
    bool logarithmic = false;
    double mapFrom = 0.0, mapTo = 0.0;  // m; both 0: [F_s/(40 K_p), 1.5 F_s/K_p] at each value
    int scanPoints = 24;
    int rescanEvery = 10;
    SimulationOptions simulation;       // tEnd: time limit for one return to S1
    bool orbit = true;
    int transients = 60;
    int orbitSamples = 16;
    double orbitStart = 0.0;            // m; 0: the middle of the map range
    int threads = 0;                    // 0: all hardware threads (the orbit diagram and scans)
};
constexpr int kMaxSweepPoints = 10000;
// Map defaults: events only, 60 s per return (as defaultMapOptions).
SweepOptions defaultSweepOptions();
std::optional<ValidationError> validate(const Parameters& p, const SweepOptions& o);

struct BranchPoint {
    int index = 0;       // into SweepResult::values
    double value = 0.0;  // the parameter
    double x = 0.0;      // m, the fixed point (the cycle's amplitude at the S1 stick entry)
    double slope = 0.0;  // map'(x); NaN when not measured
    bool stable = false;
};
struct Branch {
    std::vector<BranchPoint> points;  // consecutive values
};

// How an orbit-diagram column ended: its iterates kept returning; it settled (stuck for good in
// E_PID, the stick positions went to 0, or the motion came to rest and the integral term did not
// break it free within the time limit of one return: the stick dwell grows as 1/x_i as x_i -> 0);
// it left (diverged, or a NaN appeared); or no return within the time or event limit while still
// moving (what comes next is not known: an unstable loop that has not yet left the bound).
enum class OrbitEnd { Returns, Settles, Leaves, NoReturn };
struct OrbitColumn {
    int index = 0;
    double value = 0.0;
    std::vector<double> xs;  // iterates after the transients (m)
    OrbitEnd end = OrbitEnd::Returns;
};

struct SweepResult {
    Parameters parameters;   // the base parameters (the row's field is overwritten per value)
    SweepOptions options;
    std::vector<double> values;
    std::vector<Branch> branches;
    std::vector<OrbitColumn> orbit;
    std::vector<std::string> skipped;  // "Kd = 0.5: ..." per value that failed validation
    long mapEvaluations = 0;  // returns computed; a scan counts its grid plus ~40 per root refined
    bool cancelled = false;
};

// progress(done, total) is called from the calling thread after each value.
using SweepProgress = std::function<void(int done, int total)>;

// Preconditions: validate(p, o) (throws std::invalid_argument otherwise).
SweepResult continueFixedPoints(const Parameters& p, const SweepOptions& o,
                                const CancelToken& cancel = {}, const SweepProgress& progress = {});

}  // namespace stickslip
