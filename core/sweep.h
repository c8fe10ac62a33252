// Sweeps along one parameter: the iteration map's fixed points, stable and unstable, continued from
// value to value (the bifurcation diagram of hunting), and the brute-force orbit diagram (the
// map's iterates after transients), which shows what continuation misses.
//
// Numerical contract
// - Values: `points` values from `from` to `to`, evenly spaced, or geometrically with
//   `logarithmic` (then both ends > 0).
// - Fixed points are roots of g(x) = map(x) - x (core/iteration_map.h). At EVERY valid value g
//   is scanned on `scanPoints` points of the scan range (sweepScanRange: the given map range, else
//   [F_s/(1000 K_p), 2 F_s/K_p]; the grid of sweepScanGrid, even in log(x + c), c = 1/40 of the
//   range's top: geometric near the small end, nearly even at the large one), and every sign
//   change between neighbouring returned grid points is refined by Brent's method (mapRoots).
//   On the smooth engines a cell with g of one sign at both ends is halved (up to four times)
//   where the parabola through it and a neighbouring point has its vertex inside at a value of
//   the other sign or within a quarter of the smaller end's |g|: a pair of roots closer than a
//   cell (next to a fold) is not missed for want of grid points.
//   The values are scanned in parallel (`threads`).
// - One root per cluster: roots closer than w to the previous one are one root, at the middle of
//   the cluster. On the fixed-step engine (RK4) g carries step noise of about
//   nu = h F_s / sqrt(m K_p) (the distance the mass moves in one step at the loop's velocity
//   scale sqrt(K_p/m) F_s/K_p; about 1e-3 m at h = 1e-3 s for Table 2), which makes spurious
//   sign changes wherever |g| < nu; w = 5 nu (the width of the noise band where |g'| >= 0.2).
//   On the smooth engines (exact, dopri5) w = 1e-9 of the range's top (roots distinct beyond
//   Brent's tolerance are distinct).
// - Not a fixed point: a sign change across which g jumps (the map is discontinuous there, e.g.
//   below it the motion comes to rest in E_PID and above it hunts). On the smooth engines the two
//   probes of the slope's central difference, at x -+ h (h = 1e-4 max(x, 1e-3 m)), decide it:
//   |g| above 0.1 x at either (a root would need |map'| > 1000 for that). On RK4 g at
//   x -+ (1e-6 x + w) above 1e-2 x + 10 nu. Gap closing keeps such points out the same way.
// - Branches: the roots of neighbouring valid values are linked by continuation. Each branch
//   that reached the previous valid value predicts its root by linear extrapolation in the
//   parameter (from its last two points) and takes the nearest unclaimed root within
//   max(2 |prediction - last x|, 5 % of the last x, 3 w) (60 % of the last x for a branch of
//   one point, which has no slope to extrapolate), nearest pairs first: one root per
//   branch, so distinct roots are never merged. A branch left without a root is not ended before
//   gap closing: alone, by a bracket within a few per cent of its prediction (doubled up to five
//   times) and Brent; with its neighbour also left over (two neighbouring roots, a possible fold),
//   by the minimum of phi = sigma g (sigma: phi < 0 between the pair) over an interval around
//   both and their predictions, by golden section: phi < -nu there means the pair is still there
//   (both roots bracketed against that minimum). Invalid values are stepped over (the next valid
//   value is the neighbour). A root that no branch reached starts a branch, and a branch that
//   starts after the first valid value is continued backwards in the same way; one that runs
//   into the end of another is joined to it. Stability: |map'(x)| < 1 (the central difference of mapSlope, core/cycle.h; on RK4 mapSlope).
// - Folds (saddle-nodes of the map): a pair of neighbouring branches, one with map' > 1
//   (unstable) and one with map' < 1 (stable when > -1), that both end between two values j and
//   j + 1 (or both start there), where the pair's minimum phi >= -nu at the other value: the two
//   cycles merge and vanish. On the smooth engines the parameter is located by bisection on
//   whether that minimum is negative, to a bracket of 1e-4 of the value (valueError, half of it,
//   <= 5e-5 relative), x at the last minimum; `located`. On RK4 the noise nu hides the minimum near
//   the fold, so the fold is reported between the two sweep values only (value their middle,
//   valueError half the step, located false). Not folds: a branch that ends alone (it leaves the
//   scan range, or the motion stops returning to S1), a branch that runs into another, and a
//   period doubling (map' through -1: the branch goes on, only its stability changes).
// - Orbit diagram: from orbitStart (default the middle of the map range) the map is iterated
//   `transients` times, then `orbitSamples` iterates are kept; iteration stops where the motion
//   no longer returns to S1 (it diverges, or stays stuck) or the iterate falls below 1e-6 m.
// - Values whose parameters fail validate() are listed in `skipped` with the message.
#pragma once

#include "core/cancel.h"
#include "core/parameter_table.h"
#include "core/parameters.h"

#include <array>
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
    double mapFrom = 0.0, mapTo = 0.0;  // m; both 0: sweepScanRange's default at each value
    int scanPoints = 20;                // the scan at every value (before refineHiddenPairs)
    SimulationOptions simulation;       // tEnd: time limit for one return to S1
    bool orbit = true;
    int transients = 60;
    int orbitSamples = 16;
    double orbitStart = 0.0;            // m; 0: the middle of the given map range, else of
                                        // [F_s/(40 K_p), 1.5 F_s/K_p]
    int threads = 0;                    // 0: all hardware threads (the scans and the orbit diagram)
};
constexpr int kMaxSweepPoints = 10000;
// Map defaults: events only, 60 s per return (as defaultMapOptions).
SweepOptions defaultSweepOptions();
std::optional<ValidationError> validate(const Parameters& p, const SweepOptions& o);

// The x range scanned for fixed points at one value (p carries that value): o.mapFrom..o.mapTo
// when given, else [F_s/(1000 K_p), 2 F_s/K_p]. The one place the default range is chosen.
struct MapRange {
    double from = 0.0, to = 0.0;  // m
};
MapRange sweepScanRange(const Parameters& p, const SweepOptions& o);
// The scan grid on a range: `points` points, even in log(x + range.to/40), both ends exact.
std::vector<double> sweepScanGrid(const MapRange& range, int points);

struct BranchPoint {
    int index = 0;       // into SweepResult::values
    double value = 0.0;  // the parameter
    double x = 0.0;      // m, the fixed point (the cycle's amplitude at the S1 stick entry)
    double slope = 0.0;  // map'(x); NaN when not measured
    bool stable = false;
};
struct Branch {
    std::vector<BranchPoint> points;  // consecutive valid values
};

// A fold of the map (a saddle-node): two cycles, a stable and an unstable one, meet and vanish.
struct Fold {
    double value = 0.0;       // the parameter at the fold
    double valueError = 0.0;  // half the final bracket (<= 5e-5 |value| when located)
    bool located = false;     // false: between two sweep values only (the fixed-step map)
    double x = 0.0;           // m, where the pair meets (the minimum of |g| nearest the fold)
    std::array<int, 2> branches{{-1, -1}};  // into SweepResult::branches: lower x, upper x
    std::array<bool, 2> stable{{false, false}};  // their stability next to the fold
    bool cyclesAbove = false;  // the pair exists above the fold (as the parameter rises through
                               // it the cycles appear: hunting appears; falling, it ends)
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
    std::vector<Fold> folds;           // by value
    std::vector<std::string> skipped;  // "Kd = 0.5: ..." per value that failed validation
    long mapEvaluations = 0;  // returns computed (scans, refinement, slopes, folds, orbit)
    bool cancelled = false;
};

// progress(done, total) is called from the calling thread after each value.
using SweepProgress = std::function<void(int done, int total)>;

// Preconditions: validate(p, o) (throws std::invalid_argument otherwise).
SweepResult continueFixedPoints(const Parameters& p, const SweepOptions& o,
                                const CancelToken& cancel = {}, const SweepProgress& progress = {});

}  // namespace stickslip
