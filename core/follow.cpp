#include "core/follow.h"

#include "core/geometry.h"

#include <algorithm>
#include <cmath>

namespace stickslip {

FollowResult followMotion(const Parameters& p, const State& z0, const SimulationOptions& options,
                          const CancelToken& cancel, const EventObserver& observer, const SampleSink& sink) {
    FollowResult f;
    const bool fixedStep = resolveIntegrator(p, options.integrator) == Integrator::RK4;
    bool stuck = isStuck(p, z0);
    if (stuck) {
        f.stuckState = z0;
        f.stuckAt = 0.0;
    }
    double offset = 0.0;  // s: the start of the current run since the start of the motion
    State z = z0;
    f.endState = z0;
    // A start that is already stuck has no stick event: its stick is followed here.
    if (stuck) {
        // (A start on the border of the band, a section state, may read as never ending to
        // rounding: the engine decides those, and a stick for good, itself.)
        const double dwell = stickEndTime(p, z0);
        if (std::isfinite(dwell) && dwell > kJumpDwell * options.tEnd && dwell <= kLongestStick) {
            const double lead = 1e-12 * dwell;
            z = stuckStateAt(z0, dwell - lead);
            offset = dwell - lead;
            f.jumped += dwell;
            f.stuckState = z;
            f.stuckAt = offset;
        }
    }
    // The state at the end: from the samples; where the caller records none, one sample per run
    // on the event-located engines (their step is not bound by the sample spacing).
    const bool ownSamples = !options.recordSamples && !fixedStep;
    for (;; ++f.runs) {
        SimulationOptions o = options;
        o.tEnd = f.runs == 0 ? options.tEnd : std::max(options.tEnd - f.motionTime, 0.25 * options.tEnd);
        if (ownSamples) {
            o.recordSamples = true;
            o.step = o.tEnd;
        }
        double jumpDwell = -1.0;  // set when the run stopped at a stick to follow it
        bool observerStopped = false;
        const SampleSink shifted = [&](double t, const State& s, double fd, double u, Mode m) {
            f.endState = s;
            if (sink && !ownSamples) sink(offset + t, s, fd, u, m);
        };
        f.last = simulate(p, z, o, cancel, [&](const Event& local) {
            Event e = local;
            e.t += offset;
            if (e.kind == EventKind::Stick) {
                stuck = true;
                f.stuckState = local.z;
                f.stuckAt = e.t;
            } else if (e.kind == EventKind::BreakFree) {
                stuck = false;
                f.stuckAt = -1.0;
            }
            if (observer && !observer(e)) {
                observerStopped = true;
                return false;
            }
            if (e.kind == EventKind::Stick && !fixedStep) {
                const double dwell = stickEndTime(p, local.z);
                if (!std::isfinite(dwell)) {
                    f.stuckForGood = true;
                    return false;
                }
                if (dwell > kJumpDwell * options.tEnd) {
                    jumpDwell = dwell;
                    return false;
                }
            }
            return true;
        }, shifted);
        const double runTime = f.last.tStop > 0 ? f.last.tStop
                               : f.last.stopReason == StopReason::EndTime ? o.tEnd
                               : f.last.events.empty() ? 0.0 : f.last.events.back().t;
        f.stopReason = f.last.stopReason;
        if (observerStopped) {
            f.stoppedByObserver = true;
            f.motionTime += runTime;
            f.endTime = offset + runTime;
            break;
        }
        if (f.stuckForGood) {
            f.stopReason = StopReason::Settled;
            f.motionTime += runTime;
            f.endTime = offset + runTime;
            break;
        }
        double dwell = jumpDwell;
        double stickLocal = 0.0;  // when the stick began in this run
        if (dwell >= 0) {
            stickLocal = f.stuckAt - offset;
            f.motionTime += stickLocal;
        } else {
            f.motionTime += runTime;
            if (f.last.stopReason != StopReason::EndTime || !stuck || cancel.cancelled()) {
                f.endTime = offset + runTime;
                break;
            }
            // Stuck at the end of the budget (RK4; or a stick shorter than kJumpDwell that the
            // budget cut): follow it on its closed form.
            dwell = stickEndTime(p, f.stuckState);
            stickLocal = f.stuckAt - offset;
            if (!std::isfinite(dwell)) {
                f.stuckForGood = true;
                f.stopReason = StopReason::Settled;
                f.endTime = offset + runTime;
                break;
            }
        }
        if (dwell > kLongestStick || f.runs >= kMaxStickJumps) {
            f.longStick = dwell > kLongestStick ? dwell : 0.0;
            f.endTime = offset + runTime;
            f.stopReason = StopReason::EndTime;
            break;
        }
        // The stick's state at entry was f.stuckState at local time stickLocal.
        const double lead = 1e-12 * dwell;
        f.jumped += dwell;
        z = stuckStateAt(f.stuckState, dwell - lead);
        offset += stickLocal + dwell - lead;
        f.stuckState = z;
        f.stuckAt = offset;
        stuck = true;
    }
    f.endedStuck = stuck || f.stuckForGood;
    f.rests = !f.endedStuck && !f.stoppedByObserver && f.stopReason == StopReason::EndTime &&
              p.control == Control::PID && atRestInEquilibrium(p, f.endState);
    return f;
}

bool atRestInEquilibrium(const Parameters& p, const State& z) {
    const double scale = p.Kp > 0 ? p.Fs / p.Kp : 1.0;
    return std::abs(z[1]) <= kRestTolerance * scale && std::abs(z[2]) <= kRestTolerance * scale &&
           std::abs(p.controlForce(z)) <= p.Fs;
}

}  // namespace stickslip
