// Every attractor of the motion, whatever the start: the fixed points of a section map over a
// range wide enough to hold them all, stable and unstable, and what they mean for the motion.
//
// Section maps
// - SectionMap::Paper: the paper's map x_i -> x_{i+1} (core/iteration_map.h: each turn restarts
//   at v = 0 on the upper border of S1). On the ideal formulation it is the motion's own return
//   map (the stuck mass does not move, so x at stick entry is x at break-free).
// - SectionMap::Motion: the motion's return map. Ideal: the paper's map. Karnopp band: the band
//   holds the velocity at which the mass entered it (eq. 3: F_d = u while |v| <= alpha and
//   |u| <= F_s), so in S1 the mass creeps at v = +alpha until u = -F_s. That break-free state is
//   fixed by its x alone: (y_b, x_b, alpha) with K_i y_b = F_s - K_p x_b - K_d alpha
//   (motionSectionState). The map takes x_b to the x of the next break-free from S1; the cycle's
//   amplitude in the paper's sense is the x of the stick entry in S1 before it
//   (MapStep::stickEntry).
//
// The scan (scanAttractors)
// - g(x) = map(x) - x on a logarithmic grid of `pointsPerDecade` from lowFactor F_s/K_p to
//   highFactor F_s/K_p, unless a range is given. Adaptive: while g > 0 at the bottom (small
//   sections grow, so something attracts below) the range is extended down by decades to
//   lowestFactor F_s/K_p (1e-7); while g > 0 at the top and the top returns (large sections
//   grow, so a larger cycle may attract) it is extended up by factors of 4 to highestFactor
//   F_s/K_p (1e3).
// - Every sign change of g between neighbouring returned grid points is refined (Brent, to
//   1e-12 relative). On the fixed-step RK4 engine g carries step noise of about a millimetre: a
//   cluster of sign changes closer than the noise (kRk4RootMerge of x) is one fixed point, taken
//   at the cluster's middle root.
// - Stability: the slope of the map at the fixed point, central difference on the smooth engines,
//   a least-squares quadratic through 7 points within +-15 % on RK4; |slope| < 1 is stable. A
//   "root" with |slope| > kJumpSlope, or with |g| above 5 % of x on both sides at x (1 -+ 1e-3),
//   is a jump of the map across the diagonal (the motion changes its sequence of sticks there):
//   FixedPoint::jump. A jump from g < 0 below to g > 0 above repels (a basin boundary); one from
//   g > 0 below to g < 0 above attracts (the iterates bounce around it: a cycle near x, stable).
//
// Attractors, read off the fixed points (exact for a continuous increasing map, which the maps of
// all three slip laws are in the tested ranges; a map with slope < -1 at a fixed point may have
// a period-2 orbit that this reading does not list)
// - every stable fixed point is a limit cycle (amplitude: x at the stick entry in S1);
// - Rest ("settles") when g < 0 below the lowest fixed point: the sections shrink to 0, the mass
//   comes to rest in E_PID (ideal);
// - Growth ("grows") when g > 0 at the top of the range above the highest fixed point, or the top
//   does not return because the motion diverges (a top that only ran out of time says nothing);
// - the unstable fixed points are the boundaries of their basins (in the section's x).
#pragma once

#include "core/cancel.h"
#include "core/iteration_map.h"
#include "core/parameters.h"

#include <string>
#include <vector>

namespace stickslip {

enum class SectionMap { Paper, Motion };

// The motion's section state on the Karnopp band: break-free from a creep in S1 at x_b (see the
// header comment); on the ideal formulation mapStartState.
State motionSectionState(const Parameters& p, double xb);
// One return of a section map (Paper: mapNext). For Motion on the band, `next` is the x of the
// next break-free from S1 and `stickEntry` the x of the stick entry before it.
MapStep sectionNext(const Parameters& p, SectionMap map, double x, const SimulationOptions& sim,
                    const CancelToken& cancel = {});
// The slope of a section map at x; nullopt when a probe does not return.
std::optional<double> sectionSlope(const Parameters& p, SectionMap map, double x, const SimulationOptions& sim,
                                   const CancelToken& cancel = {});

struct AttractorScanOptions {
    SectionMap map = SectionMap::Motion;
    SimulationOptions simulation;  // tEnd: time limit of one return's motion (sticks not counted)
    double from = 0.0, to = 0.0;   // m; both 0: adaptive from lowFactor to highFactor F_s/K_p
    int pointsPerDecade = 8;
    double lowFactor = 1e-3, highFactor = 4.0;
    bool extend = true;            // the adaptive extension down and up
    double lowestFactor = 1e-7, highestFactor = 1e3;  // of F_s/K_p: how far it extends
    int threads = 1;               // 0: all hardware threads
};
constexpr double kRk4RootMerge = 0.02;  // relative distance of roots that are one on RK4
AttractorScanOptions defaultAttractorScanOptions(const Parameters& p);
// The time limit of one return's motion: 60 times the slip loop's slowest time scale
// (sqrt(m/K_p), (K_d + b)/K_p), at least 60 s (the paper's parameters), at most 1e5 s.
double returnTimeLimit(const Parameters& p);

enum class AttractorKind { Rest, Cycle, Growth };
std::string_view name(AttractorKind);  // "settles", "limit cycle", "grows"

struct Attractor {
    AttractorKind kind = AttractorKind::Rest;
    double x = 0.0;          // m, the stable fixed point in the section's x (Cycle)
    double amplitude = 0.0;  // m, x at the cycle's stick entry in S1 (Cycle)
    double slope = 0.0;      // the map's slope there (Cycle)
    // The basin in the section's x: (basinFrom, basinTo), bounded by unstable fixed points
    // (0 and +inf at the ends).
    double basinFrom = 0.0, basinTo = 0.0;
    // Reached by the motion from the report's start, not by any stick in S1 (a first slip that
    // slides into E_PID, say): no basin in the section's x (core/cycle.h adds it).
    bool fromStartOnly = false;
};

struct AttractorScan {
    SectionMap map = SectionMap::Motion;
    double from = 0.0, to = 0.0;          // m, the range scanned (after extension)
    std::vector<MapPoint> grid;           // ascending x
    std::vector<FixedPoint> fixedPoints;  // every root of g, ascending, with slope and stability
    std::vector<double> amplitudes;       // x at stick entry of each fixed point's cycle
    std::vector<Attractor> attractors;    // in order of their basins
    bool contractsBelow = false;          // g < 0 (or stuck for good) at the bottom of the range
    bool growsAbove = false;              // g > 0 or diverging at the top of the range
    long evaluations = 0;                 // returns computed
    bool cancelled = false;

    bool multistable() const { return attractors.size() >= 2; }
    int stableCycles() const;
    // The attractor whose basin holds the section x, or nullptr.
    const Attractor* attractorOf(double x) const;
    // In words, with the basin boundaries: "from a stick at x below 0.19 m it settles; above, it
    // hunts at x = 0.0254 m".
    std::string summary() const;
};

// Preconditions: validate(p, o.simulation), PID control with K_i > 0 and K_p > 0.
AttractorScan scanAttractors(const Parameters& p, const AttractorScanOptions& o, const CancelToken& cancel = {});

}  // namespace stickslip
