#include "core/rk4_batch.h"

#include "core/friction.h"

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace stickslip::detail {
namespace {

// ---- the baseline: kLanes in Eigen arrays, vectorised with the build's instruction set ----

using Lanes = Eigen::Array<double, kLanes, 1>;  // the baseline: Eigen's packets of the build's flags
using Mask = Eigen::Array<bool, kLanes, 1>;

// The slip law on all lanes at the speeds s = |v|: its part linear in s, and (F_s - F_k)
// exp(-s/v_0) for the exponential law (0 for the others), as in core/rk4_karnopp.cpp.
struct LinearSlip {
    double F0, b;
    void operator()(const Lanes& s, Lanes& linear, Lanes& exponential) {
        linear = F0 + b * s;
        exponential.setZero();
    }
};
// The exponential law: exp on the chain of stages costs more than the rest of a stage, so each
// lane keeps a = (F_s - F_k) exp(-s_prev/v_0) of its previous evaluation and multiplies it by
// exp(d), d = (s_prev - s)/v_0, summed as a series of degree 6 while every |d| <= 0.0125
// (truncation below 1e-17 relative; consecutive stage speeds are close). Otherwise, and every
// kChain-th evaluation so that rounding cannot build up, every lane calls the vectorised exp.
struct ExponentialSlip {
    double Fk, dF, invV0, b;
    Lanes sPrev, aPrev;
    int chain = 0;  // the first evaluation calls exp
    static constexpr int kChain = 16;

    explicit ExponentialSlip(const Parameters& p)
        : Fk(p.Fk), dF(p.Fs - p.Fk), invV0(1.0 / p.v0), b(p.b),
          sPrev(Lanes::Constant(std::numeric_limits<double>::infinity())), aPrev(Lanes::Zero()) {}

    void operator()(const Lanes& s, Lanes& linear, Lanes& exponential) {
        linear = Fk + b * s;
        const Lanes d = (sPrev - s) * invV0;
        sPrev = s;
        if (--chain > 0 && (d.abs() <= 0.0125).all()) {
            const Lanes d2 = d * d;  // Estrin's scheme, as the scalar engine's
            const Lanes r = ((1.0 + d) + d2 * (0.5 + d * (1.0 / 6.0))) +
                            d2 * d2 * ((1.0 / 24.0 + d * (1.0 / 120.0)) + d2 * (1.0 / 720.0));
            aPrev = aPrev * r;
        } else {
            aPrev = dF * (-s * invV0).exp();
            chain = kChain;
        }
        exponential = aPrev;
    }
};

struct Loop {
    double Ki, Kp, Kd, invM, Fs, alpha;
};

// Eqs. (2), (3) on every lane: dv = (u - F_d)/m, with the scalar engine's order of operations.
template <class Slip>
inline void derivative(const Loop& c, Slip& slip, const Lanes& y, const Lanes& x, const Lanes& v,
                       Lanes& dv, Lanes& u) {
    u = (-c.Ki * y - c.Kp * x) - c.Kd * v;
    Lanes linear, exponential;
    slip(v.abs(), linear, exponential);
    const Lanes stuck = u - u.min(c.Fs).max(-c.Fs);  // u - F_stick(u), eq. (4)
    dv = (v > c.alpha).select((u - linear) - exponential,
                              (v < -c.alpha).select((u + linear) + exponential, stuck)) * c.invM;
}

struct Lane {
    int start = -1;      // index into xs, -1: idle
    long k = 0;          // steps taken
    bool stuck = false;  // mode at the last step's end
    long events = 0;
};

template <class Slip>
std::vector<MapStep> runEigen(const Parameters& p, Slip slip, const std::vector<double>& xs,
                         const SimulationOptions& o, const CancelToken& cancel) {
    const Loop c{p.integralGain(), p.Kp, p.Kd, 1.0 / p.m, p.Fs, p.alpha};
    const double h = o.step;
    const long n = std::max<long>(1, static_cast<long>(std::ceil(o.tEnd / h - 1e-9)));
    const double bound = o.divergenceBound;
    std::vector<MapStep> out(xs.size());

    Lanes y = Lanes::Zero(), x = Lanes::Zero(), v = Lanes::Zero(), dv = Lanes::Zero(), u = Lanes::Zero();
    Lanes k = Lanes::Zero();  // steps taken, as doubles for t = k h
    Lane lane[kLanes];
    std::size_t nextStart = 0;
    int busy = 0;

    // Puts the next start on lane j (or leaves it idle at a harmless state).
    auto load = [&](int j) {
        if (nextStart < xs.size()) {
            const State z = mapStartState(p, xs[nextStart]);
            y[j] = z[0];
            x[j] = z[1];
            v[j] = z[2];
            k[j] = 0;
            lane[j] = Lane{static_cast<int>(nextStart++), 0, false, 0};
            ++busy;
        } else {
            y[j] = x[j] = v[j] = 0.0;
            lane[j] = Lane{};
        }
    };
    for (int j = 0; j < kLanes; ++j) load(j);
    // The first stage and the mode at t = 0.
    derivative(c, slip, y, x, v, dv, u);
    Mask stuckPrev;  // the lanes' modes at the last test
    for (int j = 0; j < kLanes; ++j) stuckPrev[j] = lane[j].stuck = std::abs(v[j]) <= c.alpha && std::abs(u[j]) <= c.Fs;

    long iteration = 0;
    while (busy > 0) {
        if ((++iteration & 4095) == 0 && cancel.cancelled()) {
            for (int j = 0; j < kLanes; ++j)
                if (lane[j].start >= 0) out[static_cast<std::size_t>(lane[j].start)].stopReason = StopReason::Cancelled;
            break;
        }
        // One RK4 step on every lane (idle lanes compute on zeros).
        const Lanes kNext = k + 1.0;
        const Lanes t = (kNext == double(n)).select(o.tEnd, kNext * h);
        const Lanes hk = t - k * h;
        const Lanes half = 0.5 * hk;
        const Lanes dv1 = dv;
        Lanes dv2, dv3, dv4, utmp;
        const Lanes y2 = y + half * x, x2 = x + half * v, v2 = v + half * dv1;
        derivative(c, slip, y2, x2, v2, dv2, utmp);
        const Lanes y3 = y + half * x2, x3 = x + half * v2, v3 = v + half * dv2;
        derivative(c, slip, y3, x3, v3, dv3, utmp);
        const Lanes y4 = y + hk * x3, x4 = x + hk * v3, v4 = v + hk * dv3;
        derivative(c, slip, y4, x4, v4, dv4, utmp);
        const Lanes sixth = hk / 6.0;
        y += sixth * (((x + 2.0 * x2) + 2.0 * x3) + x4);
        x += sixth * (((v + 2.0 * v2) + 2.0 * v3) + v4);
        v += sixth * (((dv1 + 2.0 * dv2) + 2.0 * dv3) + dv4);
        k = kNext;
        derivative(c, slip, y, x, v, dv, u);

        // Events, per lane where something changed (a test on all lanes at once first).
        const Mask stuckNow = (v.abs() <= c.alpha) && (u.abs() <= c.Fs);
        const Mask bad = !((y.abs() <= bound) && (x.abs() <= bound) && (v.abs() <= bound));
        if (!(bad || (stuckNow != stuckPrev) || (k >= double(n))).any()) continue;
        stuckPrev = stuckNow;
        bool reload = false;
        for (int j = 0; j < kLanes; ++j) {
            Lane& l = lane[j];
            if (l.start < 0) continue;
            l.k = static_cast<long>(k[j]);
            MapStep& s = out[static_cast<std::size_t>(l.start)];
            bool done = false;
            if (bad[j]) {
                s.stopReason = std::isfinite(y[j]) && std::isfinite(x[j]) && std::isfinite(v[j]) &&
                                       std::isfinite(dv[j])
                                   ? StopReason::Diverged
                                   : StopReason::NonFinite;
                done = true;
            } else if (stuckNow[j] != l.stuck) {
                l.stuck = stuckNow[j];
                if (++l.events > o.maxEvents) {
                    s.stopReason = StopReason::EventLimit;
                    done = true;
                } else if (l.stuck) {  // a stick entry: the map's return when x > 0
                    if (x[j] < 0 && s.xOpposite == 0.0) s.xOpposite = x[j];
                    if (x[j] > 0) {
                        s.returned = true;
                        s.next = x[j];
                        s.stickEntry = x[j];
                        s.time = t[j];
                        s.stopReason = StopReason::Observer;
                        done = true;
                    }
                }
            }
            if (!done && l.k >= n) {
                s.stopReason = StopReason::EndTime;
                s.endedStuck = l.stuck;
                done = true;
            }
            if (done) {
                --busy;
                load(j);
                reload = true;
            }
        }
        // A reloaded lane starts over: its first stage and mode at its own t = 0.
        if (reload) {
            Lanes dvNew, uNew;
            derivative(c, slip, y, x, v, dvNew, uNew);
            for (int j = 0; j < kLanes; ++j)
                if (lane[j].k == 0) {
                    dv[j] = dvNew[j];
                    u[j] = uNew[j];
                    stuckPrev[j] = lane[j].stuck = std::abs(v[j]) <= c.alpha && std::abs(u[j]) <= c.Fs;
                }
        }
    }
    return out;
}


// ---- the AVX-512 kernel (core/rk4_batch_kernel.inc) ----
#ifdef STICKSLIP_BATCH_X86

bool pollCancel(const void* token) { return static_cast<const CancelToken*>(token)->cancelled(); }

StopReason stopReason(BatchStop s) {
    switch (s) {
    case BatchStop::EndTime: return StopReason::EndTime;
    case BatchStop::Diverged: return StopReason::Diverged;
    case BatchStop::EventLimit: return StopReason::EventLimit;
    case BatchStop::Cancelled: return StopReason::Cancelled;
    case BatchStop::Observer: return StopReason::Observer;
    case BatchStop::NonFinite: return StopReason::NonFinite;
    }
    return StopReason::EndTime;
}
#endif

}  // namespace

bool available(BatchIsa isa) {
    switch (isa) {
    case BatchIsa::Best:
    case BatchIsa::Baseline: return true;
#ifdef STICKSLIP_BATCH_X86
    // __builtin_cpu_supports also asks whether the system saves the wide registers (XGETBV).
    case BatchIsa::Avx512: return __builtin_cpu_supports("avx512f");
#else
    case BatchIsa::Avx512: return false;
#endif
    }
    return false;
}

const char* name(BatchIsa isa) {
    switch (isa) {
    case BatchIsa::Best: return "best";
    case BatchIsa::Baseline: return "baseline";
    case BatchIsa::Avx512: return "avx512f";
    }
    return "";
}

BatchIsa bestBatchIsa() {
    static const BatchIsa best = available(BatchIsa::Avx512) ? BatchIsa::Avx512 : BatchIsa::Baseline;
    return best;
}

namespace {

std::vector<MapStep> runBatch(const Parameters& p, const std::vector<double>& xs,
                              const SimulationOptions& o, const CancelToken& cancel, BatchIsa isa) {
    if (isa == BatchIsa::Best) isa = bestBatchIsa();
    if (!available(isa)) throw std::invalid_argument("mapNextBatchRK4: this processor cannot run the kernel");

    if (isa == BatchIsa::Baseline) {
        switch (p.law) {
        case SlipLaw::Coulomb: return runEigen(p, LinearSlip{p.Fs, p.b}, xs, o, cancel);
        case SlipLaw::Stiction: return runEigen(p, LinearSlip{p.Fk, p.b}, xs, o, cancel);
        case SlipLaw::Exponential: return runEigen(p, ExponentialSlip(p), xs, o, cancel);
        }
        return {};
    }
#ifdef STICKSLIP_BATCH_X86
    std::vector<double> y0(xs.size()), x0(xs.size()), v0(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const State z = mapStartState(p, xs[i]);
        y0[i] = z[0];
        x0[i] = z[1];
        v0[i] = z[2];
    }
    BatchInput in;
    in.Ki = p.integralGain();
    in.Kp = p.Kp;
    in.Kd = p.Kd;
    in.invM = 1.0 / p.m;
    in.Fs = p.Fs;
    in.alpha = p.alpha;
    in.b = p.b;
    switch (p.law) {
    case SlipLaw::Coulomb: in.F0 = p.Fs; break;
    case SlipLaw::Stiction: in.F0 = p.Fk; break;
    case SlipLaw::Exponential:
        in.law = BatchLaw::Exponential;
        in.Fk = p.Fk;
        in.dF = p.Fs - p.Fk;
        in.invV0 = 1.0 / p.v0;
        break;
    }
    in.h = o.step;
    in.tEnd = o.tEnd;
    in.steps = std::max<long>(1, static_cast<long>(std::ceil(o.tEnd / o.step - 1e-9)));
    in.bound = o.divergenceBound;
    in.maxEvents = o.maxEvents;
    in.y0 = y0.data();
    in.x0 = x0.data();
    in.v0 = v0.data();
    in.count = xs.size();
    in.cancelled = pollCancel;
    in.cancelArg = &cancel;

    std::vector<BatchOutput> raw(xs.size());
    rk4BatchAvx512(in, raw.data());

    std::vector<MapStep> out(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
        out[i].returned = raw[i].returned != 0;
        out[i].next = raw[i].next;
        out[i].stickEntry = raw[i].next;
        out[i].time = raw[i].time;
        out[i].xOpposite = raw[i].xOpposite;
        out[i].endedStuck = raw[i].endedStuck != 0;
        out[i].stopReason = stopReason(raw[i].stop);
    }
    return out;
#else
    return {};  // not reached: available() is false for AVX-512 here
#endif
}

}  // namespace

std::vector<MapStep> mapNextBatchRK4(const Parameters& p, const std::vector<double>& xs,
                                     const SimulationOptions& o, const CancelToken& cancel,
                                     BatchIsa isa) {
    std::vector<MapStep> out = runBatch(p, xs, o, cancel, isa);
    // A lane that ended stuck at the time limit waits for the integral term: the scalar engine
    // follows its stick to the end on the closed form (mapNext), as every map evaluation does.
    for (std::size_t i = 0; i < out.size() && !cancel.cancelled(); ++i)
        if (out[i].endedStuck && out[i].stopReason == StopReason::EndTime) out[i] = mapNext(p, xs[i], o, cancel);
    return out;
}

}  // namespace stickslip::detail
