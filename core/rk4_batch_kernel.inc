// The kernel of core/rk4_batch_kernel.h, included once per instruction set with
// STICKSLIP_BATCH_KERNEL naming the entry point. Everything but the entry point has internal
// linkage (an unnamed namespace), and nothing here instantiates a template of another library.
//
// Numerical contract (as core/rk4_batch.h): each lane is core/rk4_karnopp.cpp's RK4 on the
// Karnopp band, step for step with the same arithmetic and the same stick and break-free rules at
// step boundaries; only exp differs (vexp below, within an ulp or two of the C library's).

#ifndef STICKSLIP_BATCH_KERNEL
#error "define STICKSLIP_BATCH_KERNEL before including rk4_batch_kernel.inc"
#endif

// Vectors wider than the instruction set's registers are passed in memory, which -Wpsabi notes;
// every function taking one has internal linkage and is inlined, so no interface depends on it.
#if defined(__GNUC__)  // and Clang
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
#define STICKSLIP_LANES_INLINE inline __attribute__((always_inline))

namespace stickslip::detail {
namespace {

using V = double __attribute__((vector_size(8 * kLanes)));
using I = long long __attribute__((vector_size(8 * kLanes)));

STICKSLIP_LANES_INLINE V splat(double s) { return V{} + s; }
STICKSLIP_LANES_INLINE V vabs(V a) { return a < 0.0 ? -a : a; }
STICKSLIP_LANES_INLINE V vmin(V a, V b) { return a < b ? a : b; }
STICKSLIP_LANES_INLINE V vmax(V a, V b) { return a > b ? a : b; }
template <class M>
STICKSLIP_LANES_INLINE bool any(M m) {
    long long r = 0;
    for (int j = 0; j < kLanes; ++j) r |= m[j];
    return r != 0;
}
template <class M>
STICKSLIP_LANES_INLINE bool all(M m) {
    long long r = -1;
    for (int j = 0; j < kLanes; ++j) r &= m[j];
    return r != 0;
}

// exp on every lane: x = n ln 2 + r, |r| <= ln 2 / 2 (Cody–Waite, ln 2 split so that n ln2Hi is
// exact), exp(r) by its Taylor polynomial of degree 13 (truncation below 5e-18 relative), times
// 2^n built in two halves so that results down to the subnormals come out right.
STICKSLIP_LANES_INLINE V vexp(V x) {
    x = vmax(vmin(x, splat(709.0)), splat(-745.0));
    const V magic = splat(6755399441055744.0);  // 1.5 * 2^52: adding it rounds to an integer
    const V n = (x * 1.4426950408889634074 + magic) - magic;
    const V r = (x - n * 6.93147180369123816490e-01) - n * 1.90821492927058770002e-10;
    V p = splat(1.0 / 6227020800.0);
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    const I ni = __builtin_convertvector(n, I);
    const I n1 = ni >> 1;
    const I n2 = ni - n1;
    const V s1 = (V)((n1 + 1023) << 52);
    const V s2 = (V)((n2 + 1023) << 52);
    return (p * s1) * s2;
}

// The slip law on all lanes at the speeds s = |v|: its part linear in s, and (F_s - F_k)
// exp(-s/v_0) for the exponential law (0 for the others), as in core/rk4_karnopp.cpp.
struct LinearSlip {
    double F0, b;
    STICKSLIP_LANES_INLINE void operator()(V s, V& linear, V& exponential) {
        linear = F0 + b * s;
        exponential = V{};
    }
};
// The exponential law: exp on the chain of stages costs more than the rest of a stage, so each
// lane keeps a = (F_s - F_k) exp(-s_prev/v_0) of its previous evaluation and multiplies it by
// exp(d), d = (s_prev - s)/v_0, summed as a series of degree 6 while every |d| <= 0.0125
// (truncation below 1e-17 relative; consecutive stage speeds are close). Otherwise, and every
// kChain-th evaluation so that rounding cannot build up, every lane takes vexp.
struct ExponentialSlip {
    double Fk, dF, invV0, b;
    V sPrev, aPrev;
    int chain = 0;  // the first evaluation calls exp
    static constexpr int kChain = 16;

    ExponentialSlip(double Fk_, double dF_, double invV0_, double b_)
        : Fk(Fk_), dF(dF_), invV0(invV0_), b(b_), sPrev(splat(__builtin_inf())), aPrev(V{}) {}

    STICKSLIP_LANES_INLINE void operator()(V s, V& linear, V& exponential) {
        linear = Fk + b * s;
        const V d = (sPrev - s) * invV0;
        sPrev = s;
        if (--chain > 0 && all(vabs(d) <= 0.0125)) {
            const V d2 = d * d;  // Estrin's scheme, as the scalar engine's
            const V r = ((1.0 + d) + d2 * (0.5 + d * (1.0 / 6.0))) +
                        d2 * d2 * ((1.0 / 24.0 + d * (1.0 / 120.0)) + d2 * (1.0 / 720.0));
            aPrev = aPrev * r;
        } else {
            aPrev = dF * vexp(-s * invV0);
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
STICKSLIP_LANES_INLINE void derivative(const Loop& c, Slip& slip, V y, V x, V v, V& dv, V& u) {
    u = (-c.Ki * y - c.Kp * x) - c.Kd * v;
    V linear, exponential;
    slip(vabs(v), linear, exponential);
    const V stuck = u - vmax(vmin(u, splat(c.Fs)), splat(-c.Fs));  // u - F_stick(u), eq. (4)
    dv = (v > c.alpha ? (u - linear) - exponential
                      : (v < -c.alpha ? (u + linear) + exponential : stuck)) * c.invM;
}

struct Lane {
    long start = -1;     // index of the start, -1: idle
    long k = 0;          // steps taken
    bool stuck = false;  // mode at the last step's end
    long events = 0;
};

inline bool finite(double a) { return a - a == 0.0; }
inline double vabsScalar(double a) { return a < 0.0 ? -a : a; }

template <class Slip>
void run(const BatchInput& in, Slip slip, BatchOutput* out) {
    const Loop c{in.Ki, in.Kp, in.Kd, in.invM, in.Fs, in.alpha};
    const double h = in.h;
    const long n = in.steps;
    const double bound = in.bound;
    for (std::size_t i = 0; i < in.count; ++i) out[i] = BatchOutput{};

    V y{}, x{}, v{}, dv{}, u{};
    V k{};  // steps taken, as doubles for t = k h
    Lane lane[kLanes];
    std::size_t nextStart = 0;
    int busy = 0;

    // Puts the next start on lane j (or leaves it idle at a harmless state).
    auto load = [&](int j) {
        if (nextStart < in.count) {
            y[j] = in.y0[nextStart];
            x[j] = in.x0[nextStart];
            v[j] = in.v0[nextStart];
            k[j] = 0;
            lane[j] = Lane{static_cast<long>(nextStart++), 0, false, 0};
            ++busy;
        } else {
            y[j] = x[j] = v[j] = 0.0;
            lane[j] = Lane{};
        }
    };
    for (int j = 0; j < kLanes; ++j) load(j);
    // The first stage and the mode at t = 0.
    derivative(c, slip, y, x, v, dv, u);
    auto stuckAt = [&](int j) { return vabsScalar(v[j]) <= c.alpha && vabsScalar(u[j]) <= c.Fs; };
    I stuckPrev{};  // the lanes' modes at the last test (-1: stuck)
    for (int j = 0; j < kLanes; ++j) {
        lane[j].stuck = stuckAt(j);
        stuckPrev[j] = lane[j].stuck ? -1 : 0;
    }

    long iteration = 0;
    while (busy > 0) {
        if ((++iteration & 4095) == 0 && in.cancelled && in.cancelled(in.cancelArg)) {
            for (int j = 0; j < kLanes; ++j)
                if (lane[j].start >= 0) out[lane[j].start].stop = BatchStop::Cancelled;
            break;
        }
        // One RK4 step on every lane (idle lanes compute on zeros).
        const V kNext = k + 1.0;
        const V t = kNext == double(n) ? splat(in.tEnd) : kNext * h;
        const V hk = t - k * h;
        const V half = 0.5 * hk;
        const V dv1 = dv;
        V dv2, dv3, dv4, utmp;
        const V y2 = y + half * x, x2 = x + half * v, v2 = v + half * dv1;
        derivative(c, slip, y2, x2, v2, dv2, utmp);
        const V y3 = y + half * x2, x3 = x + half * v2, v3 = v + half * dv2;
        derivative(c, slip, y3, x3, v3, dv3, utmp);
        const V y4 = y + hk * x3, x4 = x + hk * v3, v4 = v + hk * dv3;
        derivative(c, slip, y4, x4, v4, dv4, utmp);
        const V sixth = hk / 6.0;
        y += sixth * (((x + 2.0 * x2) + 2.0 * x3) + x4);
        x += sixth * (((v + 2.0 * v2) + 2.0 * v3) + v4);
        v += sixth * (((dv1 + 2.0 * dv2) + 2.0 * dv3) + dv4);
        k = kNext;
        derivative(c, slip, y, x, v, dv, u);

        // Events, per lane where something changed (a test on all lanes at once first).
        const I stuckNow = (vabs(v) <= c.alpha) & (vabs(u) <= c.Fs);
        const I inside = (vabs(y) <= bound) & (vabs(x) <= bound) & (vabs(v) <= bound);
        if (!any(~inside | (stuckNow != stuckPrev) | (k >= double(n)))) continue;
        stuckPrev = stuckNow;
        bool reload = false;
        for (int j = 0; j < kLanes; ++j) {
            Lane& l = lane[j];
            if (l.start < 0) continue;
            l.k = static_cast<long>(k[j]);
            BatchOutput& s = out[l.start];
            bool done = false;
            if (!inside[j]) {
                s.stop = finite(y[j]) && finite(x[j]) && finite(v[j]) && finite(dv[j])
                             ? BatchStop::Diverged
                             : BatchStop::NonFinite;
                done = true;
            } else if ((stuckNow[j] != 0) != l.stuck) {
                l.stuck = stuckNow[j] != 0;
                if (++l.events > in.maxEvents) {
                    s.stop = BatchStop::EventLimit;
                    done = true;
                } else if (l.stuck) {  // a stick entry: the map's return when x > 0
                    if (x[j] < 0 && s.xOpposite == 0.0) s.xOpposite = x[j];
                    if (x[j] > 0) {
                        s.returned = 1;
                        s.next = x[j];
                        s.time = t[j];
                        s.stop = BatchStop::Observer;
                        done = true;
                    }
                }
            }
            if (!done && l.k >= n) {
                s.stop = BatchStop::EndTime;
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
            V dvNew, uNew;
            derivative(c, slip, y, x, v, dvNew, uNew);
            for (int j = 0; j < kLanes; ++j)
                if (lane[j].k == 0) {
                    dv[j] = dvNew[j];
                    u[j] = uNew[j];
                    lane[j].stuck = stuckAt(j);
                    stuckPrev[j] = lane[j].stuck ? -1 : 0;
                }
        }
    }
}

}  // namespace

void STICKSLIP_BATCH_KERNEL(const BatchInput& in, BatchOutput* out) {
    if (in.law == BatchLaw::Exponential)
        run(in, ExponentialSlip(in.Fk, in.dF, in.invV0, in.b), out);
    else
        run(in, LinearSlip{in.F0, in.b}, out);
}

}  // namespace stickslip::detail

#undef STICKSLIP_LANES_INLINE
