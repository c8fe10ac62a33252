#include "core/rk4_karnopp.h"

#include "core/friction.h"

#include <cmath>
#include <limits>

// The stages of a step form one chain of dependent operations; the compiler keeps them in
// registers and interleaves the independent work only when the stage code is inlined.
#if defined(__GNUC__)
#define STICKSLIP_RK4_INLINE inline __attribute__((always_inline))
#else
#define STICKSLIP_RK4_INLINE inline
#endif

namespace stickslip::detail {
namespace {

// The slip friction of one RK4 stage at the speed s = |v| > alpha, as its part linear in s and its
// exponential part (F_s - F_k) exp(-s/v_0): F_d^(+)(s) = linear + exponential. The acceleration
// subtracts the exponential part last, so that the linear part (and u - linear) are computed
// while the exponential part is still on its way. The loop is compiled once per law with the law
// inlined; for the linear laws the exponential part is 0 and the stage is the law as it stands.
struct StageSlip {
    double linear, exponential;  // N
};

template <class Law>
class StageSlipForce {
public:
    explicit StageSlipForce(const Law& law) : law_(law) {}
    STICKSLIP_RK4_INLINE StageSlip operator()(double s) { return {law_.positive(s), 0.0}; }

private:
    Law law_;
};

// The exponential law: the chain of RK4 stages is the critical path of a step, and a call of
// std::exp on it costs more than the rest of the stage. The stage keeps a = (F_s - F_k) exp(-s/v_0)
// of the previous evaluation and multiplies it by exp(d), d = (s_prev - s)/v_0 (an exact
// subtraction: consecutive stage speeds are close), summed as a series of degree 3 when
// |d| <= 1e-4 and of degree 6 when |d| <= 0.0125 (truncation below 1e-17 relative either way);
// a larger increment calls std::exp. So that rounding cannot build up along the chain, every
// kChain-th evaluation also calls std::exp, for the next evaluation to start from: nothing waits
// for that call, and F_d stays the law's to a few 1e-15 relative.
template <>
class StageSlipForce<ExponentialLaw> {
public:
    explicit StageSlipForce(const ExponentialLaw& law) : law_(law) {}
    STICKSLIP_RK4_INLINE StageSlip operator()(double s) {
        const double linear = law_.Fk + law_.b * s;
        const double d = (sPrev_ - s) * law_.invV0;
        const double ad = std::abs(d);
        sPrev_ = s;
        double r;
        if (ad <= 1e-4) {
            r = (1.0 + d) + d * d * (0.5 + d * (1.0 / 6.0));
        } else if (ad <= 0.0125) {
            const double d2 = d * d;  // Estrin's scheme
            r = ((1.0 + d) + d2 * (0.5 + d * (1.0 / 6.0))) +
                d2 * d2 * ((1.0 / 24.0 + d * (1.0 / 120.0)) + d2 * (1.0 / 720.0));
        } else {
            a_ = law_.dF * std::exp(-s * law_.invV0);
            chain_ = kChain;
            return {linear, a_};
        }
        const double a = a_ * r;
        if (--chain_ > 0) {
            a_ = a;
        } else {
            a_ = law_.dF * std::exp(-s * law_.invV0);
            chain_ = kChain;
        }
        return {linear, a};
    }

private:
    static constexpr int kChain = 16;

    ExponentialLaw law_;
    // |v| of the previous evaluation (m/s) and a = (F_s - F_k) exp(-sPrev_/v_0) (N); the first
    // evaluation's increment is infinite, so it calls std::exp.
    double sPrev_ = std::numeric_limits<double>::infinity();
    double a_ = 0.0;
    int chain_ = kChain;
};

struct Loop {
    double Ki, Kp, Kd, invM, Fs, alpha;
};

// Eqs. (2), (3): z' = (x, v, (u - F_d)/m); returns F_d in `friction`.
template <class Slip>
STICKSLIP_RK4_INLINE void derivative(const Loop& c, Slip& slip, double y, double x, double v,
                                      double& dv, double& friction, double& u) {
    u = -c.Ki * y - c.Kp * x - c.Kd * v;
    if (v > c.alpha) {  // eq. (7): F_d = F_d^(+)(v)
        const StageSlip f = slip(v);
        friction = f.linear + f.exponential;
        dv = ((u - f.linear) - f.exponential) * c.invM;
    } else if (v < -c.alpha) {  // F_d = -F_d^(+)(-v)
        const StageSlip f = slip(-v);
        friction = -(f.linear + f.exponential);
        dv = ((u + f.linear) + f.exponential) * c.invM;
    } else {
        friction = u > c.Fs ? c.Fs : (u < -c.Fs ? -c.Fs : u);  // eq. (4)
        dv = (u - friction) * c.invM;
    }
}

inline Mode modeOf(const Loop& c, double v, double u) {
    if (v > c.alpha) return Mode::SlipPositive;
    if (v < -c.alpha) return Mode::SlipNegative;
    if (std::abs(u) <= c.Fs) return Mode::Stick;
    return u > 0 ? Mode::SlipPositive : Mode::SlipNegative;
}

// The direction of motion of a mode: +1, -1, or 0 while stuck.
inline int directionOf(Mode m) {
    return m == Mode::SlipPositive ? 1 : (m == Mode::SlipNegative ? -1 : 0);
}

template <class Law>
Trajectory run(const Parameters& p, const Law& law, const State& z0, const SimulationOptions& o,
               const CancelToken& cancel, const EventObserver& observer, const SampleSink& sink) {
    const Loop c{p.integralGain(), p.Kp, p.Kd, 1.0 / p.m, p.Fs, p.alpha};
    StageSlipForce<Law> slip(law);
    const double h = o.step;
    const long n = std::max<long>(1, static_cast<long>(std::ceil(o.tEnd / h - 1e-9)));
    const double bound = o.divergenceBound;
    // Under PD y = ∫x dt is not part of the dynamics: it may grow without bound at rest.
    const double yBound = p.integralGain() != 0.0 ? bound : std::numeric_limits<double>::infinity();

    Trajectory tr;
    tr.integrator = Integrator::RK4;
    const bool store = o.recordSamples && !sink;
    const bool stream = o.recordSamples && sink;
    if (store) tr.reserve(static_cast<std::size_t>(std::min<long>(n, 2000000)) + 1);

    double y = z0[0], x = z0[1], v = z0[2];
    double dv, f, u;
    derivative(c, slip, y, x, v, dv, f, u);
    Mode mode = modeOf(c, v, u);
    if (store) tr.append(0.0, z0, f, u, mode);
    if (stream) sink(0.0, z0, f, u, mode);

    int sign = v > 0 ? 1 : (v < 0 ? -1 : 0);  // sign of v at the last sample where v != 0
    int dir = directionOf(mode);              // direction of the current motion phase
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

    double t = 0.0;
    for (long k = 1; k <= n; ++k) {
        if ((k & 4095) == 0 && cancel.cancelled()) {
            tr.stopReason = StopReason::Cancelled;
            break;
        }
        t = k == n ? o.tEnd : k * h;
        const double hk = t - (k - 1) * h;
        // Classical RK4 on (y, x, v): y' = x, x' = v, v' = (u - F_d)/m. The first stage is the
        // derivative at the previous sample, computed there for its friction, u and mode.
        const double dv1 = dv;
        double dv2, dv3, dv4, ftmp, utmp;
        const double y2 = y + 0.5 * hk * x, x2 = x + 0.5 * hk * v, v2 = v + 0.5 * hk * dv1;
        derivative(c, slip, y2, x2, v2, dv2, ftmp, utmp);
        const double y3 = y + 0.5 * hk * x2, x3 = x + 0.5 * hk * v2, v3 = v + 0.5 * hk * dv2;
        derivative(c, slip, y3, x3, v3, dv3, ftmp, utmp);
        const double y4 = y + hk * x3, x4 = x + hk * v3, v4 = v + hk * dv3;
        derivative(c, slip, y4, x4, v4, dv4, ftmp, utmp);
        y += hk / 6.0 * (x + 2.0 * x2 + 2.0 * x3 + x4);
        x += hk / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        v += hk / 6.0 * (dv1 + 2.0 * dv2 + 2.0 * dv3 + dv4);
        ++tr.steps;

        derivative(c, slip, y, x, v, dv, f, u);
        const Mode next = modeOf(c, v, u);
        if (store) tr.append(t, State(y, x, v), f, u, next);
        if (stream) sink(t, State(y, x, v), f, u, next);

        if (!(std::abs(y) <= yBound && std::abs(x) <= bound && std::abs(v) <= bound)) {
            const bool finite = std::isfinite(y) && std::isfinite(x) && std::isfinite(v);
            tr.stopReason = finite ? StopReason::Diverged : StopReason::NonFinite;
            break;
        }
        bool go = true;
        if (next == Mode::Stick && mode != Mode::Stick) {
            dir = 0;
            go = emit(t, EventKind::Stick);
        } else if (next != Mode::Stick && mode == Mode::Stick) {
            dir = directionOf(next);
            go = emit(t, EventKind::BreakFree);
        }
        const int s = v > 0 ? 1 : (v < 0 ? -1 : 0);
        if (s != 0 && s != sign) {
            if (go && next != Mode::Stick) {
                if (dir == -s) go = emit(t, EventKind::Reversal);
                dir = s;
            }
            sign = s;
        }
        mode = next;
        if (!go) break;
    }
    tr.tStop = t;
    // Stuck at v = 0 with nothing that moves u (no integral term, or x = 0): stuck for good.
    if (tr.stopReason == StopReason::EndTime && mode == Mode::Stick && v == 0.0 &&
        (c.Ki == 0.0 || x == 0.0))
        tr.stopReason = StopReason::Settled;
    return tr;
}

}  // namespace

Trajectory simulateKarnoppRK4(const Parameters& p, const State& z0, const SimulationOptions& o,
                              const CancelToken& cancel, const EventObserver& observer,
                              const SampleSink& sink) {
    return withSlipLaw(p, [&](const auto& law) { return run(p, law, z0, o, cancel, observer, sink); });
}

}  // namespace stickslip::detail
