#include "core/hybrid.h"

#include "core/friction.h"
#include "core/geometry.h"
#include "core/linear_analysis.h"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace stickslip::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ideal: Stick, SlipPos, SlipNeg. Karnopp band: SlipPos/SlipNeg outside the band (|v| > alpha),
// BandStuck (|v| <= alpha, |u| <= F_s: F_d = u, v held), BandPos/BandNeg (inside the band driven
// through it by |u| > F_s: F_d = ±F_s), EdgePos/EdgeNeg (sliding motion on v = ±alpha when
// F_s < ±u < F_slip(alpha): the flow points into the band from outside and out of it from
// inside, so the Filippov solution stays on the edge with v' = 0 and F_d = u).
enum class HMode { Stick, SlipPos, SlipNeg, BandStuck, BandPos, BandNeg, EdgePos, EdgeNeg };
constexpr int kModes = 8;

Mode publicMode(HMode m) {
    switch (m) {
    case HMode::Stick:
    case HMode::BandStuck: return Mode::Stick;
    case HMode::SlipPos:
    case HMode::BandPos:
    case HMode::EdgePos: return Mode::SlipPositive;
    case HMode::SlipNeg:
    case HMode::BandNeg:
    case HMode::EdgeNeg: return Mode::SlipNegative;
    }
    return Mode::Stick;
}

// Modes in which v is held constant (v' = 0).
bool holdsVelocity(HMode m) {
    return m == HMode::Stick || m == HMode::BandStuck || m == HMode::EdgePos || m == HMode::EdgeNeg;
}

int sign(double s) { return s > 0 ? 1 : (s < 0 ? -1 : 0); }

enum class GuardId { SlipEnd, EnterBand, BreakPos, BreakNeg, LeaveBand, Restick, ZeroCross, LeaveEdge };

// g(z) = w·z + w0; the guard fires when g crosses zero in `direction` (+1 rising, -1 falling).
struct Guard {
    Eigen::Vector3d w;
    double w0;
    int direction;
    GuardId id;
    double operator()(const State& z) const { return w.dot(z) + w0; }
};

// The switched system: one smooth ODE per mode.
class System {
public:
    explicit System(const Parameters& p)
        : p_(p), wu_(-p.integralGain(), -p.Kp, -p.Kd),
          fEdge_(p.formulation == Formulation::KarnoppBand ? slipForcePositive(p, p.alpha) : p.Fs) {}

    const Parameters& parameters() const { return p_; }
    double u(const State& z) const { return wu_.dot(z); }

    double friction(HMode m, const State& z) const {
        switch (m) {
        case HMode::Stick:
        case HMode::BandStuck: return stickForce(u(z), p_.Fs);  // eq. (4)
        case HMode::SlipPos: return slipForcePositive(p_, z[2]);
        case HMode::SlipNeg: return -slipForcePositive(p_, -z[2]);
        case HMode::BandPos: return p_.Fs;
        case HMode::BandNeg: return -p_.Fs;
        case HMode::EdgePos:
        case HMode::EdgeNeg: return u(z);  // sliding on |v| = alpha: F_d balances u
        }
        return 0.0;
    }

    State rhs(HMode m, const State& z) const {
        if (m == HMode::Stick) return State(z[1], 0.0, 0.0);
        if (holdsVelocity(m)) return State(z[1], z[2], 0.0);
        return State(z[1], z[2], (u(z) - friction(m, z)) / p_.m);  // eq. (2)
    }

    // F_slip(alpha) on the positive side: the friction just outside the band.
    double edgeFriction() const { return fEdge_; }

    // At v = dir·alpha with dir·u > F_s: slipping outside the band when u overcomes F_slip(alpha),
    // otherwise the sliding motion on the edge.
    HMode slipOrEdge(int dir, double uz) const {
        const bool slides = dir * uz < fEdge_;
        if (dir > 0) return slides ? HMode::EdgePos : HMode::SlipPos;
        return slides ? HMode::EdgeNeg : HMode::SlipNeg;
    }

    // The step bound of a mode at z: the exponential law's slope F'(v) = -(F_s - F_k)/v0 e^{-|v|/v0}
    // acts as a (negative) damping of rate |F'|/m while slipping; a step keeps 0.1 of its time scale.
    double slopeStepBound(HMode m, const State& z) const {
        if (p_.law != SlipLaw::Exponential || holdsVelocity(m) || m == HMode::BandPos ||
            m == HMode::BandNeg)
            return kInf;
        const double slope = (p_.Fs - p_.Fk) / p_.v0 * std::exp(-std::abs(z[2]) / p_.v0);
        return slope > 0 ? 0.1 * p_.m / slope : kInf;
    }

    // z' = A z + c for the piecewise-linear laws (Coulomb, stiction).
    void affine(HMode m, Eigen::Matrix3d& A, Eigen::Vector3d& c) const {
        A = closedLoopMatrix(p_, false);
        c.setZero();
        const double F0 = p_.law == SlipLaw::Coulomb ? p_.Fs : p_.Fk;
        switch (m) {
        case HMode::Stick:
            A.setZero();
            A(0, 1) = 1.0;
            break;
        case HMode::BandStuck:
        case HMode::EdgePos:
        case HMode::EdgeNeg:
            A.row(2).setZero();
            break;
        case HMode::SlipPos:
            A(2, 2) -= p_.b / p_.m;
            c[2] = -F0 / p_.m;
            break;
        case HMode::SlipNeg:
            A(2, 2) -= p_.b / p_.m;
            c[2] = F0 / p_.m;
            break;
        case HMode::BandPos: c[2] = -p_.Fs / p_.m; break;
        case HMode::BandNeg: c[2] = p_.Fs / p_.m; break;
        }
    }

    int guards(HMode m, std::array<Guard, 3>& out) const {
        const Eigen::Vector3d ev(0, 0, 1);
        const double a = p_.alpha, Fs = p_.Fs;
        switch (m) {
        case HMode::Stick: return 0;  // closed form
        case HMode::SlipPos:
            if (p_.formulation == Formulation::Ideal) {
                out[0] = {ev, 0.0, -1, GuardId::SlipEnd};
            } else {
                out[0] = {ev, -a, -1, GuardId::EnterBand};
            }
            return 1;
        case HMode::SlipNeg:
            if (p_.formulation == Formulation::Ideal) {
                out[0] = {ev, 0.0, +1, GuardId::SlipEnd};
            } else {
                out[0] = {ev, a, +1, GuardId::EnterBand};
            }
            return 1;
        case HMode::BandStuck:
            out[0] = {wu_, -Fs, +1, GuardId::BreakPos};
            out[1] = {wu_, Fs, -1, GuardId::BreakNeg};
            return 2;
        case HMode::BandPos:
            out[0] = {ev, -a, +1, GuardId::LeaveBand};
            out[1] = {wu_, -Fs, -1, GuardId::Restick};
            out[2] = {ev, 0.0, +1, GuardId::ZeroCross};
            return 3;
        case HMode::BandNeg:
            out[0] = {ev, a, -1, GuardId::LeaveBand};
            out[1] = {wu_, Fs, +1, GuardId::Restick};
            out[2] = {ev, 0.0, -1, GuardId::ZeroCross};
            return 3;
        case HMode::EdgePos:
            out[0] = {wu_, -fEdge_, +1, GuardId::LeaveEdge};  // u reaches F_slip(alpha)
            out[1] = {wu_, -Fs, -1, GuardId::Restick};        // u falls back to F_s
            return 2;
        case HMode::EdgeNeg:
            out[0] = {wu_, fEdge_, -1, GuardId::LeaveEdge};
            out[1] = {wu_, Fs, +1, GuardId::Restick};
            return 2;
        }
        return 0;
    }

    HMode initialMode(const State& z) const {
        const double v = z[2], uz = u(z);
        if (p_.formulation == Formulation::Ideal) {
            if (v > 0) return HMode::SlipPos;
            if (v < 0) return HMode::SlipNeg;
            if (uz > p_.Fs) return HMode::SlipPos;
            if (uz < -p_.Fs) return HMode::SlipNeg;
            return HMode::Stick;
        }
        if (v > p_.alpha) return HMode::SlipPos;
        if (v < -p_.alpha) return HMode::SlipNeg;
        if (std::abs(uz) <= p_.Fs) return HMode::BandStuck;
        const int dir = sign(uz);
        if (v == dir * p_.alpha) return slipOrEdge(dir, uz);
        return dir > 0 ? HMode::BandPos : HMode::BandNeg;
    }

private:
    const Parameters& p_;
    Eigen::Vector3d wu_;
    double fEdge_;
};

enum class StepStatus { Ok, Underflow, NonFinite };

// A propagator advances one mode's smooth ODE and offers its continuous solution on the last step.
class Propagator {
public:
    virtual ~Propagator() = default;
    virtual void start(HMode mode, double t, const State& z) = 0;
    // One step from t0() to t1() <= tMax, no longer than hMax.
    virtual StepStatus step(double tMax, double hMax) = 0;
    virtual State at(double t) const = 0;  // t in [t0(), t1()]
    virtual State f1() const = 0;          // the mode's right-hand side at z1()
    double t0() const { return t0_; }
    double t1() const { return t1_; }
    const State& z0() const { return z0_; }
    const State& z1() const { return z1_; }
    long steps = 0;

protected:
    double t0_ = 0.0, t1_ = 0.0;
    State z0_ = State::Zero(), z1_ = State::Zero();
};

// Dormand–Prince 5(4) (Dormand & Prince 1980) with FSAL and Hairer's 4th-order dense output.
class DormandPrince final : public Propagator {
public:
    // hMin: a step the error control wants below it cannot finish the run (1e-12 of its length).
    DormandPrince(const System& sys, double relTol, double absTol, double hMax, double hMin)
        : sys_(sys), rtol_(relTol), atol_(absTol), hMax_(hMax), hMin_(hMin) {}

    void start(HMode mode, double t, const State& z) override {
        mode_ = mode;
        t0_ = t1_ = t;
        z0_ = z1_ = z;
        k1_ = sys_.rhs(mode_, z);
        if (h_ <= 0) {  // initial step (Hairer's hinit, simplified)
            const Eigen::Array3d sc = atol_ + rtol_ * z.array().abs();
            const double d0 = (z.array() / sc).matrix().norm(), d1 = (k1_.array() / sc).matrix().norm();
            h_ = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
        }
        h_ = std::min(h_, hMax_);
    }

    StepStatus step(double tMax, double hMaxHere) override {
        static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45,
                                a42 = -56.0 / 15, a43 = 32.0 / 9, a51 = 19372.0 / 6561,
                                a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729,
                                a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                                a64 = 49.0 / 176, a65 = -5103.0 / 18656, a71 = 35.0 / 384,
                                a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                                a76 = 11.0 / 84;
        static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                                e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
        static constexpr double d1 = -12715105075.0 / 11282082432.0,
                                d3 = 87487479700.0 / 32700410799.0,
                                d4 = -10690763975.0 / 1880347072.0,
                                d5 = 701980252875.0 / 199316789632.0,
                                d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
        t0_ = t1_;
        z0_ = z1_;
        for (int attempt = 0;; ++attempt) {
            double h = std::min({h_, hMaxHere, tMax - t0_});
            const bool last = h >= tMax - t0_;
            if (last) h = tMax - t0_;
            const State& y = z0_;
            const State k2 = sys_.rhs(mode_, y + h * a21 * k1_);
            const State k3 = sys_.rhs(mode_, y + h * (a31 * k1_ + a32 * k2));
            const State k4 = sys_.rhs(mode_, y + h * (a41 * k1_ + a42 * k2 + a43 * k3));
            const State k5 = sys_.rhs(mode_, y + h * (a51 * k1_ + a52 * k2 + a53 * k3 + a54 * k4));
            const State k6 =
                sys_.rhs(mode_, y + h * (a61 * k1_ + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
            const State y1 = y + h * (a71 * k1_ + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
            const State k7 = sys_.rhs(mode_, y1);
            const State e = h * (e1 * k1_ + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
            const Eigen::Array3d sc = atol_ + rtol_ * y.array().abs().max(y1.array().abs());
            const double err = std::sqrt((e.array() / sc).square().mean());
            ++steps;
            // Too small to finish the run, unless the dynamics themselves ask for such steps (the
            // exponential law's slope bound): then only rounding in t is too small.
            const bool tiny =
                h <= std::max(std::min(hMin_, 1e-3 * hMaxHere), 1e-14 * std::max(1.0, std::abs(t0_)));
            if (!std::isfinite(err) || !y1.allFinite() || !k7.allFinite()) {
                // A stage left the domain where the law is finite: retry shorter, and give up
                // with its own stop reason rather than accept a non-finite state.
                if (tiny || attempt > 60) return StepStatus::NonFinite;
                h_ = 0.1 * h;
                continue;
            }
            if (err > 1.0 && (tiny || attempt > 60)) return StepStatus::Underflow;
            if (err <= 1.0) {
                // Accepted: prepare the dense output.
                r1_ = y;
                r2_ = y1 - y;
                r3_ = h * k1_ - r2_;
                r4_ = r2_ - h * k7 - r3_;
                r5_ = h * (d1 * k1_ + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
                hLast_ = h;
                t1_ = last ? tMax : t0_ + h;
                z1_ = y1;
                k1_ = k7;  // FSAL
                const double factor =
                    err == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0);
                if (!last || factor < 1.0) h_ = std::min(hMax_, h * factor);
                return StepStatus::Ok;
            }
            h_ = h * std::clamp(0.9 * std::pow(err, -0.2), 0.1, 1.0);
        }
    }

    State at(double t) const override {
        if (t >= t1_) return z1_;
        if (t <= t0_) return z0_;
        const double s = (t - t0_) / hLast_, s1 = 1.0 - s;
        return r1_ + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
    }

    State f1() const override { return k1_; }  // FSAL: k7 of the accepted step

private:
    const System& sys_;
    double rtol_, atol_, hMax_, hMin_;
    double h_ = 0.0, hLast_ = 1.0;
    HMode mode_ = HMode::SlipPos;
    State k1_ = State::Zero();
    State r1_, r2_, r3_, r4_, r5_;
};

// Exact propagation of z' = A z + c: the augmented state (z, 1) evolves by exp(M t),
// M = [[A, c], [0, 0]]. A step of the preferred length reuses one cached exponential per mode.
class ExactAffine final : public Propagator {
public:
    ExactAffine(const System& sys, double preferredStep) : sys_(sys), dt_(preferredStep) {}

    State f1() const override { return A_ * z1_ + c_; }

    void start(HMode mode, double t, const State& z) override {
        Cache& c = cache_[static_cast<int>(mode)];
        if (!c.ready) {
            Eigen::Matrix3d A;
            Eigen::Vector3d cv;
            sys_.affine(mode, A, cv);
            c.M.setZero();
            c.M.topLeftCorner<3, 3>() = A;
            c.M.topRightCorner<3, 1>() = cv;
            c.phi = (c.M * dt_).exp();
            c.ready = true;
        }
        M_ = &c;
        A_ = c.M.topLeftCorner<3, 3>();
        c_ = c.M.topRightCorner<3, 1>();
        holdV_ = holdsVelocity(mode);
        t0_ = t1_ = t;
        z0_ = z1_ = z;
    }

    StepStatus step(double tMax, double hMaxHere) override {
        t0_ = t1_;
        z0_ = z1_;
        const double h = std::min({dt_, hMaxHere, tMax - t0_});
        Eigen::Vector4d a;
        a << z0_, 1.0;
        const Eigen::Matrix4d phi = std::abs(h - dt_) <= 1e-15 * dt_ ? M_->phi
                                                                     : Eigen::Matrix4d((M_->M * h).exp());
        z1_ = (phi * a).head<3>();
        if (holdV_) z1_[2] = z0_[2];  // v' = 0 exactly, whatever the rounding of exp(M h)
        t1_ = h >= tMax - t0_ ? tMax : t0_ + h;
        ++steps;
        return z1_.allFinite() ? StepStatus::Ok : StepStatus::NonFinite;
    }

    State at(double t) const override {
        if (t <= t0_) return z0_;
        if (t >= t1_) return z1_;
        Eigen::Vector4d a;
        a << z0_, 1.0;
        State z = (Eigen::Matrix4d((M_->M * (t - t0_)).exp()) * a).head<3>();
        if (holdV_) z[2] = z0_[2];
        return z;
    }

private:
    struct Cache {
        bool ready = false;
        Eigen::Matrix4d M, phi;
    };
    const System& sys_;
    double dt_;
    std::array<Cache, kModes> cache_;
    const Cache* M_ = nullptr;
    Eigen::Matrix3d A_ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d c_ = Eigen::Vector3d::Zero();
    bool holdV_ = false;
};

// Locates the crossing of g on [a, b] (g(a) on the pre-crossing side, g(b) at or past zero) by
// Newton steps with g' = w·f(z), falling back to bisection whenever Newton leaves the bracket.
// Returns a time on the far side (g at or past zero), within ~1e-15 relative of the root.
double locate(const Guard& g, HMode mode, const System& sys, const Propagator& prop, double a,
              double b) {
    double ga = g(prop.at(a));
    double t = a + (b - a) * ga / (ga - g(prop.at(b)));
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    for (int i = 0; i < 100; ++i) {
        const State z = prop.at(t);
        const double gt = g(z);
        if (g.direction * gt >= 0) b = t; else a = t;
        if (b - a <= 4e-16 * std::max(1.0, std::abs(b)) || gt == 0.0) break;
        const double dg = g.w.dot(sys.rhs(mode, z));
        double next = dg != 0.0 ? t - gt / dg : 0.5 * (a + b);
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        // Step to the far side of a Newton iterate that is already very close, to shrink the bracket.
        t = next;
    }
    return b;
}

// The extremum of direction·g on [a, b] where its rate falls from > 0 at a to < 0 at b (the guard
// approaches its crossing, then turns back inside the step): bisection on the rate along the
// propagator's continuous solution.
double extremumTime(const Guard& g, HMode mode, const System& sys, const Propagator& prop, double a,
                    double b) {
    for (int i = 0; i < 60 && b - a > 4e-16 * std::max(1.0, std::abs(b)); ++i) {
        const double mid = 0.5 * (a + b);
        const double rate = g.direction * g.w.dot(sys.rhs(mode, prop.at(mid)));
        if (rate > 0) a = mid; else b = mid;
    }
    return 0.5 * (a + b);
}

class Engine {
public:
    Engine(const Parameters& p, const SimulationOptions& o, Integrator integrator,
           const CancelToken& cancel, const EventObserver& observer, const SampleSink& sink)
        : p_(p), o_(o), sys_(p), cancel_(cancel), observer_(observer), sink_(sink) {
        tr_.integrator = integrator;
        // Keep steps short against the fastest linear dynamics, so that the dense output follows
        // each guard closely enough for the extremum test of integrateMode to see a tangency.
        const Eigen::Matrix3d A = closedLoopMatrix(p, true);
        const double rho = A.eigenvalues().cwiseAbs().maxCoeff();
        double hMax = rho > 0 ? 0.1 / rho : 1.0;
        hMax = std::min({hMax, 1.0, o.tEnd});
        if (o.recordSamples) hMax = std::min(hMax, o.step);
        if (integrator == Integrator::Exact)
            prop_ = std::make_unique<ExactAffine>(sys_, hMax);
        else
            prop_ = std::make_unique<DormandPrince>(sys_, o.relTol, o.absTol, hMax, 1e-12 * o.tEnd);
        if (o.recordSamples && !sink)
            tr_.reserve(static_cast<std::size_t>(std::min(o.tEnd / o.step, 2e6)) + 64);
    }

    Trajectory run(const State& z0) {
        double t = 0.0;
        State z = z0;
        HMode mode = sys_.initialMode(z);
        dir_ = initialDirection(mode, z);
        sample(t, z, mode);
        nextSample_ = 1;
        bool running = true;
        while (running) {
            if (cancel_.cancelled()) { tr_.stopReason = StopReason::Cancelled; break; }
            if (mode == HMode::Stick) {
                running = stick(t, z, mode);
                continue;
            }
            running = integrateMode(t, z, mode);
        }
        if (lastSample_ < t && z.allFinite()) sample(t, z, mode);
        flushSample();
        // Stuck at v = 0 in the band with nothing that moves u (no integral term, or x = 0).
        if (tr_.stopReason == StopReason::EndTime && mode == HMode::BandStuck && z[2] == 0.0 &&
            (p_.integralGain() == 0.0 || z[1] == 0.0))
            tr_.stopReason = StopReason::Settled;
        tr_.steps = prop_->steps;
        tr_.tStop = t;
        return std::move(tr_);
    }

private:
    // The direction of the current motion phase: +1 or -1 while moving, 0 while stuck. A reversal
    // is a sign change of v while the phase moves the other way (it never stuck in between).
    int initialDirection(HMode mode, const State& z) const {
        switch (publicMode(mode)) {
        case Mode::Stick: return 0;
        case Mode::SlipPositive: return +1;
        case Mode::SlipNegative: return -1;
        }
        return sign(z[2]);
    }

    double sampleTime(long k) const { return std::min(o_.tEnd, k * o_.step); }

    // Samples go out one behind: a mode that lasts no time (a switch at the instant it starts)
    // replaces the sample at that instant, so no two samples share a time.
    void sample(double t, const State& z, HMode m) {
        if (!o_.recordSamples) return;
        if (hasPending_ && pendingT_ != t) flushSample();
        hasPending_ = true;
        pendingT_ = t;
        pendingZ_ = z;
        pendingMode_ = m;
        lastSample_ = t;
    }

    void flushSample() {
        if (!hasPending_) return;
        hasPending_ = false;
        const double f = sys_.friction(pendingMode_, pendingZ_), uz = sys_.u(pendingZ_);
        if (sink_) sink_(pendingT_, pendingZ_, f, uz, publicMode(pendingMode_));
        else tr_.append(pendingT_, pendingZ_, f, uz, publicMode(pendingMode_));
    }

    // Samples strictly before tUpper (or up to and including it when inclusive).
    template <class F>
    void samplesUntil(double tUpper, bool inclusive, HMode m, F&& stateAt) {
        if (!o_.recordSamples) return;
        for (;;) {
            const double ts = sampleTime(nextSample_);
            if (ts > tUpper || (!inclusive && ts >= tUpper)) break;
            if (ts <= lastSample_) { ++nextSample_; continue; }
            sample(ts, stateAt(ts), m);
            ++nextSample_;
            if (ts >= o_.tEnd) break;
        }
    }

    bool emit(double t, EventKind kind, const State& z) {
        tr_.events.push_back({t, kind, z});
        if (observer_ && !observer_(tr_.events.back())) {
            tr_.stopReason = StopReason::Observer;
            return false;
        }
        if (static_cast<long>(tr_.events.size()) > o_.maxEvents) {
            tr_.stopReason = StopReason::EventLimit;
            return false;
        }
        return true;
    }

    // A non-finite state or one beyond the bound ends the run, each with its own reason.
    bool failed(const State& z) {
        if (!z.allFinite()) {
            tr_.stopReason = StopReason::NonFinite;
            return true;
        }
        const double bound = o_.divergenceBound;
        // Under PD y = ∫x dt is not part of the dynamics: it may grow without bound at rest.
        const bool yOk = p_.integralGain() == 0.0 || std::abs(z[0]) <= bound;
        if (yOk && std::abs(z[1]) <= bound && std::abs(z[2]) <= bound) return false;
        tr_.stopReason = StopReason::Diverged;
        return true;
    }

    // Ideal stick: v = 0, x constant, y grows at rate x until |u| = F_s (the paper's t_sf).
    bool stick(double& t, State& z, HMode& mode) {
        z[2] = 0.0;
        const double uz = sys_.u(z);
        // |u| beyond F_s at v = 0 (a reversal or start just past the border): it slips on at once
        // if u keeps moving outwards (u' = -K_i x while stuck); if u is on its way back into the
        // band the excursion ends within rounding, and the stick below accounts for it.
        const double uRate = -p_.integralGain() * z[1];
        if (std::abs(uz) > p_.Fs && !(uRate * uz < 0)) {
            mode = uz > 0 ? HMode::SlipPos : HMode::SlipNeg;
            dir_ = sign(uz);
            sample(t, z, mode);
            return emit(t, EventKind::BreakFree, z);
        }
        const double tb = breakFreeTime(p_, z);
        const double x = z[1];
        const double tBreak = t + std::max(0.0, tb);
        const double y0 = z[0], tStart = t;
        auto stateAt = [&](double ts) { return State(y0 + x * (ts - tStart), x, 0.0); };
        if (!(tBreak < o_.tEnd)) {
            samplesUntil(o_.tEnd, true, mode, stateAt);
            t = o_.tEnd;
            z = stateAt(t);
            tr_.stopReason = std::isinf(tb) ? StopReason::Settled : StopReason::EndTime;
            return false;
        }
        samplesUntil(tBreak, false, mode, stateAt);
        t = tBreak;
        z = stateAt(t);
        // Eq. (10): x > 0 drives y up until u = -F_s, so the mass breaks free towards v < 0.
        mode = x > 0 ? HMode::SlipNeg : HMode::SlipPos;
        dir_ = x > 0 ? -1 : +1;
        sample(t, z, mode);
        return emit(t, EventKind::BreakFree, z);
    }

    // Integrates one mode until a guard fires (then switches), t_end, or a stop.
    bool integrateMode(double& t, State& z, HMode& mode) {
        std::array<Guard, 3> guards;
        const int n = sys_.guards(mode, guards);
        // Armed: on the pre-crossing side. Pending: starting at zero with no clear rate; it fires
        // at the start if the first step finds it past its crossing (the flow leaves through it).
        enum class Arm { Off, Armed, Pending };
        std::array<Arm, 3> arm{};
        const State f = sys_.rhs(mode, z);
        // (Under PD y is not part of the dynamics and may be large: it does not set the scale.)
        const double zScale = p_.integralGain() != 0.0 ? z.cwiseAbs().maxCoeff()
                                                       : std::max(std::abs(z[1]), std::abs(z[2]));
        const double scale = 1e-13 * (1.0 + zScale + p_.Fs);
        const double rateScale = 1e-9 * (p_.Fs + std::abs(sys_.u(z)) + 1.0) / p_.m;
        for (int i = 0; i < n; ++i) {
            const Guard& gi = guards[i];
            const double g = gi(z);
            const double wScale = gi.w.cwiseAbs().maxCoeff() + 1.0;
            if (std::abs(g) <= scale * wScale) {
                // v = 0 inside the band only records a reversal: it never fires at its start.
                if (gi.id == GuardId::ZeroCross) { arm[i] = Arm::Off; continue; }
                if (gi.direction * gi.w.dot(f) > rateScale * wScale) return fire(gi, t, z, mode);
                arm[i] = Arm::Pending;
            } else {
                arm[i] = gi.direction * g < 0 ? Arm::Armed : Arm::Off;
            }
        }
        prop_->start(mode, t, z);
        long stepsHere = 0;
        for (;;) {
            if ((++stepsHere & 1023) == 0 && cancel_.cancelled()) {
                tr_.stopReason = StopReason::Cancelled;
                return false;
            }
            const double tStart = prop_->t1();
            const State zStart = prop_->z1();
            const State fStart = stepsHere == 1 ? f : prop_->f1();
            const StepStatus status = prop_->step(o_.tEnd, sys_.slopeStepBound(mode, zStart));
            if (status != StepStatus::Ok) {
                t = tStart;
                z = zStart;
                tr_.stopReason = status == StepStatus::NonFinite ? StopReason::NonFinite
                                                                 : StopReason::StepUnderflow;
                return false;
            }
            const double t0 = prop_->t0(), t1 = prop_->t1();
            const State& z1 = prop_->z1();
            const State f1 = prop_->f1();
            int which = -1;
            double tHit = kInf;
            for (int i = 0; i < n; ++i) {
                const Guard& gi = guards[i];
                if (arm[i] == Arm::Pending) {
                    if (gi.direction * gi(z1) <= 0) continue;
                    // Past after the first step: either the flow leaves through the guard at
                    // once (fire at the start), or it first moved away and came back (find a
                    // time on the pre-crossing side, nearest the step's middle, and locate the
                    // crossing after it).
                    double tPre = -1.0;
                    for (int k = 1; k <= 52 && tPre < 0; ++k) {
                        const double ts = t0 + (t1 - t0) * std::ldexp(1.0, -k);
                        if (ts <= t0) break;
                        if (gi.direction * gi(prop_->at(ts)) < 0) tPre = ts;
                    }
                    const double th = tPre < 0 ? t0 : locate(gi, mode, sys_, *prop_, tPre, t1);
                    if (th < tHit) { tHit = th; which = i; }
                    continue;
                }
                if (arm[i] != Arm::Armed) continue;
                double tEnd = t1;
                if (gi.direction * gi(z1) < 0) {
                    // Not past at the step's end: a crossing and return inside the step shows as
                    // the rate turning from approaching to receding; test the extremum.
                    const double r0 = gi.direction * gi.w.dot(fStart);
                    const double r1 = gi.direction * gi.w.dot(f1);
                    if (!(r0 > 0 && r1 < 0)) continue;
                    tEnd = extremumTime(gi, mode, sys_, *prop_, t0, t1);
                    if (gi.direction * gi(prop_->at(tEnd)) < 0) continue;
                }
                const double th = locate(gi, mode, sys_, *prop_, t0, tEnd);
                if (th < tHit) { tHit = th; which = i; }
            }
            if (which >= 0) {
                samplesUntil(tHit, false, mode, [&](double ts) { return prop_->at(ts); });
                t = tHit;
                z = tHit == t0 ? prop_->z0() : prop_->at(tHit);
                if (failed(z)) return false;
                return fire(guards[which], t, z, mode);
            }
            if (!z1.allFinite()) {
                t = t0;
                z = prop_->z0();
                tr_.stopReason = StopReason::NonFinite;
                return false;
            }
            samplesUntil(t1, true, mode, [&](double ts) { return prop_->at(ts); });
            t = t1;
            z = z1;
            if (failed(z)) return false;
            if (t >= o_.tEnd) { tr_.stopReason = StopReason::EndTime; return false; }
            for (int i = 0; i < n; ++i) {
                const double g = guards[i].direction * guards[i](z);
                if (arm[i] == Arm::Pending && g < 0) arm[i] = Arm::Armed;
                if (arm[i] == Arm::Off && g < 0) arm[i] = Arm::Armed;
            }
        }
    }

    // A sign change of v while moving: a reversal when the phase moved the other way.
    bool crossZero(double t, const State& z, int newSign) {
        const bool reversal = dir_ == -newSign;
        dir_ = newSign;
        return !reversal || emit(t, EventKind::Reversal, z);
    }

    // The mode switch at a guard crossing (see hybrid.h).
    bool fire(const Guard& g, double t, State& z, HMode& mode) {
        if (++switches_ > 4 * o_.maxEvents + 16) {
            tr_.stopReason = StopReason::EventLimit;
            return false;
        }
        const double Fs = p_.Fs, a = p_.alpha;
        std::optional<EventKind> kind;
        bool go = true;
        switch (g.id) {
        case GuardId::SlipEnd: {  // ideal: v reaches 0
            z[2] = 0.0;
            const double uz = sys_.u(z);
            if (mode == HMode::SlipPos && uz < -Fs) {
                mode = HMode::SlipNeg;
                go = crossZero(t, z, -1);
            } else if (mode == HMode::SlipNeg && uz > Fs) {
                mode = HMode::SlipPos;
                go = crossZero(t, z, +1);
            } else {
                mode = HMode::Stick;
                kind = EventKind::Stick;
            }
            break;
        }
        case GuardId::EnterBand: {  // Karnopp: |v| reaches alpha from outside
            const int side = mode == HMode::SlipPos ? 1 : -1;
            z[2] = side * a;
            const double uz = sys_.u(z);
            if (std::abs(uz) <= Fs) {
                mode = HMode::BandStuck;
                kind = EventKind::Stick;
            } else if (sign(uz) == side) {
                mode = sys_.slipOrEdge(side, uz);  // F_s < |u| < F_slip(alpha): on the edge
            } else {
                mode = side > 0 ? HMode::BandNeg : HMode::BandPos;  // driven through the band
            }
            break;
        }
        case GuardId::BreakPos:
        case GuardId::BreakNeg: {
            const int side = g.id == GuardId::BreakPos ? 1 : -1;
            const double uz = sys_.u(z);
            if (std::abs(z[2] - side * a) <= 1e-12 * a) {
                // Stuck on the edge it breaks free across: straight out of the band (or onto the
                // edge's sliding motion), never "stuck at speed".
                z[2] = side * a;
                mode = sys_.slipOrEdge(side, side * std::max(side * uz, Fs));
            } else {
                mode = side > 0 ? HMode::BandPos : HMode::BandNeg;
            }
            dir_ = side;
            kind = EventKind::BreakFree;
            break;
        }
        case GuardId::LeaveBand: {
            const int side = mode == HMode::BandPos ? 1 : -1;
            z[2] = side * a;
            mode = sys_.slipOrEdge(side, sys_.u(z));
            break;
        }
        case GuardId::LeaveEdge:
            z[2] = mode == HMode::EdgePos ? a : -a;
            mode = mode == HMode::EdgePos ? HMode::SlipPos : HMode::SlipNeg;
            break;
        case GuardId::Restick:
            mode = HMode::BandStuck;
            kind = EventKind::Stick;
            break;
        case GuardId::ZeroCross:
            z[2] = 0.0;
            go = crossZero(t, z, mode == HMode::BandPos ? +1 : -1);
            break;
        }
        if (kind == EventKind::Stick) dir_ = 0;
        sample(t, z, mode);
        if (!go) return false;
        if (kind && !emit(t, *kind, z)) return false;
        if (t >= o_.tEnd) { tr_.stopReason = StopReason::EndTime; return false; }
        return true;
    }

    const Parameters& p_;
    const SimulationOptions& o_;
    System sys_;
    const CancelToken& cancel_;
    const EventObserver& observer_;
    const SampleSink& sink_;
    double lastSample_ = -kInf;
    std::unique_ptr<Propagator> prop_;
    Trajectory tr_;
    long nextSample_ = 1;
    long switches_ = 0;
    int dir_ = 0;
    bool hasPending_ = false;
    double pendingT_ = 0.0;
    State pendingZ_ = State::Zero();
    HMode pendingMode_ = HMode::Stick;
};

}  // namespace

Trajectory simulateHybrid(const Parameters& p, const State& z0, const SimulationOptions& o,
                          Integrator integrator, const CancelToken& cancel,
                          const EventObserver& observer, const SampleSink& sink) {
    Engine engine(p, o, integrator, cancel, observer, sink);
    return engine.run(z0);
}

}  // namespace stickslip::detail
