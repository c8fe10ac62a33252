#include "core/playback.h"

#include <algorithm>

namespace stickslip {

std::optional<PlaybackSample> sampleAt(const Trajectory& tr, double t) {
    const std::size_t n = tr.size();
    if (n == 0) return std::nullopt;
    PlaybackSample s;
    if (!(t > tr.t.front())) t = tr.t.front();  // also a NaN time
    if (t >= tr.t.back()) t = tr.t.back();
    // The last sample at or before t.
    const auto it = std::upper_bound(tr.t.begin(), tr.t.end(), t);
    const std::size_t i = it == tr.t.begin() ? 0 : std::size_t(it - tr.t.begin()) - 1;
    const std::size_t j = std::min(i + 1, n - 1);
    const double span = tr.t[j] - tr.t[i];
    const double w = span > 0.0 ? (t - tr.t[i]) / span : 0.0;
    auto lerp = [w](double a, double b) { return a + w * (b - a); };
    s.t = t;
    s.z = State(lerp(tr.y[i], tr.y[j]), lerp(tr.x[i], tr.x[j]), lerp(tr.v[i], tr.v[j]));
    s.u = lerp(tr.u[i], tr.u[j]);
    s.friction = lerp(tr.friction[i], tr.friction[j]);
    s.mode = tr.mode[i];
    s.index = i;
    return s;
}

LoopSignals loopSignals(const Parameters& p, const PlaybackSample& s) {
    LoopSignals l;
    l.x = s.z[1];
    l.v = s.z[2];
    l.error = -l.x;
    l.integral = -s.z[0];
    l.errorRate = -l.v;
    l.proportional = p.Kp * l.error;
    l.integralTerm = p.integralGain() * l.integral;
    l.derivative = p.Kd * l.errorRate;
    l.u = s.u;  // the recorded control force: eq. (1), the sum of the three terms
    l.friction = s.friction;
    l.net = l.u - l.friction;
    return l;
}

std::optional<CurrentStick> currentStick(const Trajectory& tr, double t) {
    std::optional<CurrentStick> found;
    for (const Event& e : tr.events) {
        if (e.kind != EventKind::Stick || !(e.z[1] > 0.0)) continue;
        if (e.t <= t) {
            found = CurrentStick{e.t, e.z[1], std::nullopt};
        } else {
            if (found) found->next = e.z[1];
            break;
        }
    }
    return found;
}

}  // namespace stickslip
