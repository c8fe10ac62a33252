#include "core/rk4_karnopp.h"

#include "core/friction.h"

#include <cmath>

namespace stickslip::detail {
namespace {

// Slip laws as small function objects so that the RK4 loop is compiled once per law with the
// law inlined (no switch in the hot path).
struct CoulombLaw {
    double Fs, b;
    double positive(double v) const { return Fs + b * v; }
};
struct StictionLaw {
    double Fk, b;
    double positive(double v) const { return Fk + b * v; }
};
struct ExponentialLaw {
    double Fk, dF, invV0, b;
    double positive(double v) const { return Fk + dF * std::exp(-v * invV0) + b * v; }
};

struct Loop {
    double Ki, Kp, Kd, invM, Fs, alpha;
};

// Eqs. (2), (3): z' = (x, v, (u - F_d)/m); returns F_d in *friction.
template <class Law>
inline void derivative(const Loop& c, const Law& law, double y, double x, double v, double& dv,
                       double& friction, double& u) {
    u = -c.Ki * y - c.Kp * x - c.Kd * v;
    if (v > c.alpha)
        friction = law.positive(v);
    else if (v < -c.alpha)
        friction = -law.positive(-v);
    else
        friction = u > c.Fs ? c.Fs : (u < -c.Fs ? -c.Fs : u);  // eq. (4)
    dv = (u - friction) * c.invM;
}

inline Mode modeOf(const Loop& c, double v, double u) {
    if (v > c.alpha) return Mode::SlipPositive;
    if (v < -c.alpha) return Mode::SlipNegative;
    if (std::abs(u) <= c.Fs) return Mode::Stick;
    return u > 0 ? Mode::SlipPositive : Mode::SlipNegative;
}

template <class Law>
Trajectory run(const Parameters& p, const Law& law, const State& z0, const SimulationOptions& o,
               const CancelToken& cancel, const EventObserver& observer, const SampleSink& sink) {
    const Loop c{p.integralGain(), p.Kp, p.Kd, 1.0 / p.m, p.Fs, p.alpha};
    const double h = o.step;
    const long n = std::max<long>(1, static_cast<long>(std::ceil(o.tEnd / h - 1e-9)));
    const double bound = o.divergenceBound;

    Trajectory tr;
    tr.integrator = Integrator::RK4;
    const bool store = o.recordSamples && !sink;
    const bool stream = o.recordSamples && sink;
    if (store) tr.reserve(static_cast<std::size_t>(std::min<long>(n, 2000000)) + 1);

    double y = z0[0], x = z0[1], v = z0[2];
    double dv, f, u;
    derivative(c, law, y, x, v, dv, f, u);
    Mode mode = modeOf(c, v, u);
    if (store) tr.append(0.0, z0, f, u, mode);
    if (stream) sink(0.0, z0, f, u, mode);

    int sign = v > 0 ? 1 : (v < 0 ? -1 : 0);
    bool stuckSinceSign = mode == Mode::Stick;
    auto emit = [&](double t, EventKind kind) {
        tr.events.push_back({t, kind, State(y, x, v)});
        if (observer && !observer(tr.events.back())) {
            tr.stopReason = StopReason::Observer;
            return false;
        }
        if (static_cast<long>(tr.events.size()) > o.maxEvents) {
            tr.stopReason = StopReason::EventLimit;
            return false;
        }
        return true;
    };

    for (long k = 1; k <= n; ++k) {
        if ((k & 4095) == 0 && cancel.cancelled()) {
            tr.stopReason = StopReason::Cancelled;
            break;
        }
        const double t = k == n ? o.tEnd : k * h;
        const double hk = t - (k - 1) * h;
        // Classical RK4 on (y, x, v): y' = x, x' = v, v' = (u - F_d)/m.
        double dv1, dv2, dv3, dv4, ftmp, utmp;
        derivative(c, law, y, x, v, dv1, ftmp, utmp);
        const double y2 = y + 0.5 * hk * x, x2 = x + 0.5 * hk * v, v2 = v + 0.5 * hk * dv1;
        derivative(c, law, y2, x2, v2, dv2, ftmp, utmp);
        const double y3 = y + 0.5 * hk * x2, x3 = x + 0.5 * hk * v2, v3 = v + 0.5 * hk * dv2;
        derivative(c, law, y3, x3, v3, dv3, ftmp, utmp);
        const double y4 = y + hk * x3, x4 = x + hk * v3, v4 = v + hk * dv3;
        derivative(c, law, y4, x4, v4, dv4, ftmp, utmp);
        y += hk / 6.0 * (x + 2.0 * x2 + 2.0 * x3 + x4);
        x += hk / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        v += hk / 6.0 * (dv1 + 2.0 * dv2 + 2.0 * dv3 + dv4);
        ++tr.steps;

        derivative(c, law, y, x, v, dv, f, u);
        const Mode next = modeOf(c, v, u);
        if (store) tr.append(t, State(y, x, v), f, u, next);
        if (stream) sink(t, State(y, x, v), f, u, next);

        if (!(std::abs(y) <= bound && std::abs(x) <= bound && std::abs(v) <= bound)) {
            tr.stopReason = StopReason::Diverged;
            break;
        }
        bool go = true;
        if (next == Mode::Stick && mode != Mode::Stick) {
            stuckSinceSign = true;
            go = emit(t, EventKind::Stick);
        } else if (next != Mode::Stick && mode == Mode::Stick) {
            go = emit(t, EventKind::BreakFree);
        }
        const int s = v > 0 ? 1 : (v < 0 ? -1 : 0);
        if (go && s != 0 && s != sign) {
            if (sign != 0 && !stuckSinceSign && next != Mode::Stick)
                go = emit(t, EventKind::Reversal);
            sign = s;
            stuckSinceSign = next == Mode::Stick;
        }
        mode = next;
        if (!go) break;
    }
    return tr;
}

}  // namespace

Trajectory simulateKarnoppRK4(const Parameters& p, const State& z0, const SimulationOptions& o,
                              const CancelToken& cancel, const EventObserver& observer, const SampleSink& sink) {
    switch (p.law) {
    case SlipLaw::Coulomb: return run(p, CoulombLaw{p.Fs, p.b}, z0, o, cancel, observer, sink);
    case SlipLaw::Stiction: return run(p, StictionLaw{p.Fk, p.b}, z0, o, cancel, observer, sink);
    case SlipLaw::Exponential:
        return run(p, ExponentialLaw{p.Fk, p.Fs - p.Fk, 1.0 / p.v0, p.b}, z0, o, cancel, observer, sink);
    }
    return {};
}

}  // namespace stickslip::detail
