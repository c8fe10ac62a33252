#include "core/trajectory.h"

#include <cmath>
#include <cstdio>

namespace stickslip {

void Trajectory::reserve(std::size_t n) {
    t.reserve(n); y.reserve(n); x.reserve(n); v.reserve(n);
    friction.reserve(n); u.reserve(n); mode.reserve(n);
}

std::string_view name(Mode m) {
    switch (m) {
    case Mode::Stick: return "stick";
    case Mode::SlipPositive: return "slip+";
    case Mode::SlipNegative: return "slip-";
    }
    return "";
}

std::string_view name(EventKind k) {
    switch (k) {
    case EventKind::Stick: return "stick";
    case EventKind::BreakFree: return "breakfree";
    case EventKind::Reversal: return "reversal";
    }
    return "";
}

std::string_view name(StopReason r) {
    switch (r) {
    case StopReason::EndTime: return "end time";
    case StopReason::Settled: return "settled";
    case StopReason::Diverged: return "diverged";
    case StopReason::EventLimit: return "event limit";
    case StopReason::Cancelled: return "cancelled";
    case StopReason::Observer: return "stopped by observer";
    case StopReason::NonFinite: return "non-finite";
    case StopReason::StepUnderflow: return "step underflow";
    }
    return "";
}

bool isFailure(StopReason r) {
    return r == StopReason::Diverged || r == StopReason::EventLimit ||
           r == StopReason::NonFinite || r == StopReason::StepUnderflow;
}

std::string describeStop(const Trajectory& tr) {
    char line[240];
    // tStop is set by every integrator; the last sample is the fallback of a hand-made result.
    const double tLast = tr.tStop > 0 || tr.t.empty() ? tr.tStop : tr.t.back();
    switch (tr.stopReason) {
    case StopReason::EndTime:
        std::snprintf(line, sizeof line, "end time reached at t = %.6g s (%zu events)", tLast,
                      tr.events.size());
        break;
    case StopReason::Settled:
        std::snprintf(line, sizeof line,
                      "settled: stuck for good in the equilibrium set from t = %.6g s",
                      tr.events.empty() ? tLast : tr.events.back().t);
        break;
    case StopReason::Diverged:
        std::snprintf(line, sizeof line,
                      "diverged: |y|, |x| or |v| exceeded the bound at t = %.6g s", tLast);
        break;
    case StopReason::EventLimit:
        std::snprintf(line, sizeof line,
                      "event limit: %zu events by t = %.6g s (chattering)", tr.events.size(),
                      tLast);
        break;
    case StopReason::Cancelled:
        std::snprintf(line, sizeof line, "cancelled at t = %.6g s", tLast);
        break;
    case StopReason::Observer:
        std::snprintf(line, sizeof line, "stopped at t = %.6g s", tLast);
        break;
    case StopReason::NonFinite:
        std::snprintf(line, sizeof line,
                      "numerical failure: a NaN or infinity appeared at t = %.6g s", tLast);
        break;
    case StopReason::StepUnderflow:
        std::snprintf(line, sizeof line,
                      "step size underflow at t = %.6g s: the error tolerance cannot be met",
                      tLast);
        break;
    }
    std::string text = line;
    for (const std::string& w : tr.warnings) text += "; warning: " + w;
    return text;
}

}  // namespace stickslip
