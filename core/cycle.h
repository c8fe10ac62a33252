// The limit-cycle report: from an initial state, does the motion settle, converge to a periodic
// orbit, or diverge? And for the Karnopp band: is a cycle physical or the band's artefact?
//
// Numerical contract
// - The report is the motion: the same engine and initial state as simulate(), its sticks followed
//   to their end on the closed form of the stuck motion (core/follow.h), so a time budget never
//   cuts a stick. Only on the ideal formulation under PID, where the stuck mass does not move and
//   x_i at stick entry in S1 fixes the next turn exactly, are further turns computed on the map
//   (mapNext), accelerated by Steffensen's method (every accelerated fixed point is checked:
//   |map(x*) - x*| <= tol and |map'(x*)| < 1). On the Karnopp band the mass leaves each stick
//   creeping at the velocity it entered the band with, so the paper's v = 0 map is another cycle.
// - The motion is watched on the Poincaré section v = 0, x > 0 at the end of positive motion: a
//   stick entry with x > 0 (the paper's S1, eq. 10) or a reversal from v > 0 to v < 0 at x > 0.
//   One section point per turn (a section point counts only after the motion has ended once on
//   the negative side). Its x is the cycle's amplitude in the paper's sense (x at stick entry).
// - Converged with period k (k = 1..4 section points): |x_n - x_{n-k}| <= tol and
//   |x_{n-1} - x_{n-1-k}| <= tol, tol = absTolerance + relTolerance |x_n| (for the fixed-step RK4
//   engine, whose stick entries carry step noise, tol is at least rk4NoiseTolerance). When the
//   budget ends during a steady geometric convergence whose successive Aitken limits agree within
//   tol, the cycle is that limit (the reason says so).
// - Settles, by rule only: the mass sticks for good (a stick whose closed-form end is +inf: E_PD
//   with v = 0, E_PID); or it sticks at x = 0 to rounding (1e-9 F_s/K_p: it lands in E_PID); or
//   the section amplitudes contract geometrically to 0 (their Aitken limit below settleAmplitude)
//   where the section map contracts below its lowest fixed point (the ideal Coulomb loop's x_i ->
//   0); or the motion slides into E_PID without sticking (core/follow.h, rests).
// - Unstable: a state beyond the divergence bound; or growing sections, x_n > x_{n-1}, whose
//   differences grow six times in a row at a rate that does not fall off; or sections still
//   growing when the budget runs out. Sections that fall faster and faster are not unstable.
// - Step noise (fixed step only): a "cycle" of fewer than kNoiseSteps steps, or whose section lies
//   at x <= 0, is the integrator's pattern: Undecided with stepNoise.
// - A periodic motion without a sticking interval (the velocity touches zero only at reversals)
//   is a limit cycle with sticks = false.
// - Undecided: the budget ran out before any of these (the reason says which), a failure of the
//   run, or a stick longer than kLongestStick.
// - Every attractor, whatever the start (attractors): the fixed points of the motion's section map
//   (core/attractors.h) plus what the motion from this start reached where no stick in S1 leads.
// - The multiplier is the slope of the section map at the fixed point (central difference on the
//   smooth engines, a local quadratic through 7 points within ±15 % on RK4).
#pragma once

#include "core/attractors.h"
#include "core/cancel.h"
#include "core/parameters.h"
#include "core/trajectory.h"

#include <optional>
#include <string>
#include <vector>

namespace stickslip {

enum class CycleVerdict { Settles, LimitCycle, Unstable, Undecided };
std::string_view name(CycleVerdict);  // "settles", "limit cycle", "unstable", "undecided"

struct CycleOptions {
    SimulationOptions simulation;   // integrator and step; tEnd is ignored (see maxTime)
    double maxTime = 400.0;         // s of motion simulated at most
    int maxCycles = 300;            // section points at most
    double absTolerance = 1e-8;     // m
    double relTolerance = 1e-7;
    double rk4NoiseTolerance = 2e-4;  // m, least tol on the fixed-step engine (stick-entry noise)
    double settleAmplitude = 1e-5;  // m: amplitudes contracting below this settle
    bool accelerate = true;         // Steffensen on the map (ideal formulation, PID)
    bool recordPeriod = true;       // samples of one period (for the views)
    bool multiplier = true;         // the map's slope at the fixed point
    bool attractors = true;         // PID: every attractor of the motion's section map
    int attractorPointsPerDecade = 8;   // its scan (core/attractors.h)
    double attractorLowestFactor = 1e-7;
    double attractorHighestFactor = 1e3;
};
// A fixed-step "cycle" of fewer steps than this is step noise (core/cycle.h, the verdict rules).
constexpr double kNoiseSteps = 50.0;
// Defaults fitted to the parameters (the fixed-step noise tolerance scales with alpha).
CycleOptions defaultCycleOptions(const Parameters& p);

struct CycleReport {
    CycleVerdict verdict = CycleVerdict::Undecided;
    std::string reason;              // one sentence: why this verdict
    // The section points x_n (m) in order, as observed (and iterated on the map).
    std::vector<double> sections;
    int cyclesToConverge = 0;        // turns until |x_n - x*| <= tol (estimated when accelerated)
    // Limit cycle (verdict LimitCycle):
    int sectionPeriod = 0;           // section points per period (1: a simple cycle)
    double amplitude = 0.0;          // m, x at the section (stick entry in S1): the fixed point
    double period = 0.0;             // s
    bool sticksPositive = false, sticksNegative = false;
    double stickXPositive = 0.0;     // m, x at stick entry with x > 0
    double stickXNegative = 0.0;     // m, x at stick entry with x < 0
    double dwellPositive = 0.0;      // s stuck with x > 0 per period
    double dwellNegative = 0.0;      // s stuck with x < 0
    double slipNegative = 0.0;       // s slipping from the S1 break-free to the next stick
    double slipPositive = 0.0;       // s slipping from the S2 break-free to the next stick
    double peakX = 0.0, peakV = 0.0; // max |x| (m) and |v| (m/s) over the period
    std::optional<double> multiplier;  // slope of the map at the fixed point
    State sectionState = State::Zero();  // state at the start of the recorded period
    Trajectory periodSamples;        // one period from sectionState (recordPeriod)
    // Unstable: the last ratio d_n / d_{n-1} of growing differences (absent on divergence).
    std::optional<double> growthRatio;
    StopReason stopReason = StopReason::EndTime;  // of the last simulation run
    double timeSimulated = 0.0;      // s
    bool cancelled = false;
    std::vector<std::string> warnings;
    bool sticks = true;              // LimitCycle: false for a periodic motion without sticking
    bool stepNoise = false;          // Undecided: the fixed step's pattern, not a cycle
    // Every attractor of the motion's section map (CycleOptions::attractors, PID), whatever the
    // start: the cycles that coexist with this one and the boundaries of their basins.
    std::optional<AttractorScan> attractors;
};

// Preconditions: validate(p, o.simulation). Does not throw on a failing run: a run that stops on
// NonFinite, EventLimit or StepUnderflow ends Undecided with the stop named in `reason`.
CycleReport limitCycle(const Parameters& p, const State& z0, const CycleOptions& o,
                       const CancelToken& cancel = {});

// Real or the band's? The Karnopp band's cycle at alpha, alpha/sqrt(10), alpha/10, ... (down to
// alphaMin, or until the amplitude is within reachedIdeal of the ideal one) beside the ideal
// formulation at the same parameters. The sweep runs on the event-located engines (exact for the
// Coulomb and stiction laws, Dormand–Prince for the exponential law) so that a small alpha costs
// no step; each alpha starts from the previous alpha's cycle.
enum class CycleOrigin {
    Physical,       // the band's cycle converges to the ideal one as alpha -> 0
    BandArtefact,   // the ideal model has no such cycle, and the band's cycle shrinks or vanishes
    Undetermined,   // neither (e.g. the trend does not settle within the sweep)
    NoCycle,        // the Karnopp band has no cycle from this state at alpha: nothing to decide
};
std::string_view name(CycleOrigin);  // "physical", "band artefact", "undetermined", "no cycle"

struct AlphaPoint {
    double alpha = 0.0;       // m/s
    CycleVerdict verdict = CycleVerdict::Undecided;
    double amplitude = 0.0;   // m (LimitCycle)
    double period = 0.0;      // s (LimitCycle)
};

struct BandOriginOptions {
    double alphaMin = 1e-6;       // m/s, smallest alpha of the sweep
    int stepsPerDecade = 2;       // logarithmic
    double reachedIdeal = 0.02;   // relative amplitude difference that counts as "reached"
    double vanished = 0.1;        // the band's cycle has shrunk below this fraction of its start
    CycleOptions cycle;           // for every run (its integrator is replaced as above)
};
BandOriginOptions defaultBandOriginOptions(const Parameters& p);

struct BandOrigin {
    CycleOrigin origin = CycleOrigin::Undetermined;
    std::vector<AlphaPoint> sweep;   // alpha decreasing, the first at p.alpha
    AlphaPoint ideal;                // the ideal formulation (alpha = 0)
    std::string summary;             // a sentence with the figures
    bool cancelled = false;
};

// Preconditions: p.formulation == KarnoppBand and validate(p).
BandOrigin bandOrigin(const Parameters& p, const State& z0, const BandOriginOptions& o,
                      const CancelToken& cancel = {});

// The slope of the iteration map x_i -> x_{i+1} at x (the multiplier of a cycle through x in S1);
// nullopt when a probe does not return. Central difference on the smooth engines; on RK4, the
// slope of a least-squares quadratic through 7 points within ±15 % of x.
std::optional<double> mapSlope(const Parameters& p, double x, const SimulationOptions& sim,
                               const CancelToken& cancel = {});

}  // namespace stickslip
