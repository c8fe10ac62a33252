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
    }
    return "";
}

std::string describeStop(const Trajectory& tr) {
    char line[200];
    const double tLast = tr.t.empty() ? 0.0 : tr.t.back();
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
        std::snprintf(line, sizeof line, "diverged: the state left the bound at t = %.6g s",
                      tLast);
        break;
    case StopReason::EventLimit:
        std::snprintf(line, sizeof line,
                      "event limit: %zu mode switches by t = %.6g s (chattering)",
                      tr.events.size(), tLast);
        break;
    case StopReason::Cancelled:
        std::snprintf(line, sizeof line, "cancelled at t = %.6g s", tLast);
        break;
    case StopReason::Observer:
        std::snprintf(line, sizeof line, "stopped at t = %.6g s", tLast);
        break;
    }
    return line;
}

}  // namespace stickslip
