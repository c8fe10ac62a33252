#include "core/cycle.h"

#include "core/attractors.h"
#include "core/geometry.h"
#include "core/iteration_map.h"
#include "core/simulation.h"
#include "core/step_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stickslip {

std::string_view name(CycleVerdict v) {
    switch (v) {
    case CycleVerdict::Settles: return "settles";
    case CycleVerdict::LimitCycle: return "limit cycle";
    case CycleVerdict::Unstable: return "unstable";
    case CycleVerdict::Undecided: return "undecided";
    }
    return "";
}

std::string_view name(CycleOrigin o) {
    switch (o) {
    case CycleOrigin::Physical: return "physical";
    case CycleOrigin::BandArtefact: return "band artefact";
    case CycleOrigin::Undetermined: return "undetermined";
    case CycleOrigin::NoCycle: return "no cycle";
    }
    return "";
}

CycleOptions defaultCycleOptions(const Parameters& p) {
    CycleOptions o;
    o.simulation.recordSamples = false;
    // A fixed-step stick entry in the band is seen with the creep of up to alpha over the dwell:
    // the section carries noise of order alpha x (a second or so).
    o.rk4NoiseTolerance = std::max(1e-6, 0.2 * p.alpha);
    // The budget in the loop's own time scale (core/attractors.h, returnTimeLimit): 400 s for
    // the paper's parameters, longer for a slow loop.
    o.maxTime = std::max(400.0, 400.0 / 60.0 * returnTimeLimit(p));
    return o;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int sgn(double s) { return s > 0 ? 1 : (s < 0 ? -1 : 0); }

std::string fmt(double v, int digits = 4) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

// Which motion an event ends: +1 the end of positive motion (a stick with x > 0, a reversal
// from v > 0 to v < 0), -1 the end of negative motion, 0 neither.
int sideOf(const Parameters& p, const Event& e) {
    if (e.kind == EventKind::Stick) return sgn(e.z[1]);
    if (e.kind == EventKind::Reversal) {
        const int after = std::abs(e.z[2]) > 1e-12 ? sgn(e.z[2]) : sgn(p.controlForce(e.z));
        return -after;
    }
    return 0;
}

// One section point per turn: an end of positive motion after an end of negative motion.
struct SectionRule {
    const Parameters& p;
    bool any = false;
    bool negativeSince = false;
    bool operator()(const Event& e) {
        const int s = sideOf(p, e);
        if (s < 0) negativeSince = true;
        if (s <= 0) return false;
        if (any && !negativeSince) return false;
        any = true;
        negativeSince = false;
        return true;
    }
};

enum class Decision { Continue, Converged, Settles, Unstable };

// The verdict rules of the header on the section sequence.
struct Judge {
    const CycleOptions& o;
    double floor;  // least tolerance (the fixed-step noise)
    int period = 0;
    // Settling by contraction (x_n -> 0) is believed only where the section map contracts below
    // its lowest fixed point (or no scan was made), or the section is zero to rounding.
    const AttractorScan* scan = nullptr;
    double zero = 0.0;  // m: a section this small is x = 0 to rounding (E_PID itself)
    bool settleAllowed(double x) const {
        return std::abs(x) <= zero || !scan || scan->contractsBelow;
    }
    std::optional<double> ratio;   // the last reliable d_n / d_{n-1}
    std::optional<double> growth;
    std::optional<double> limit;   // the Aitken limit of the last three, when contracting
    std::optional<double> lastLimit;  // the Aitken limit of the turn before
    // Two successive Aitken limits of a steady geometric convergence that agree within the
    // tolerance: where the sections go, when the budget ends before they meet.
    std::optional<double> agreedLimit;

    // Absolute tolerances in the units of the problem: at most their value for F_s/K_p = 0.4 m
    // (the paper's), smaller in proportion below (a cycle of a micrometre is still a cycle).
    double absTol = 0.0, settle = 0.0;
    double tol(double x) const { return std::max(absTol + o.relTolerance * std::abs(x), floor); }

    Decision operator()(const std::vector<double>& xs) {
        const std::size_t n = xs.size();
        limit.reset();
        if (n == 0) return Decision::Continue;
        if (n < 3) lastLimit.reset();
        const double last = xs[n - 1];
        const double t = tol(last);
        for (std::size_t k = 1; k <= 4 && n >= k + 2; ++k) {
            if (std::abs(xs[n - 1] - xs[n - 1 - k]) <= t && std::abs(xs[n - 2] - xs[n - 2 - k]) <= t) {
                if (k > 1 && std::abs(xs[n - 1] - xs[n - 2]) <= 10 * t) continue;
                period = static_cast<int>(k);
                if (std::abs(last) <= settle && settleAllowed(last)) return Decision::Settles;
                return Decision::Converged;
            }
        }
        if (std::abs(last) <= settle && settleAllowed(last)) return Decision::Settles;
        if (n >= 3) {
            const double d2 = xs[n - 2] - xs[n - 3], d3 = xs[n - 1] - xs[n - 2];
            // Differences are read as a ratio while they stand well above the engine's noise:
            // the fixed step's floor, or the event-located engines' ~1e-12 relative.
            const double reliable = std::max(10 * floor, 1e-11 + 1e-9 * std::abs(last));
            if (std::abs(d2) > reliable) {
                const double r = d3 / d2;
                const std::optional<double> previous = ratio;
                ratio = r;
                // Geometric convergence: the ratio steady (or, from three points, a strong
                // monotone contraction); its Aitken limit is where the sections go.
                const bool steady = previous && std::abs(r) < 0.999 && std::abs(r - *previous) <= 0.25 * (1.0 - std::abs(r));
                const bool strong = !previous && r > 0 && r < 0.5;
                if (steady || strong) {
                    const std::optional<double> previousLimit = lastLimit;
                    limit = last + d3 * r / (1.0 - r);
                    lastLimit = limit;
                    if (std::abs(*limit) <= settle && settleAllowed(last)) return Decision::Settles;
                    // Geometric convergence to a cycle: converged once the remaining distance
                    // to the Aitken limit is within the tolerance (the amplitude is that limit).
                    // Two successive Aitken limits that agree within the tolerance are the limit.
                    // Kept for a budget that runs out before the sections themselves meet.
                    if (steady && r > 0 && previousLimit && std::abs(*limit) > settle &&
                        std::abs(*limit - *previousLimit) <= t)
                        agreedLimit = limit;
                    else
                        agreedLimit.reset();
                }
            }
        }
        // Growing differences: six in a row, at a growth rate that is not falling off (a motion on
        // its way from an unstable small cycle to a stable large one grows for a while too, at a
        // rate that falls below 1 as it nears the large one).
        if (n >= 8) {
            // Growing amplitudes only: sections that fall faster and faster are on their way down
            // (from an unstable cycle above to a stable one below, or to rest).
            bool growing = true;
            for (std::size_t k = n - 6; k < n && growing; ++k)
                growing = xs[k] > xs[k - 1] && std::abs(xs[k] - xs[k - 1]) > 1.001 * std::abs(xs[k - 1] - xs[k - 2]);
            const double dLast = xs[n - 1] - xs[n - 2];
            const double rLast = dLast / (xs[n - 2] - xs[n - 3]);
            const double rBefore = (xs[n - 4] - xs[n - 5]) / (xs[n - 5] - xs[n - 6]);
            if (growing && std::abs(dLast) > 10 * t && std::abs(rLast) >= 0.98 * std::abs(rBefore)) {
                growth = rLast;
                return Decision::Unstable;
            }
        }
        return Decision::Continue;
    }
};

// The last three differences of the sections grow.
bool growingAtEnd(const std::vector<double>& xs) {
    const std::size_t n = xs.size();
    if (n < 4) return false;
    const double d1 = xs[n - 3] - xs[n - 4], d2 = xs[n - 2] - xs[n - 3], d3 = xs[n - 1] - xs[n - 2];
    return d3 > 0 && d2 > 0 && d1 > 0 && d3 > d2 && d2 > d1;
}

bool isFixedStep(const Parameters& p, const SimulationOptions& s) {
    return resolveIntegrator(p, s.integrator) == Integrator::RK4;
}

// Fills the period figures from one period's run starting at the section.
void measurePeriod(const Parameters& p, const CycleOptions& o, const Event& start, int sections,
                   bool mapRule, CycleReport& r, const CancelToken& cancel) {
    SimulationOptions s = o.simulation;
    s.tEnd = std::max(1.0, 4.0 * r.period + 1.0);
    if (r.period <= 0) s.tEnd = o.maxTime;
    s.recordSamples = true;
    if (!isFixedStep(p, s)) s.step = std::max(o.simulation.step, s.tEnd / 1e6);
    // A period longer than a recorded run may be (validate: 2e7 samples) is measured from its
    // events alone, its samples not kept.
    const double longest = 1.9e7 * s.step;
    const bool keepSamples = o.recordPeriod && s.tEnd <= longest;
    if (s.tEnd > longest) s.tEnd = std::min(longest, std::max(1.0, 1.05 * r.period + 1.0));
    double peakX = std::abs(start.z[1]), peakV = std::abs(start.z[2]);
    SampleSink sink;
    if (!keepSamples)
        sink = [&](double, const State& z, double, double, Mode) {
            peakX = std::max(peakX, std::abs(z[1]));
            peakV = std::max(peakV, std::abs(z[2]));
        };
    SectionRule rule{p, true, false};
    bool leftStart = false;
    int seen = 0;
    double end = 0.0;
    std::vector<Event> events;
    const Trajectory tr = simulate(p, start.z, s, cancel, [&](const Event& e) {
        events.push_back(e);
        if (e.kind == EventKind::BreakFree) leftStart = true;
        const bool section = mapRule ? (e.kind == EventKind::Stick && e.z[1] > 0 && (leftStart || e.t > 0))
                                     : rule(e);
        if (section && ++seen == sections) {
            end = e.t;
            return false;
        }
        return true;
    }, sink);
    if (seen < sections) return;  // the run did not close the period (cancelled or a failure)
    r.period = end;
    r.sectionState = start.z;
    // Dwell and slip times from the events, starting stuck when the section is a stick entry.
    int stuckSide = start.kind == EventKind::Stick ? sgn(start.z[1]) : 0;
    double stuckSince = 0.0, slipSince = -1.0;
    int slipFrom = 0;
    if (stuckSide > 0) { r.sticksPositive = true; r.stickXPositive = start.z[1]; }
    for (const Event& e : events) {
        peakX = std::max(peakX, std::abs(e.z[1]));
        peakV = std::max(peakV, std::abs(e.z[2]));
        if (e.kind == EventKind::Stick) {
            if (slipSince >= 0) {
                (slipFrom > 0 ? r.slipNegative : r.slipPositive) += e.t - slipSince;
                slipSince = -1.0;
            }
            if (e.t >= end) break;
            stuckSide = sgn(e.z[1]);
            stuckSince = e.t;
            if (stuckSide > 0 && !r.sticksPositive) { r.sticksPositive = true; r.stickXPositive = e.z[1]; }
            if (stuckSide < 0 && !r.sticksNegative) { r.sticksNegative = true; r.stickXNegative = e.z[1]; }
        } else if (e.kind == EventKind::BreakFree && stuckSide != 0) {
            (stuckSide > 0 ? r.dwellPositive : r.dwellNegative) += e.t - stuckSince;
            slipFrom = stuckSide;
            slipSince = e.t;
            stuckSide = 0;
        }
    }
    for (std::size_t i = 0; i < tr.size(); ++i) {
        peakX = std::max(peakX, std::abs(tr.x[i]));
        peakV = std::max(peakV, std::abs(tr.v[i]));
    }
    r.peakX = peakX;
    r.peakV = peakV;
    if (keepSamples) r.periodSamples = tr;
}

std::string stopSentence(StopReason s) { return std::string(name(s)); }

}  // namespace

std::optional<double> mapSlope(const Parameters& p, double x, const SimulationOptions& sim,
                               const CancelToken& cancel) {
    return sectionSlope(p, SectionMap::Paper, x, sim, cancel);
}

CycleReport limitCycle(const Parameters& p, const State& z0, const CycleOptions& o,
                       const CancelToken& cancel) {
    CycleReport r;
    r.warnings = stepWarnings(p, o.simulation);
    const bool fixedStep = isFixedStep(p, o.simulation);
    const double scale = p.Kp > 0 && p.Fs > 0 ? p.Fs / p.Kp : 0.4;
    // The fixed step's floor: the band's creep noise, but never a tenth of a cycle (large alpha).
    const double floor = fixedStep ? std::min(o.rk4NoiseTolerance, 2e-3 * scale) : 0.0;
    Judge judge{o, floor, 0, nullptr, 0.0, {}, {}, {}, {}, {}};
    judge.absTol = std::min(o.absTolerance, o.absTolerance * scale / 0.4);
    judge.settle = std::min(o.settleAmplitude, o.settleAmplitude * scale / 0.4);
    const bool pid = p.control == Control::PID && p.integralGain() > 0;
    // The map replaces the trajectory once the motion sticks in S1 only where it is the motion
    // exactly: the ideal formulation (the stuck mass does not move, so x_i fixes the next turn).
    // On the Karnopp band the mass creeps at the velocity it entered the band with, and the
    // paper's map (a restart at v = 0) is another cycle: the report follows the motion itself.
    const bool mapMode = pid && p.formulation == Formulation::Ideal;
    // Every attractor, whatever the start: the fixed points of the motion's section map. The
    // verdict rules consult it (a contraction towards 0 settles only where the map contracts).
    if (o.attractors && pid && p.Kp > 0 && p.Fs > 0 && !cancel.cancelled()) {
        AttractorScanOptions ao = defaultAttractorScanOptions(p);
        ao.simulation = o.simulation;
        ao.simulation.tEnd = returnTimeLimit(p);
        ao.simulation.recordSamples = false;
        // On the fixed step the scan runs on Dormand–Prince: the step's noise would cluster fixed
        // points, and a fixed step enters the band below alpha, not at the section's v = alpha.
        if (fixedStep) ao.simulation.integrator = Integrator::DormandPrince;
        ao.map = SectionMap::Motion;
        ao.threads = 1;
        ao.pointsPerDecade = o.attractorPointsPerDecade;
        ao.lowestFactor = o.attractorLowestFactor;
        ao.highestFactor = o.attractorHighestFactor;
        r.attractors = scanAttractors(p, ao, cancel);
        judge.scan = &*r.attractors;
    }
    judge.zero = p.Kp > 0 ? 1e-9 * p.Fs / p.Kp : 1e-12;

    SimulationOptions s = o.simulation;
    s.recordSamples = false;
    // The motion is watched with its samples (the last state tells a creep to rest): at most the
    // 2e7 samples of a run (validate), so a very small fixed step gets a shorter budget.
    s.tEnd = fixedStep ? std::min(o.maxTime, 1.9e7 * s.step) : o.maxTime;
    // On the event-located engines the step is only the sample spacing (and a bound on the
    // integrator's step): the search keeps just the last sample, so a coarse spacing will do.
    if (!fixedStep) s.step = std::max(s.step, o.maxTime / 200.0);

    // Phase 1: the motion from z0, watched on the section, its sticks followed to their end on
    // the closed form of the stuck motion (core/follow.h): the budget bounds the motion, not the
    // waiting of the integral term, so no finite stick reads as "settles".
    SectionRule rule{p};
    std::vector<Event> sectionEvents;
    Decision decision = Decision::Continue;
    bool toMap = false;
    State lastState = z0;
    SimulationOptions watch = s;
    watch.recordSamples = true;
    const SampleSink keepLast = [&](double, const State& z, double, double, Mode) { lastState = z; };
    // Under PD on the Karnopp band nothing breaks a creeping mass free but its own creep: when
    // the creep speeds at stick entry contract geometrically (five in a row, a steady ratio
    // below 1), the mass crawls to rest across E_PD ever more slowly (each dwell ~ 1/v): it
    // settles, although no stick is for good.
    const bool creepCanSettle = p.formulation == Formulation::KarnoppBand && !pid;
    std::vector<double> creep;
    bool creepSettles = false;
    const FollowResult f = followMotion(p, z0, watch, cancel, [&](const Event& e) {
        if (creepCanSettle && e.kind == EventKind::Stick) {
            creep.push_back(std::abs(e.z[2]));
            const std::size_t n = creep.size();
            if (n >= 5) {
                double lo = 1.0, hi = 0.0;
                bool falling = true;
                for (std::size_t k = n - 4; k < n && falling; ++k) {
                    const double ratio = creep[k - 1] > 0 ? creep[k] / creep[k - 1] : 1.0;
                    falling = ratio < 0.97;
                    lo = std::min(lo, ratio);
                    hi = std::max(hi, ratio);
                }
                if (falling && hi - lo <= 0.05) {
                    creepSettles = true;
                    return false;
                }
            }
        }
        if (!rule(e)) return true;
        sectionEvents.push_back(e);
        r.sections.push_back(e.z[1]);
        if (mapMode && e.kind == EventKind::Stick && e.z[1] > 0) {
            toMap = true;
            return false;
        }
        decision = judge(r.sections);
        return decision == Decision::Continue && static_cast<int>(r.sections.size()) < o.maxCycles;
    }, keepLast);
    const Trajectory& tr = f.last;
    bool stuckForGood = f.stuckForGood || tr.stopReason == StopReason::Settled;
    const bool stuckNow = f.endedStuck;
    const State stuckState = f.stuckState;
    const double lastStuckAt = f.stuckAt;
    const double longStick = f.longStick;
    const double tStop = f.endTime;
    const double lastEventAt = tr.events.empty() ? -1.0 : tStop - (tr.tStop - tr.events.back().t);
    r.stopReason = stuckForGood ? StopReason::Settled : f.stopReason;
    r.timeSimulated = tStop;
    if (tr.stopReason == StopReason::Cancelled || cancel.cancelled()) {
        r.cancelled = true;
        return r;
    }

    double fixedPoint = kNaN;
    bool mapRule = false;
    Event start;
    if (toMap) {
        // Phase 2: turns on the map x_i -> x_{i+1} (core/iteration_map.h), each with the time
        // limit of the budget for its motion (mapNext follows its sticks to their end).
        mapRule = true;
        double x = r.sections.back();
        decision = judge(r.sections);
        int retryAfter = 0;
        SimulationOptions ms = s;
        ms.tEnd = o.maxTime;
        while (decision == Decision::Continue && static_cast<int>(r.sections.size()) < o.maxCycles) {
            if (cancel.cancelled()) { r.cancelled = true; return r; }
            const MapStep step = mapNext(p, x, ms, cancel);
            r.stopReason = step.stopReason;
            if (!step.returned) {
                if (step.stopReason == StopReason::Settled) stuckForGood = true;
                break;
            }
            r.timeSimulated += step.time;
            x = step.next;
            r.sections.push_back(x);
            decision = judge(r.sections);
            if (decision != Decision::Continue || !o.accelerate || !judge.limit || --retryAfter > 0) continue;
            // Steffensen from the Aitken limit of the last three turns.
            double xs = *judge.limit;
            for (int k = 0; k < 8 && !cancel.cancelled(); ++k) {
                const MapStep a = mapNext(p, xs, ms, cancel);
                if (!a.returned) break;
                if (std::abs(a.next - xs) <= judge.tol(xs)) {
                    fixedPoint = xs;
                    break;
                }
                const MapStep b = mapNext(p, a.next, ms, cancel);
                if (!b.returned) break;
                const double denominator = b.next - 2 * a.next + xs;
                if (denominator == 0) break;
                const double next = xs - (a.next - xs) * (a.next - xs) / denominator;
                if (!std::isfinite(next) || next <= 0) break;
                xs = next;
            }
            if (std::isfinite(fixedPoint)) {
                const std::optional<double> slope = mapSlope(p, fixedPoint, ms, cancel);
                if (slope && std::abs(*slope) < 1.0) {
                    r.multiplier = slope;
                    judge.period = 1;
                    decision = std::abs(fixedPoint) <= judge.settle && judge.settleAllowed(fixedPoint) ? Decision::Settles
                                                                                                      : Decision::Converged;
                    const double d0 = std::abs(r.sections.back() - fixedPoint);
                    const double rate = std::abs(*slope);
                    const int more = (d0 > judge.tol(fixedPoint) && rate > 0)
                                         ? static_cast<int>(std::ceil(std::log(judge.tol(fixedPoint) / d0) / std::log(rate)))
                                         : 0;
                    r.cyclesToConverge = static_cast<int>(r.sections.size()) + std::max(0, more);
                    break;
                }
                fixedPoint = kNaN;  // an unstable fixed point: the motion does not go there
            }
            retryAfter = 4;
        }
        if (decision == Decision::Converged && !std::isfinite(fixedPoint)) fixedPoint = r.sections.back();
    }
    bool extrapolated = false;
    // Extrapolated only a little way (1 % of the limit): the period is measured on the last turn.
    if (decision == Decision::Continue && judge.agreedLimit && !isFailure(r.stopReason) && !stuckForGood &&
        !r.sections.empty() && std::abs(*judge.agreedLimit - r.sections.back()) <= 0.01 * std::abs(*judge.agreedLimit) &&
        r.stopReason != StopReason::Diverged && !sectionEvents.empty() && !mapRule) {
        // The budget ran out during a steady geometric convergence: the cycle is its limit.
        decision = Decision::Converged;
        judge.period = 1;
        fixedPoint = *judge.agreedLimit;
        extrapolated = true;
    }
    if (decision == Decision::Continue && stuckForGood) decision = Decision::Settles;
    if (creepSettles) decision = Decision::Settles;

    // The verdict.
    if (cancel.cancelled()) { r.cancelled = true; return r; }
    const std::string equilibrium = p.control == Control::PD ? "E_PD" : "E_PID";
    switch (decision) {
    case Decision::Converged: {
        r.verdict = CycleVerdict::LimitCycle;
        r.sectionPeriod = judge.period;
        r.amplitude = std::isfinite(fixedPoint) ? fixedPoint : r.sections.back();
        if (r.cyclesToConverge == 0) {
            const double t = judge.tol(r.amplitude);
            int n = static_cast<int>(r.sections.size());
            while (n > 1 && std::abs(r.sections[static_cast<std::size_t>(n - 2)] - r.amplitude) <= t) --n;
            r.cyclesToConverge = n;
        }
        if (mapRule) {
            // Find the stick entry of the cycle: one turn on from the break-free at the fixed point.
            SimulationOptions ps = s;
            Event entry;
            bool found = false;
            bool left = false;
            followMotion(p, mapStartState(p, r.amplitude), ps, cancel, [&](const Event& e) {
                if (e.kind == EventKind::BreakFree) left = true;
                if (e.kind == EventKind::Stick && e.z[1] > 0 && (left || e.t > 0)) {
                    entry = e;
                    found = true;
                    return false;
                }
                return true;
            });
            if (!found) { r.verdict = CycleVerdict::Undecided; r.reason = "the cycle's stick entry was not found"; return r; }
            start = entry;
            // The period in closed form: the slip from break-free to this entry and the dwell
            // in S1 until the next break-free (t_sf); measurePeriod then runs long enough.
            const double dwell = stickEndTime(p, entry.z);
            if (std::isfinite(dwell)) r.period = entry.t + dwell;
        } else {
            start = sectionEvents.back();
            r.period = sectionEvents.back().t - sectionEvents[sectionEvents.size() - 1 - static_cast<std::size_t>(judge.period)].t;
        }
        measurePeriod(p, o, start, mapRule ? 1 : judge.period, mapRule, r, cancel);
        if (o.multiplier && !r.multiplier) {
            if (mapRule && judge.period == 1)
                r.multiplier = mapSlope(p, r.amplitude, s, cancel);
            else if (pid && !mapRule && judge.period == 1 && start.kind == EventKind::Stick && start.z[1] > 0 &&
                     p.formulation == Formulation::KarnoppBand) {
                // The motion's own return map (break-free from the creep in S1).
                Event breakFree;
                bool found = false;
                SimulationOptions ps = s;
                followMotion(p, start.z, ps, cancel, [&](const Event& e) {
                    if (e.kind == EventKind::BreakFree && e.z[1] > 0) { breakFree = e; found = true; return false; }
                    return true;
                });
                if (found) r.multiplier = sectionSlope(p, SectionMap::Motion, breakFree.z[1], s, cancel);
            }
            if (!r.multiplier && judge.ratio) r.multiplier = judge.ratio;
        }
        if (!(r.period > 0)) {
            r.verdict = CycleVerdict::Undecided;
            r.reason = "the sections converge (x = " + fmt(r.amplitude, 6) + " m), but one period could not be "
                       "followed to its end";
            break;
        }
        r.sticks = r.sticksPositive || r.sticksNegative || start.kind == EventKind::Stick;
        const bool measured = r.sticksPositive || r.sticksNegative || r.dwellPositive + r.slipNegative > 0 || r.peakV > 0;
        // Step noise: a "cycle" of a few fixed steps, or one whose section lies on the wrong side
        // (the end of positive motion at x <= 0), is the integrator's, not the motion's.
        const double h = o.simulation.step;
        if (fixedStep && (r.period < kNoiseSteps * h || r.amplitude <= 0)) {
            r.verdict = CycleVerdict::Undecided;
            r.stepNoise = true;
            r.reason = "step noise, not a limit cycle: the fixed step repeats a pattern of period " + fmt(r.period, 3) +
                       " s (" + fmt(r.period / h, 3) + " steps of h = " + fmt(h, 3) + " s) at x = " + fmt(r.amplitude, 3) +
                       " m; a smaller step or the Dormand–Prince integrator resolves the motion";
            break;
        }
        r.reason = "converged to a periodic orbit after " + std::to_string(r.cyclesToConverge) +
                   " turns: x = " + fmt(r.amplitude, 6) + " m at the section, period " + fmt(r.period) + " s";
        if (extrapolated)
            r.reason = "converges geometrically to a periodic orbit: x = " + fmt(r.amplitude, 6) +
                       " m at the section (the limit of the sections, " + fmt(std::abs(r.amplitude - r.sections.back()), 2) +
                       " m from the last of " + std::to_string(r.sections.size()) + " turns), period " + fmt(r.period) + " s";
        if (!measured)
            r.reason += " (one period is longer than a run may record: its dwell and slip times are not measured)";
        if (!r.sticks)
            r.reason += "; it never sticks: the velocity touches zero only at the reversals (a periodic motion "
                        "without a sticking interval)";
        break;
    }
    case Decision::Settles:
        r.verdict = CycleVerdict::Settles;
        r.reason = creepSettles
                       ? "the mass crawls to rest: on the Karnopp band it creeps across E_PD at speeds that shrink "
                         "geometrically (" + fmt(creep[creep.size() - 3], 3) + ", " + fmt(creep[creep.size() - 2], 3) + ", " +
                             fmt(creep.back(), 3) + " m/s at successive sticks), each stick lasting longer"
                   : stuckForGood
                       ? "the mass sticks for good in an equilibrium set (" + equilibrium + ") at t = " + fmt(lastStuckAt) +
                             " s, x = " + fmt(stuckState[1]) + " m"
                   : !r.sections.empty() && std::abs(r.sections.back()) <= judge.zero
                       ? "the motion sticks at x = " + fmt(r.sections.back(), 3) + " m, zero to rounding: it lands in " + equilibrium
                       : "the section amplitude contracts to 0 (x_n -> 0): the motion comes to rest in " + equilibrium;
        break;
    case Decision::Unstable:
        r.verdict = CycleVerdict::Unstable;
        r.growthRatio = judge.growth;
        r.reason = "the oscillation grows (successive amplitude differences grow by a factor " +
                   fmt(judge.growth.value_or(kNaN), 3) + " per turn)";
        break;
    case Decision::Continue:
        if (r.stopReason == StopReason::Diverged) {
            r.verdict = CycleVerdict::Unstable;
            r.reason = "the motion diverged: " + describeStop(tr);
        } else if (r.stopReason == StopReason::Settled) {
            r.verdict = CycleVerdict::Settles;
            r.reason = "the mass sticks for good in an equilibrium set (" + equilibrium + ")" +
                       (lastStuckAt >= 0 ? " at t = " + fmt(lastStuckAt) + " s, x = " + fmt(stuckState[1]) + " m" : std::string());
        } else if (longStick > 0) {
            r.verdict = CycleVerdict::Undecided;
            r.reason = "the mass sticks at t = " + fmt(lastStuckAt) + " s and breaks free only " + fmt(longStick, 3) +
                       " s later (longer than " + fmt(kLongestStick, 3) + " s is not followed)";
        } else if (!mapRule && tr.stopReason == StopReason::EndTime && !stuckNow && std::abs(lastState[2]) <= 1e-6 &&
                   std::abs(p.controlForce(lastState)) <= p.Fs && (lastEventAt < 0 || tStop - lastEventAt >= 0.5 * s.tEnd)) {
            r.verdict = CycleVerdict::Settles;
            r.reason = "the motion creeps to rest without sticking (|v| = " + fmt(std::abs(lastState[2]), 2) +
                       " m/s at " + fmt(tStop) + " s, |u| <= F_s)";
        } else if (growingAtEnd(r.sections) && r.attractors && [&] {
                       for (const Attractor& a : r.attractors->attractors)
                           if (a.kind == AttractorKind::Cycle && a.amplitude > r.sections.back()) return true;
                       return false;
                   }()) {
            r.verdict = CycleVerdict::Undecided;
            r.reason = "the sections still grow when the budget of " + fmt(s.tEnd) + " s and " +
                       std::to_string(o.maxCycles) + " turns runs out (x_n = " + fmt(r.sections.back()) +
                       " m), towards a stable cycle of the section map above it";
        } else if (growingAtEnd(r.sections)) {
            r.verdict = CycleVerdict::Unstable;
            r.reason = "the oscillation still grows when the budget of " + fmt(s.tEnd) + " s and " +
                       std::to_string(o.maxCycles) + " turns runs out (x_n = " + fmt(r.sections.back()) + " m)";
        } else if (isFailure(r.stopReason)) {
            r.verdict = CycleVerdict::Undecided;
            r.reason = "the run stopped: " + stopSentence(r.stopReason);
        } else {
            r.verdict = CycleVerdict::Undecided;
            r.reason = "no verdict within " + fmt(s.tEnd) + " s of motion and " + std::to_string(o.maxCycles) +
                       " turns (" + std::to_string(r.sections.size()) + " section points)";
        }
        break;
    }

    // The attractors are those of the section map plus what the motion from this start reached:
    // a first slip can slide into E_PID, or reach a cycle, where no stick in S1 leads.
    if (r.attractors && !r.cancelled) {
        AttractorScan& a = *r.attractors;
        const auto has = [&](AttractorKind k) {
            return std::any_of(a.attractors.begin(), a.attractors.end(), [&](const Attractor& at) {
                // The fixed step's cycle differs from the event-located scan's by its band error.
                // On the fixed step the cycle differs from the event-located scan's by the step's
                // band error (a few per cent at h = 1e-3): any stable cycle of the scan is it.
                const double same = 0.02 * std::abs(r.amplitude) + judge.tol(r.amplitude);
                return at.kind == k &&
                       (k != AttractorKind::Cycle || fixedStep || std::abs(at.amplitude - r.amplitude) <= same);
            });
        };
        Attractor reached;
        reached.fromStartOnly = true;
        bool add = false;
        if (r.verdict == CycleVerdict::Settles && !has(AttractorKind::Rest)) {
            reached.kind = AttractorKind::Rest;
            add = true;
        } else if (r.verdict == CycleVerdict::LimitCycle && r.sticks && !has(AttractorKind::Cycle)) {
            reached.kind = AttractorKind::Cycle;
            reached.amplitude = reached.x = r.amplitude;
            add = true;
        } else if (r.verdict == CycleVerdict::Unstable && !has(AttractorKind::Growth)) {
            reached.kind = AttractorKind::Growth;
            add = true;
        }
        if (add) a.attractors.push_back(reached);
        if (a.multistable()) r.reason += "; coexisting attractors: " + a.summary();
    }
    return r;
}

BandOriginOptions defaultBandOriginOptions(const Parameters& p) {
    BandOriginOptions o;
    o.cycle = defaultCycleOptions(p);
    o.cycle.maxTime = 1e5;  // a small cycle sticks for long: the dwell grows like 1/x
    o.cycle.recordPeriod = false;
    o.cycle.multiplier = false;
    return o;
}

BandOrigin bandOrigin(const Parameters& p, const State& z0, const BandOriginOptions& o,
                      const CancelToken& cancel) {
    BandOrigin out;
    CycleOptions co = o.cycle;
    co.simulation.integrator = p.law == SlipLaw::Exponential ? Integrator::DormandPrince : Integrator::Exact;
    co.recordPeriod = false;
    co.multiplier = false;
    co.attractors = false;
    co.accelerate = true;

    Parameters ideal = p;
    ideal.formulation = Formulation::Ideal;
    const CycleReport ir = limitCycle(ideal, z0, co, cancel);
    out.ideal = {0.0, ir.verdict, ir.amplitude, ir.period};

    const double factor = std::pow(10.0, 1.0 / std::max(1, o.stepsPerDecade));
    State z = z0;
    // The first point is p.alpha itself, also when it lies below alphaMin.
    for (double alpha = p.alpha; out.sweep.empty() || alpha >= o.alphaMin * (1 - 1e-9); alpha /= factor) {
        if (cancel.cancelled()) { out.cancelled = true; return out; }
        Parameters q = p;
        q.alpha = alpha;
        const CycleReport r = limitCycle(q, z, co, cancel);
        out.sweep.push_back({alpha, r.verdict, r.amplitude, r.period});
        if (r.verdict != CycleVerdict::LimitCycle) break;
        z = r.sectionState;
        if (ir.verdict == CycleVerdict::LimitCycle &&
            std::abs(r.amplitude - ir.amplitude) <= o.reachedIdeal * std::abs(ir.amplitude))
            break;
        if (ir.verdict != CycleVerdict::LimitCycle && r.amplitude <= o.vanished * out.sweep.front().amplitude)
            break;
    }
    if (cancel.cancelled()) { out.cancelled = true; return out; }

    const AlphaPoint& first = out.sweep.front();
    const AlphaPoint& last = out.sweep.back();
    const auto at = [](const AlphaPoint& a) {
        return "x = " + fmt(a.amplitude) + " m at α = " + fmt(a.alpha, 3) + " m/s";
    };
    if (first.verdict != CycleVerdict::LimitCycle) {
        out.origin = CycleOrigin::NoCycle;
        out.summary = "no cycle: the Karnopp band " + std::string(name(first.verdict)) + " at α = " + fmt(first.alpha, 3) + " m/s";
        return out;
    }
    if (ir.verdict == CycleVerdict::LimitCycle) {
        const double d0 = std::abs(first.amplitude - ir.amplitude) / ir.amplitude;
        const double d1 = last.verdict == CycleVerdict::LimitCycle ? std::abs(last.amplitude - ir.amplitude) / ir.amplitude
                                                                  : std::numeric_limits<double>::infinity();
        if (d1 <= o.reachedIdeal || (d1 < 0.1 && d1 < 0.5 * d0)) {
            out.origin = CycleOrigin::Physical;
            out.summary = "physical: the band's cycle (" + at(first) + ") converges to the ideal model's x = " +
                          fmt(ir.amplitude) + " m as α -> 0 (" + at(last) + ", " + fmt(100 * d1, 2) + " % away)";
        } else {
            out.origin = CycleOrigin::Undetermined;
            const std::string trend = d1 < d0 ? " m, and the band's cycle approaches it, but not within the sweep ("
                                              : " m, but the band's cycle does not approach it (";
            out.summary = "undetermined: the ideal model cycles at x = " + fmt(ir.amplitude) + trend + at(first) + "; " +
                          (last.verdict == CycleVerdict::LimitCycle ? at(last) : std::string(name(last.verdict)) + " at α = " + fmt(last.alpha, 3) + " m/s") + ")";
        }
        return out;
    }
    const std::string idealWords = "the ideal model " + std::string(name(ir.verdict));
    if (last.verdict == CycleVerdict::Settles) {
        out.origin = CycleOrigin::BandArtefact;
        out.summary = "the band's: " + idealWords + ", and the band's cycle (" + at(first) + ") vanishes at α = " +
                      fmt(last.alpha, 3) + " m/s";
    } else if (last.verdict == CycleVerdict::LimitCycle && last.amplitude <= o.vanished * first.amplitude) {
        out.origin = CycleOrigin::BandArtefact;
        out.summary = "the band's: " + idealWords + ", and the band's cycle shrinks with α (" + at(first) + ", " +
                      at(last) + ")";
    } else {
        out.origin = CycleOrigin::Undetermined;
        out.summary = "undetermined: " + idealWords + ", but the band's cycle persists down to α = " + fmt(last.alpha, 3) +
                      " m/s (" + at(first) + ", " + at(last) + ")";
    }
    return out;
}

}  // namespace stickslip
