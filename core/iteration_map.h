// The iteration map of the paper's "Simulation" section: x_i in S1 -> x_{i+1}, the next x at which
// the trajectory enters S1, its quadratic fit, the fit's fixed point with the paper's conservative
// error estimate, and (beyond the paper) the fixed points of the map itself with their slope.
#pragma once

#include "core/cancel.h"
#include "core/follow.h"
#include "core/parameters.h"
#include "core/trajectory.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace stickslip {

struct MapOptions {
    double from = 0.1;     // m, first x_i (> 0)
    double to = 0.45;      // m, last x_i
    int points = 36;       // evenly spaced x_i, >= 3
    SimulationOptions simulation;  // tEnd is the time limit for one return to S1
    bool findMapFixedPoints = true;
    int threads = 0;       // 0: all hardware threads; 1: the calling thread only
};

// Paper-faithful default range [F_s/(4 K_p), 9 F_s/(8 K_p)] (= [0.1, 0.45] m for Table 2).
MapOptions defaultMapOptions(const Parameters& p);
std::optional<ValidationError> validate(const Parameters& p, const MapOptions& o);

// The stuck start that x_i defines: on the upper border of S1, (y_H - (K_p/K_i) x_i, x_i, 0).
State mapStartState(const Parameters& p, double xi);

struct MapStep {
    bool returned = false;     // false: no return to S1 within the time limit
    double next = 0.0;         // x_{i+1} (m) when returned
    double stickEntry = 0.0;   // m, x of the stick entry in S1 that ends the turn (= next here;
                               // the motion's map of core/attractors.h returns at break-free)
    double time = 0.0;         // s from break-free at x_i to the stick entry at x_{i+1}
    StopReason stopReason = StopReason::Observer;
    double xOpposite = 0.0;    // x of the stick in S2 in between (0 when none)
    bool endedStuck = false;   // not returned: the run ended stuck (waiting for the integral term)
    double stuckJumped = 0.0;  // s of sticks followed on their closed form past the time limit
    // Returned with next = 0: the motion slides into E_PID without sticking again (it approaches
    // the slip mode's own equilibrium, inside E_PID; core/follow.h, FollowResult::rests).
    bool rests = false;
};
// A stick is followed to its break-free on its closed form however long it lasts (core/follow.h):
// the time limit of one return bounds the motion; a stick that never ends stops the return with
// StopReason::Settled.

namespace detail {
// The end of a return from its followed motion: stop reason, stuck, the sticks jumped, and a
// motion that slid into E_PID without sticking returned as next = 0 (shared by the section maps).
void finishReturn(MapStep& step, const FollowResult& f);
}  // namespace detail
// One application of the map. x_{i+1} is the x of the first stick entry with x > 0 after leaving
// the start (normally after sticking once in S2).
MapStep mapNext(const Parameters& p, double xi, const SimulationOptions& options,
                const CancelToken& cancel = {});

struct MapPoint {
    double x = 0.0;
    double next = 0.0;
    bool returned = false;
};

// Least-squares x_{i+1} = a0 + a1 x_i + a2 x_i^2 and the largest absolute residual. Valid only
// with at least 3 points at distinct x (full rank); the residual band (and so the paper's eps)
// means something only with more than 3 points (hasResidual).
struct QuadraticFit {
    double a0 = 0.0, a1 = 0.0, a2 = 0.0;
    double maxResidual = 0.0;
    int points = 0;
    bool valid = false;
    bool hasResidual = false;
    double operator()(double s) const { return a0 + s * (a1 + s * a2); }
};
QuadraticFit fitQuadratic(const std::vector<double>& xs, const std::vector<double>& ys);

// Fixed point of the fit by iteration from a guess until successive values differ by < 1e-9; the
// error estimate eps is the largest distance to the fixed points of the fit shifted up and down by
// its largest residual (the paper's band).
struct FitFixedPoint {
    bool found = false;
    double x = 0.0;
    double epsilon = 0.0;  // +inf when the fit has no residual band (3 points) or a shifted fit
                           // has no fixed point
    int iterations = 0;
};
FitFixedPoint fitFixedPoint(const QuadraticFit& fit, double guess);

// A fixed point of the map itself (a root of map(x) - x), its slope map'(x), and stability
// (|slope| < 1: a stable limit cycle of amplitude x).
struct FixedPoint {
    double x = 0.0;
    double slope = 0.0;
    bool stable = false;
    // A jump of the map across the diagonal, not a root (core/attractors.h: |slope| above
    // kJumpSlope): no cycle, but a basin boundary all the same.
    bool jump = false;
};
constexpr double kJumpSlope = 1e4;

struct MapResult {
    Parameters parameters;
    MapOptions options;
    std::vector<MapPoint> points;
    QuadraticFit fit;
    FitFixedPoint fitFixed;
    std::vector<FixedPoint> fixedPoints;
    bool cancelled = false;
    // Cautions that apply to every point (the step warnings of core/step_limits.h).
    std::vector<std::string> warnings;
};

// The roots of g(x) = map(x) - x bracketed by neighbouring returned grid points, in order. A root
// exactly at a grid point is taken once, from that point; a bracket inside which g is not finite
// (a probe that does not return to S1) is dropped rather than handed to the root search.
std::vector<double> mapRoots(const std::vector<MapPoint>& points,
                             const std::function<double(double)>& g, const CancelToken& cancel = {});

// Grid points are computed in parallel (options.threads). Preconditions: validate(p, o).
MapResult iterationMap(const Parameters& p, const MapOptions& o, const CancelToken& cancel = {});

}  // namespace stickslip
