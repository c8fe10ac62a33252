// Trust in every integrator: the event-located Karnopp engine (Dormand–Prince and exact) against a
// fine-step RK4 from general initial states, the edge's sliding motion, tangencies inside a step,
// non-finite values and step underflow as stop reasons, the RK4 step limits, map robustness, the
// paper's statements, and a randomized stress over the ranges the window allows.
#include "test_scale.h"
#include "tolerances.h"

#include "core/friction.h"
#include "core/geometry.h"
#include "core/iteration_map.h"
#include "core/linear_analysis.h"
#include "core/paper_tables.h"
#include "core/simulation.h"
#include "core/step_limits.h"

#include <QTest>

#include <unsupported/Eigen/MatrixFunctions>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace stickslip;

Q_DECLARE_METATYPE(stickslip::State)

namespace {

// Randomized test sizes scale with STICKSLIP_TEST_SCALE (test_scale.h; 0.2 under the sanitizers).
int scaled(int n, int atLeast) { return testscale::count(n, atLeast); }

std::string str(const State& z) {
    std::ostringstream o;
    o.precision(10);
    o << "(" << z[0] << ", " << z[1] << ", " << z[2] << ")";
    return o.str();
}

std::string describe(const Parameters& p) {
    std::ostringstream o;
    o << name(p.law) << " " << name(p.formulation) << " b=" << p.b << " Fs=" << p.Fs
      << " Fk=" << p.Fk << " v0=" << p.v0 << " alpha=" << p.alpha << " m=" << p.m
      << " Kp=" << p.Kp << " Ki=" << p.Ki << " Kd=" << p.Kd << " " << name(p.control);
    return o.str();
}

std::string kinds(const Trajectory& tr) {
    std::string s;
    for (const Event& e : tr.events) {
        if (!s.empty()) s += ' ';
        s += std::string(name(e.kind));
    }
    return s;
}

// Streams a run's samples without storing them: the sequence of modes (runs collapsed), the
// times of turning points of |v| near the band's edge (grazing entries), stuck samples outside
// the band, and whether any sample was not finite.
struct Recorder {
    double alpha = 0.0;
    std::vector<Mode> runs;
    std::vector<double> grazing;
    std::string stuckOutside;
    bool nonFinite = false;
    double a = -1.0, b = -1.0;  // |v| of the two previous samples
    double tb = 0.0;

    SampleSink sink() {
        return [this](double t, const State& z, double f, double u, Mode m) {
            if (!z.allFinite() || !std::isfinite(f) || !std::isfinite(u)) nonFinite = true;
            if (runs.empty() || runs.back() != m) runs.push_back(m);
            if (m == Mode::Stick && std::abs(z[2]) > alpha * (1 + 1e-12) && stuckOutside.empty())
                stuckOutside = "t = " + std::to_string(t) + ", v = " + std::to_string(z[2]);
            const double c = std::abs(z[2]);
            if (a >= 0 && b <= a && b <= c && std::abs(b - alpha) <= 0.05 * alpha) grazing.push_back(tb);
            a = b;
            b = c;
            tb = t;
        };
    }
};

struct Run {
    Trajectory tr;
    Recorder rec;
};

Run record(const Parameters& p, const State& z0, const SimulationOptions& o) {
    Run r;
    r.rec.alpha = p.alpha;
    r.tr = simulate(p, z0, o, {}, {}, r.rec.sink());
    return r;
}

// A seeded spread of general initial states: v != 0 inside and outside the band, both sides.
std::vector<State> generalStarts(const Parameters& p, int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uy(-0.02, 0.02), ux(-0.5, 0.5), uv(-1.0, 1.0),
        unit(0.0, 1.0);
    std::vector<State> out;
    for (int i = 0; i < n; ++i) {
        State z(uy(rng), ux(rng), uv(rng));
        const int kind = i % 5;
        if (kind == 1) z[2] = (unit(rng) * 2 - 1) * p.alpha;         // inside the band
        if (kind == 2) z[2] = (i % 2 ? 1 : -1) * p.alpha;            // on its edge
        if (kind == 3) z[2] = (i % 2 ? 1 : -1) * p.alpha * (1 + unit(rng));  // just outside
        if (z[2] == 0.0) z[2] = 0.5 * p.alpha;
        out.push_back(z);
    }
    return out;
}

struct Comparison {
    int runs = 0;
    int mismatched = 0;       // event or mode sequences differ
    int degenerate = 0;       // ... at a decision within the tolerance of its threshold
    double worstTime = 0.0;   // largest |t| difference of matched stick entries and reversals
    double worstBreakFree = 0.0;  // ... of matched break-free events
    double worstX = 0.0;      // largest |x| difference of matched stick entries
    std::string worstAt;      // where the worst time difference was
    std::string firstFailure;
};

// Was the decision at event k within `margin` of a threshold: |u| near F_s or F_slip(alpha) at
// the events around it (stick or pass, slip or edge), or a turning point of |v| near alpha
// (a grazing band entry) before it?
bool nearThreshold(const Parameters& p, const Run& run, std::size_t k, double margin) {
    const Trajectory& tr = run.tr;
    const auto near = [&](const Event& e) {
        const double u = std::abs(p.controlForce(e.z));
        return std::abs(u - p.Fs) <= margin * (p.Fs + 1.0) ||
               std::abs(u - slipForcePositive(p, p.alpha)) <= margin * (p.Fs + 1.0);
    };
    for (std::size_t j = (k > 0 ? k - 1 : 0); j <= k + 1 && j < tr.events.size(); ++j)
        if (near(tr.events[j])) return true;
    const double tLimit = k < tr.events.size() ? tr.events[k].t : tr.tStop;
    for (double t : run.rec.grazing)
        if (t <= tLimit + 1e-3) return true;
    return false;
}

}  // namespace

class TestEngine : public QObject {
    Q_OBJECT
private slots:
    void eventLocatedKarnoppMatchesFineRk4_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
            for (double b : {0.0, 2.0, 20.0})
                QTest::addRow("%s b=%g", std::string(name(law)).c_str(), b) << int(law) << b;
    }

    // Every event-located integrator sees the same physics as RK4 at h = 1e-5 s, only sharper.
    void eventLocatedKarnoppMatchesFineRk4() {
        QFETCH(int, law);
        QFETCH(double, b);
        Parameters p;
        p.law = SlipLaw(law);
        p.b = b;
        SimulationOptions fine;
        fine.integrator = Integrator::RK4;
        fine.step = 1e-5;
        fine.tEnd = 1.0;
        std::vector<Integrator> located{Integrator::DormandPrince};
        if (p.law != SlipLaw::Exponential) located.push_back(Integrator::Exact);

        const int n = scaled(500, 60);
        const std::vector<State> starts = generalStarts(p, n, 1234u + unsigned(law) * 7 + unsigned(b));
        std::vector<Comparison> cs(located.size());
        for (const State& z0 : starts) {
            const Run ref = record(p, z0, fine);
            for (std::size_t which = 0; which < located.size(); ++which) {
                Comparison& c = cs[which];
                const Integrator integrator = located[which];
                SimulationOptions o = fine;
                o.integrator = integrator;
                o.step = 1e-3;  // output spacing only
                const Run run = record(p, z0, o);
                ++c.runs;
                QCOMPARE(run.tr.stopReason, ref.tr.stopReason);
                EXPECT_TRUE_MSG(!run.rec.nonFinite, "a non-finite sample from " + str(z0));
                // Never "stuck at speed": a stuck sample is inside the band.
                EXPECT_TRUE_MSG(run.rec.stuckOutside.empty(),
                                std::string(name(integrator)) + ": stuck sample with |v| > alpha at " +
                                    run.rec.stuckOutside + " from " + str(z0));
                const Trajectory& tr = run.tr;
                if (kinds(tr) != kinds(ref.tr) || run.rec.runs != ref.rec.runs) {
                    ++c.mismatched;
                    std::size_t k = 0;
                    while (k < tr.events.size() && k < ref.tr.events.size() &&
                           tr.events[k].kind == ref.tr.events[k].kind)
                        ++k;
                    if (nearThreshold(p, run, k, tolerance::engineDecisionMargin) ||
                        nearThreshold(p, ref, k, tolerance::engineDecisionMargin)) {
                        ++c.degenerate;
                    } else if (c.firstFailure.empty()) {
                        c.firstFailure = "from " + str(z0) + ": " + std::string(name(integrator)) +
                                         " events [" + kinds(tr) + "], RK4 h=1e-5 [" +
                                         kinds(ref.tr) + "]";
                    }
                    continue;
                }
                for (std::size_t k = 0; k < tr.events.size(); ++k) {
                    const Event& e = tr.events[k];
                    const Event& r = ref.tr.events[k];
                    if (e.kind == EventKind::BreakFree) {
                        c.worstBreakFree = std::max(c.worstBreakFree, std::abs(e.t - r.t));
                    } else if (std::abs(e.t - r.t) > c.worstTime) {
                        c.worstTime = std::abs(e.t - r.t);
                        c.worstAt = std::string(name(e.kind)) + " at t = " + std::to_string(e.t) +
                                    ", z = " + str(e.z) + " from " + str(z0);
                    }
                    if (e.kind == EventKind::Stick)
                        c.worstX = std::max(c.worstX, std::abs(e.z[1] - r.z[1]));
                }
            }
        }
        for (std::size_t which = 0; which < located.size(); ++which) {
            const Comparison& c = cs[which];
            const Integrator integrator = located[which];
            const std::string what = describe(p) + ", " + std::string(name(integrator)) + ": ";
            qInfo("%s%d runs, %d differ (%d at a threshold), worst |dt| %.3g s (%s), break-free %.3g s, "
                  "worst |dx| %.3g m",
                  what.c_str(), c.runs, c.mismatched, c.degenerate, c.worstTime, c.worstAt.c_str(),
                  c.worstBreakFree, c.worstX);
            EXPECT_TRUE_MSG(c.firstFailure.empty(),
                            what + "event sequences differ away from any threshold: " + c.firstFailure);
            EXPECT_TRUE_MSG(c.degenerate <= std::max(2, c.runs / 50),
                            what + std::to_string(c.degenerate) +
                                " runs differ at a threshold, expected at most 2%");
            EXPECT_NEAR_MSG(what + "worst stick/reversal time difference", c.worstTime, 0.0,
                            tolerance::engineEventTime);
            EXPECT_NEAR_MSG(what + "worst break-free time difference", c.worstBreakFree, 0.0,
                            tolerance::engineBreakFreeTime);
            EXPECT_NEAR_MSG(what + "worst stick-entry position difference", c.worstX, 0.0,
                            tolerance::engineStickPosition);
        }
    }

    // Coulomb with large b: where F_s < u < F_slip(alpha) at the band's edge the motion slides on
    // |v| = alpha (it was an instantaneous Zeno loop until the event limit).
    void edgeSlidingIsAMode_data() {
        QTest::addColumn<double>("b");
        QTest::addColumn<int>("integrator");
        for (double b : {20.0, 50.0, 100.0})
            for (Integrator i : {Integrator::DormandPrince, Integrator::Exact})
                QTest::addRow("b=%g %s", b, std::string(name(i)).c_str()) << b << int(i);
    }
    void edgeSlidingIsAMode() {
        QFETCH(double, b);
        QFETCH(int, integrator);
        Parameters p;
        p.law = SlipLaw::Coulomb;
        p.b = b;
        const double fEdge = slipForcePositive(p, p.alpha);  // F_s + b alpha
        // On the upper edge with u half-way between F_s and F_slip(alpha), u rising.
        const double uStart = 0.5 * (p.Fs + fEdge);
        const double x0 = -0.01;  // u' = -K_i x - K_p alpha ≈ 1 N/s: tens of ms on the edge
        const State z0(-(uStart + p.Kp * x0 + p.Kd * p.alpha) / p.Ki, x0, p.alpha);
        QVERIFY(std::abs(p.controlForce(z0) - uStart) < 1e-12);
        SimulationOptions o;
        o.integrator = Integrator(integrator);
        o.step = 1e-4;
        o.tEnd = 5.0;
        const Trajectory tr = simulate(p, z0, o);
        QCOMPARE(tr.stopReason, StopReason::EndTime);
        EXPECT_TRUE_MSG(tr.events.size() < 200, "bounded events, got " + std::to_string(tr.events.size()));
        EXPECT_TRUE_MSG(tr.size() < 60000, "bounded samples, got " + std::to_string(tr.size()));
        std::size_t sliding = 0;
        double tLeave = -1;
        for (std::size_t i = 0; i < tr.size(); ++i) {
            // Sliding samples: on v = alpha, slipping, F_d = u (the samples where it enters and
            // leaves the edge carry the slip law's F_slip(alpha) instead).
            const bool onEdge = std::abs(tr.v[i] - p.alpha) <= 1e-15 &&
                                tr.mode[i] == Mode::SlipPositive &&
                                std::abs(tr.friction[i] - tr.u[i]) <= 1e-12;
            if (onEdge) {
                ++sliding;
                EXPECT_TRUE_MSG(tr.u[i] >= p.Fs - 1e-9 && tr.u[i] <= fEdge + 1e-9,
                                "u on the edge between F_s and F_slip(alpha)");
            } else if (tLeave < 0) {
                tLeave = tr.t[i];
            }
        }
        EXPECT_TRUE_MSG(sliding >= 10, "sliding samples on v = alpha, got " + std::to_string(sliding));
        // It leaves the edge where u reaches F_slip(alpha): u' = K_i |x| - K_p alpha from the start.
        const double uRate = -p.Ki * z0[1] - p.Kp * p.alpha;
        const double tExpected = (fEdge - uStart) / uRate;  // first order: u'' is small here
        EXPECT_NEAR_MSG("time the edge's sliding ends", tLeave, tExpected, 0.05 * tExpected + 2e-4);
        // The same physics from RK4 at a fine step: the orbit after 5 s agrees.
        SimulationOptions fine;
        fine.integrator = Integrator::RK4;
        fine.step = 1e-5;
        fine.tEnd = o.tEnd;
        fine.recordSamples = false;
        const Trajectory ref = simulate(p, z0, fine);
        QCOMPARE(kinds(tr), kinds(ref));
    }

    // An ideal slip that just dips through v = 0 between two step ends: the crossing is found at
    // the guard's extremum inside the step (guards were tested at step ends only).
    void tangencyInsideAStep_data() {
        QTest::addColumn<int>("formulation");
        QTest::addColumn<int>("integrator");
        for (Formulation f : {Formulation::Ideal, Formulation::KarnoppBand})
            for (Integrator i : {Integrator::DormandPrince, Integrator::Exact})
                QTest::addRow("%s %s", std::string(name(f)).c_str(), std::string(name(i)).c_str())
                    << int(f) << int(i);
    }
    void tangencyInsideAStep() {
        QFETCH(int, formulation);
        QFETCH(int, integrator);
        Parameters p;  // Table 2, stiction, b = 0
        p.formulation = Formulation(formulation);
        const double edge = p.formulation == Formulation::Ideal ? 0.0 : p.alpha;
        // The turning point of v at t = 0.05 s: v = edge - 1e-8 (just past the guard), v' = 0, so
        // u = F_slip(edge) with u' = -K_i x > 0.
        const double x = -0.1, vMin = edge - 1e-8;
        const double u = slipForcePositive(p, vMin);
        const double y = -(u + p.Kp * x + p.Kd * vMin) / p.Ki;
        // Slip+ is z' = A z + c (stiction, b = 0): run it backwards 0.05 s for the start.
        Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
        M(0, 1) = 1;
        M(1, 2) = 1;
        M(2, 0) = -p.Ki / p.m;
        M(2, 1) = -p.Kp / p.m;
        M(2, 2) = -p.Kd / p.m;
        M(2, 3) = -p.Fk / p.m;
        const Eigen::Vector4d zt(y, x, vMin, 1.0);
        const Eigen::Vector4d zs = (M * -0.05).exp() * zt;
        const State z0 = zs.head<3>();
        QVERIFY2(z0[2] > edge + 1e-3, "the start slips upwards of the guard");
        SimulationOptions o;
        o.integrator = Integrator(integrator);
        o.recordSamples = false;  // the longest steps the engine takes
        o.tEnd = 0.2;
        const Trajectory tr = simulate(p, z0, o);
        QVERIFY2(!tr.events.empty(), "the dip through the guard is an event");
        QCOMPARE(tr.events.front().kind, EventKind::Stick);
        // It crosses sqrt(2 * 1e-8 / v'') before the turning point; v'' = u'/m = K_i |x| / m.
        const double dt = std::sqrt(2e-8 / (p.Ki * std::abs(x) / p.m));
        EXPECT_NEAR_MSG("time of the crossing before the turning point", tr.events.front().t,
                        0.05 - dt, 0.1 * dt);
    }

    // A NaN or infinity is its own stop reason, never "diverged"; a tiny v0 on the ideal
    // exponential law runs to the end (its branch was evaluated past v = 0 and overflowed).
    void nonFiniteIsItsOwnStopReason() {
        Parameters p;
        p.law = SlipLaw::Exponential;
        p.v0 = 1e-5;
        p.formulation = Formulation::Ideal;
        SimulationOptions o;
        o.tEnd = 5.0;
        Recorder rec;
        rec.alpha = 1.0;
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o, {}, {}, rec.sink());
        QCOMPARE(tr.stopReason, StopReason::EndTime);
        QVERIFY(!rec.nonFinite);
        EXPECT_NEAR_MSG("stop time", tr.tStop, o.tEnd, 0);
        Trajectory made;
        made.stopReason = StopReason::NonFinite;
        made.tStop = 1.25;
        const std::string text = describeStop(made);
        EXPECT_TRUE_MSG(text.find("NaN or infinity") != std::string::npos &&
                            text.find("1.25") != std::string::npos &&
                            text.find("diverged") == std::string::npos,
                        "the non-finite message, got: " + text);
        QVERIFY(isFailure(StopReason::NonFinite));
        QVERIFY(!isFailure(StopReason::Settled));
    }

    // A step that cannot meet the tolerance is a stop reason ("step size underflow at t = ...").
    void stepUnderflowIsAStopReason() {
        Parameters p;
        p.formulation = Formulation::Ideal;
        p.law = SlipLaw::Exponential;
        SimulationOptions o;
        o.integrator = Integrator::DormandPrince;
        p.m = 1e-12;  // so stiff that a stable explicit step is below 1e-12 of the run
        const Trajectory tr = simulate(p, State(0, 0.2, 0.5), o);
        QCOMPARE(tr.stopReason, StopReason::StepUnderflow);
        const std::string text = describeStop(tr);
        EXPECT_TRUE_MSG(text.rfind("step size underflow at t = ", 0) == 0, "got: " + text);
        EXPECT_TRUE_MSG(tr.tStop < o.tEnd, "stopped early, at " + std::to_string(tr.tStop));
    }

    // RK4's stability limit against its closed forms: on the negative real axis h |lambda| =
    // 2.7852935634, on the imaginary axis h |lambda| = 2 sqrt(2).
    void rk4StabilityLimit() {
        Parameters p;
        p.control = Control::PD;
        p.Kd = 0;
        p.Kp = 10;
        p.b = 0;
        EXPECT_NEAR_MSG("imaginary pair ±i sqrt(10)", rk4StableStep(p), 2 * std::sqrt(2.0) / std::sqrt(10.0),
                        1e-9);
        Parameters q;
        q.control = Control::PD;
        q.Kp = 0.0;  // eigenvalues 0 and -K_d/m
        q.Kd = 50.0;
        q.m = 0.5;
        EXPECT_NEAR_MSG("real eigenvalue -100", rk4StableStep(q), 2.7852935634 / 100.0, 1e-9);
        // The paper's step is well inside; a mass of 1e-4 kg at h = 1e-3 s is refused, naming
        // the step, the largest usable step and the integrator that works.
        Parameters r;
        SimulationOptions o;
        QVERIFY(!validate(r, o));
        r.m = 1e-4;
        const auto e = validate(r, o);
        QVERIFY(e.has_value());
        QCOMPARE(e->parameter, std::string("step"));
        const std::string limit = std::to_string(rk4StableStep(r)).substr(0, 4);
        EXPECT_TRUE_MSG(e->message.find("step = 0.001 s") != std::string::npos &&
                            e->message.find("largest usable step is 2.78") != std::string::npos &&
                            e->message.find("dopri5") != std::string::npos,
                        "message names step, limit and integrator, got: " + e->message);
        o.integrator = Integrator::DormandPrince;
        QVERIFY(!validate(r, o));
        o.integrator = Integrator::RK4;
        o.step = 0.9 * rk4StableStep(r);
        QVERIFY(!validate(r, o));
        const Trajectory tr = simulate(r, State(0, 0.2, 0), o);
        QVERIFY(tr.stopReason != StopReason::Diverged);
    }

    // A step too large to resolve the band is a warning carried with the result.
    void bandWarningTravelsWithTheResult() {
        Parameters p;
        SimulationOptions o;
        o.tEnd = 2.0;
        QVERIFY(simulate(p, State(0, 0.2, 0), o).warnings.empty());  // the paper's setting
        p.alpha = 1e-5;
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
        QCOMPARE(tr.warnings.size(), std::size_t(1));
        EXPECT_TRUE_MSG(tr.warnings[0].find("too large to resolve the Karnopp band") != std::string::npos &&
                            tr.warnings[0].find("dopri5") != std::string::npos,
                        "warning text, got: " + tr.warnings[0]);
        EXPECT_TRUE_MSG(describeStop(tr).find("warning:") != std::string::npos,
                        "the stop line carries it: " + describeStop(tr));
        o.integrator = Integrator::DormandPrince;
        QVERIFY(simulate(p, State(0, 0.2, 0), o).warnings.empty());
        MapOptions mo = defaultMapOptions(p);
        mo.points = 4;
        QCOMPARE(iterationMap(p, mo).warnings.size(), std::size_t(1));
    }

    // The map's root search: NaN brackets dropped, a root at a grid point taken once, the fit
    // needs full rank and more than three points before it reports eps.
    void mapRootSearchIsRobust() {
        const auto line = [](double x) { return 0.3 - x; };  // map(x) - x of a map with x* = 0.3
        std::vector<MapPoint> pts;
        for (int i = 0; i <= 6; ++i) {
            const double x = 0.1 * i;
            pts.push_back({x, x + line(x), true});
        }
        std::vector<double> roots = mapRoots(pts, line);
        QCOMPARE(roots.size(), std::size_t(1));
        EXPECT_NEAR_MSG("root at a grid point", roots[0], 0.3, 1e-15);
        // A probe that does not return (NaN) inside the bracket drops it.
        std::vector<MapPoint> shifted;
        for (int i = 0; i <= 6; ++i) {
            const double x = 0.1 * i + 0.05;
            shifted.push_back({x, x + line(x), true});
        }
        roots = mapRoots(shifted, [&](double x) { return x > 0.27 && x < 0.33 ? std::nan("") : line(x); });
        QVERIFY(roots.empty());
        roots = mapRoots(shifted, line);
        QCOMPARE(roots.size(), std::size_t(1));
        EXPECT_NEAR_MSG("root inside a bracket", roots[0], 0.3, 1e-9);
        // A point that did not return breaks its brackets.
        shifted[3].returned = false;
        QVERIFY(mapRoots(shifted, line).empty());

        QVERIFY(!fitQuadratic({0.2, 0.2, 0.2, 0.2}, {0.1, 0.2, 0.3, 0.4}).valid);  // rank 1
        const QuadraticFit three = fitQuadratic({0.1, 0.2, 0.3}, {0.15, 0.2, 0.22});
        QVERIFY(three.valid);
        QVERIFY(!three.hasResidual);
        const FitFixedPoint f3 = fitFixedPoint(three, 0.2);
        QVERIFY(f3.found);
        QVERIFY(std::isinf(f3.epsilon));
        const QuadraticFit four = fitQuadratic({0.1, 0.2, 0.3, 0.4}, {0.15, 0.2, 0.22, 0.26});
        QVERIFY(four.hasResidual);
        QVERIFY(std::isfinite(fitFixedPoint(four, 0.2).epsilon));
    }

    // PD with K_p = K_d = 0 is a double eigenvalue at 0: x grows as v0 t, unstable.
    void linearVerdictAtZeroGains() {
        Parameters p;
        p.control = Control::PD;
        p.Kp = 0;
        p.Kd = 0;
        QCOMPARE(analyseLinear(p).stability, Stability::Unstable);
        p.Kd = 1;
        QCOMPARE(analyseLinear(p).stability, Stability::Marginal);
        p.Kd = 0;
        p.Kp = 1;
        QCOMPARE(analyseLinear(p).stability, Stability::Marginal);
        Parameters q;  // PID with K_i = 0: a simple zero unless K_p = 0 doubles it
        q.Ki = 0;
        QCOMPARE(analyseLinear(q).stability, Stability::Marginal);
        q.Kp = 0;
        QCOMPARE(analyseLinear(q).stability, Stability::Unstable);
        Parameters r;  // Table 2 is exactly marginal: K_d K_p = m K_i
        QCOMPARE(analyseLinear(r).stability, Stability::Marginal);
        r.Ki = 101;
        QCOMPARE(analyseLinear(r).stability, Stability::Unstable);
        r.Ki = 99;
        QCOMPARE(analyseLinear(r).stability, Stability::Stable);
    }

    // After breaking free in the direction it was creeping, a later sign change of v without a
    // stick is a reversal (it was never reported).
    void reversalAfterSameDirectionBreakFree() {
        Parameters p;
        p.law = SlipLaw::Coulomb;
        // Stuck on the lower edge v = -alpha with x > 0, u just above -F_s and falling: it breaks
        // free downwards, and a weakly damped loop reverses it without a stick.
        p.Kp = 14;
        p.Kd = 1.9;
        p.Ki = 158.5;
        const double x = 0.23, v = -p.alpha;
        const double y = -(-p.Fs + 1e-3 + p.Kp * x + p.Kd * v) / p.Ki;
        const State z0(y, x, v);
        for (Integrator i : {Integrator::DormandPrince, Integrator::Exact, Integrator::RK4}) {
            SimulationOptions o;
            o.integrator = i;
            o.step = 1e-5;
            o.tEnd = 1.5;
            const Trajectory tr = simulate(p, z0, o);
            const std::string k = kinds(tr);
            EXPECT_TRUE_MSG(k == "breakfree reversal reversal",
                            std::string(name(i)) + ": expected a break-free and two reversals, got [" + k + "]");
            // The first reversal is the one after the break-free (x < 0, v rising through 0).
            EXPECT_NEAR_MSG(std::string(name(i)) + ": time of the first reversal", tr.events[1].t,
                            0.71855, tolerance::engineEventTime);
        }
    }

    // The paper's statements not tested elsewhere.
    void limitCycleShrinksAsDampingRises() {
        // Table 4 (stiction, b = 0, 1, 2) and Table 5 (exponential v0 = 0.1, b = 0, 1): the map's
        // fixed point falls as b rises, and the map's slope there is below one (a stable cycle).
        const auto fixedPoint = [](SlipLaw law, double b, Formulation f) {
            Parameters p;
            p.law = law;
            p.b = b;
            p.formulation = f;
            MapOptions o = defaultMapOptions(p);
            if (f == Formulation::KarnoppBand) o.simulation.integrator = Integrator::DormandPrince;
            const MapResult r = iterationMap(p, o);
            if (r.fixedPoints.size() != 1)
                QTest::qFail(("one fixed point expected for " + describe(p) + ", got " +
                              std::to_string(r.fixedPoints.size())).c_str(), __FILE__, __LINE__);
            return r.fixedPoints.empty() ? FixedPoint{} : r.fixedPoints.front();
        };
        for (Formulation f : {Formulation::KarnoppBand, Formulation::Ideal}) {
            double previous = 1e9;
            for (double b : {0.0, 1.0, 2.0}) {
                const FixedPoint fp = fixedPoint(SlipLaw::Stiction, b, f);
                EXPECT_TRUE_MSG(fp.x < previous, "stiction cycle shrinks with b: b = " + std::to_string(b));
                EXPECT_TRUE_MSG(std::abs(fp.slope) < 1, "stable cycle at b = " + std::to_string(b) +
                                                            ", slope " + std::to_string(fp.slope));
                previous = fp.x;
            }
            const FixedPoint e0 = fixedPoint(SlipLaw::Exponential, 0.0, f);
            const FixedPoint e1 = fixedPoint(SlipLaw::Exponential, 1.0, f);
            EXPECT_TRUE_MSG(e1.x < e0.x, "exponential cycle shrinks with b");
            EXPECT_TRUE_MSG(std::abs(e0.slope) < 1 && std::abs(e1.slope) < 1, "stable exponential cycles");
        }
        // The ideal model's stiction cycles are smaller than the Karnopp band's (the band creeps).
        for (double b : {0.0, 1.0, 2.0})
            EXPECT_TRUE_MSG(fixedPoint(SlipLaw::Stiction, b, Formulation::Ideal).x <
                                fixedPoint(SlipLaw::Stiction, b, Formulation::KarnoppBand).x,
                            "ideal stiction cycle below the Karnopp band's at b = " + std::to_string(b));
    }

    // Stiction with F_k = F_s is the Coulomb law: no limit cycle in the ideal model, the map
    // below the diagonal everywhere.
    void stictionWithEqualLevelsIsCoulomb() {
        for (double b : {0.0, 2.0}) {
            Parameters p;
            p.formulation = Formulation::Ideal;
            p.Fk = p.Fs;
            p.b = b;
            const MapResult r = iterationMap(p, defaultMapOptions(p));
            QVERIFY(r.fixedPoints.empty());
            for (const MapPoint& pt : r.points)
                EXPECT_TRUE_MSG(pt.returned && pt.next < pt.x, "below the diagonal at x = " + std::to_string(pt.x));
            Parameters c = p;
            c.law = SlipLaw::Coulomb;
            const MapResult rc = iterationMap(c, defaultMapOptions(c));
            for (std::size_t i = 0; i < r.points.size(); ++i)
                EXPECT_NEAR_MSG("the same map as Coulomb", r.points[i].next, rc.points[i].next, 1e-9);
        }
    }

    // Near the origin a trajectory stuck in S1 breaks free into N and sticks next in S2.
    void nearTheOriginS1ThenNThenS2() {
        for (Formulation f : {Formulation::Ideal, Formulation::KarnoppBand}) {
            Parameters p;
            p.formulation = f;
            State z0 = mapStartState(p, 0.05);  // stuck in S1 just inside its upper border
            z0[0] -= 1e-4;
            QCOMPARE(classify(p, z0), Region::S1);
            SimulationOptions o;
            o.integrator = Integrator::DormandPrince;
            o.step = 1e-3;
            o.tEnd = 10.0;
            bool brokeFree = false;
            const Trajectory tr = simulate(p, z0, o, {}, [&](const Event& e) {
                if (e.kind == EventKind::BreakFree) brokeFree = true;
                return !(brokeFree && e.kind == EventKind::Stick);
            });
            QVERIFY(brokeFree);
            QCOMPARE(tr.events.back().kind, EventKind::Stick);
            EXPECT_TRUE_MSG(tr.events.back().z[1] < 0, "the next stick is in S2 (x < 0)");
            // Every sample after the break-free and before the stick moves with v < 0 (region N).
            const double t0 = tr.events[tr.events.size() - 2].t, t1 = tr.events.back().t;
            for (std::size_t i = 0; i < tr.size(); ++i)
                if (tr.t[i] > t0 + 1e-9 && tr.t[i] < t1 - 1e-9)
                    EXPECT_TRUE_MSG(classify(p, tr.state(i)) == Region::N,
                                    std::string(name(f)) + ": in N at t = " + std::to_string(tr.t[i]));
        }
    }

    // Cancellation stops the switched engine at once: set from the observer at the first event,
    // the run ends there.
    void cancellationStopsTheSwitchedEnginePromptly() {
        for (Integrator i : {Integrator::DormandPrince, Integrator::Exact}) {
            Parameters p;
            SimulationOptions o;
            o.integrator = i;
            o.tEnd = 200.0;
            std::atomic<bool> flag{false};
            double tCancel = -1;
            const Trajectory tr = simulate(p, State(0, 0.2, 0), o, CancelToken(&flag), [&](const Event& e) {
                if (tCancel < 0) { tCancel = e.t; flag = true; }
                return true;
            });
            QCOMPARE(tr.stopReason, StopReason::Cancelled);
            EXPECT_NEAR_MSG(std::string(name(i)) + ": stop time after cancelling", tr.tStop, tCancel, 1e-9);
        }
    }

    // Randomized stress over the ranges the window allows, extremes included: every run ends
    // with a stop reason, in bounded steps and events, with no NaN or infinity in any output.
    void randomizedStress() {
        std::mt19937_64 rng(20261216u);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const auto pick = [&](double lo, double hi, bool log) {
            const double r = unit(rng);
            if (r < 0.1) return lo;  // the extremes, often
            if (r < 0.2) return hi;
            const double f = unit(rng);
            return log ? lo * std::pow(hi / lo, f) : lo + (hi - lo) * f;
        };
        const int sets = scaled(300, 40);
        int runs = 0;
        for (int k = 0; k < sets; ++k) {
            Parameters p;
            p.law = SlipLaw(k % 3);
            p.control = k % 7 == 0 ? Control::PD : Control::PID;
            p.formulation = k % 2 ? Formulation::Ideal : Formulation::KarnoppBand;
            p.m = pick(0.1, 10, true);
            p.Fs = pick(0.1, 20, false);
            const double r = unit(rng);
            p.Fk = r < 0.15 ? p.Fs : (r < 0.3 ? 0.0 : p.Fs * unit(rng));  // F_k = F_s, F_k = 0
            p.b = pick(0, 20, false);
            p.v0 = pick(1e-3, 1, true);
            p.alpha = pick(1e-6, 1e-1, true);
            p.Kp = pick(0.1, 100, false);
            p.Ki = pick(0, 300, false);  // includes unstable linear loops (K_d K_p < m K_i)
            p.Kd = pick(0, 100, false);
            const State z0(pick(-2, 2, false), pick(-5, 5, false), pick(-3, 3, false));
            std::vector<Integrator> integrators{Integrator::DormandPrince};
            if (p.law != SlipLaw::Exponential) integrators.push_back(Integrator::Exact);
            if (p.formulation == Formulation::KarnoppBand) integrators.push_back(Integrator::RK4);
            for (Integrator integrator : integrators) {
                SimulationOptions o;
                o.integrator = integrator;
                o.tEnd = k % 25 == 0 ? 200.0 : 10.0;  // now and then the longest run
                o.step = integrator == Integrator::RK4 ? 1e-5 : 1e-3;
                if (o.tEnd == 200.0 && integrator == Integrator::RK4) o.tEnd = 20.0;
                if (validate(p, o)) {
                    o.step = std::min(o.step, 0.5 * rk4StableStep(p));
                    if (o.tEnd / o.step > 2e7) o.tEnd = 2e7 * o.step;
                }
                if (auto e = validate(p, o)) QFAIL(("valid set refused: " + e->message).c_str());
                Recorder rec;
                rec.alpha = p.formulation == Formulation::KarnoppBand ? p.alpha : 0.0;
                const Trajectory tr = simulate(p, z0, o, {}, {}, rec.sink());
                ++runs;
                const std::string what = describe(p) + " " + std::string(name(integrator)) + " from " + str(z0);
                EXPECT_TRUE_MSG(!rec.nonFinite, what + ": a non-finite sample");
                EXPECT_TRUE_MSG(tr.stopReason != StopReason::NonFinite, what + ": " + describeStop(tr));
                EXPECT_TRUE_MSG(tr.stopReason != StopReason::StepUnderflow, what + ": " + describeStop(tr));
                EXPECT_TRUE_MSG(static_cast<long>(tr.events.size()) <= o.maxEvents + 1, what + ": events bounded");
                EXPECT_TRUE_MSG(tr.steps <= static_cast<long>(5e7), what + ": steps bounded, got " + std::to_string(tr.steps));
                EXPECT_TRUE_MSG(std::isfinite(tr.tStop) && tr.tStop <= o.tEnd, what + ": stop time");
                EXPECT_TRUE_MSG(rec.stuckOutside.empty(), what + ": stuck outside the band at " + rec.stuckOutside);
                for (const Event& e : tr.events) EXPECT_TRUE_MSG(e.z.allFinite() && std::isfinite(e.t), what + ": event");
                if (p.control == Control::PID && p.Ki > 0 && k % 5 == 0) {
                    MapOptions mo = defaultMapOptions(p);
                    mo.points = 6;
                    mo.threads = 1;
                    mo.simulation.integrator = integrator;
                    mo.simulation.step = o.step;
                    mo.simulation.tEnd = 20.0;
                    if (validate(p, mo)) continue;
                    const MapResult m = iterationMap(p, mo);
                    for (const MapPoint& pt : m.points)
                        EXPECT_TRUE_MSG(!pt.returned || std::isfinite(pt.next), what + ": map point");
                    for (const FixedPoint& fp : m.fixedPoints)
                        EXPECT_TRUE_MSG(std::isfinite(fp.x), what + ": map fixed point");
                }
            }
        }
        qInfo("%d runs over %d parameter sets", runs, sets);
    }

    // Regressions found by review: a mode that starts on a guard with the flow moving away and
    // coming back within the first step (it looped at one instant until the event limit).
    void startOnAGuardMovingAwayThenBack_data() {
        QTest::addColumn<int>("formulation");
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("fk");
        QTest::addColumn<double>("b");
        QTest::addColumn<State>("z0");
        QTest::addColumn<QString>("firstEvents");
        QTest::addColumn<double>("tFirst");
        // Ideal: v = 0 with u just beyond F_s but falling back into the band: a 2e-8 s slip, then
        // a stick.
        QTest::newRow("ideal stiction Fk=Fs") << int(Formulation::Ideal) << int(SlipLaw::Stiction)
                                              << 4.0 << 0.0 << State(0.14000001, -1, 0)
                                              << QString("stick") << 2e-8;
        // Karnopp band, Coulomb b = 0 (F_slip(alpha) = F_s) on the edge with u just above F_s.
        QTest::newRow("karnopp coulomb b=0 edge") << int(Formulation::KarnoppBand) << int(SlipLaw::Coulomb)
                                                  << 2.0 << 0.0 << State(-0.14011, 1, 0.001)
                                                  << QString("stick") << 2e-5;
        // Karnopp band, stuck with u grazing F_s: it breaks free and re-sticks once.
        QTest::newRow("karnopp u grazing Fs") << int(Formulation::KarnoppBand) << int(SlipLaw::Stiction)
                                              << 2.0 << 0.0 << State(-0.04004497996010001, -5.02e-5, 5e-4)
                                              << QString("breakfree stick") << 3.8e-4;
    }
    void startOnAGuardMovingAwayThenBack() {
        QFETCH(int, formulation);
        QFETCH(int, law);
        QFETCH(double, fk);
        QFETCH(double, b);
        QFETCH(State, z0);
        QFETCH(QString, firstEvents);
        QFETCH(double, tFirst);
        Parameters p;
        p.formulation = Formulation(formulation);
        p.law = SlipLaw(law);
        p.Fk = fk;
        p.b = b;
        for (Integrator i : {Integrator::DormandPrince, Integrator::Exact}) {
            SimulationOptions o;
            o.integrator = i;
            o.tEnd = 0.01;
            o.step = 1e-4;
            const Trajectory tr = simulate(p, z0, o);
            const std::string what = std::string(name(i)) + " " + describe(p) + ": ";
            QCOMPARE(tr.stopReason, StopReason::EndTime);
            EXPECT_TRUE_MSG(kinds(tr).rfind(firstEvents.toStdString(), 0) == 0 && tr.events.size() <= 4,
                            what + "events [" + kinds(tr) + "], expected [" + firstEvents.toStdString() + " ...]");
            EXPECT_NEAR_MSG(what + "first event time", tr.events.front().t, tFirst, 0.1 * tFirst);
            EXPECT_TRUE_MSG(tr.size() < 200, what + "samples " + std::to_string(tr.size()));
            for (std::size_t k = 1; k < tr.size(); ++k)
                EXPECT_TRUE_MSG(tr.t[k] > tr.t[k - 1], what + "sample times strictly increase at " +
                                                           std::to_string(tr.t[k]));
        }
    }

    // RK4 ends with the time it stopped at, even when it stores no samples.
    void rk4StopTimeWithoutSamples() {
        Parameters p;
        p.Kd = 0;  // K_d K_p < m K_i: the linear loop is unstable
        SimulationOptions o;
        o.tEnd = 20;
        o.recordSamples = false;
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
        QCOMPARE(tr.stopReason, StopReason::Diverged);
        o.integrator = Integrator::DormandPrince;
        const Trajectory ref = simulate(p, State(0, 0.2, 0), o);
        EXPECT_NEAR_MSG("RK4 stop time against Dormand-Prince", tr.tStop, ref.tStop, 2e-3);
        EXPECT_TRUE_MSG(describeStop(tr).find("t = 0 s") == std::string::npos, describeStop(tr));
    }

    // Under PD, y is not part of the dynamics: a mass at rest in E_PD is settled, not diverged.
    void pdAtRestIsSettled() {
        for (Formulation f : {Formulation::KarnoppBand, Formulation::Ideal}) {
            std::vector<Integrator> all{Integrator::DormandPrince, Integrator::Exact};
            if (f == Formulation::KarnoppBand) all.push_back(Integrator::RK4);
            for (Integrator i : all) {
                Parameters p;
                p.control = Control::PD;
                p.formulation = f;
                p.Kp = 0.01;
                p.Kd = 0.01;
                SimulationOptions o;
                o.integrator = i;
                o.step = 1.0;
                o.tEnd = 3e6;  // y = 0.39 t passes the bound 1e6 at t = 2.6e6 s
                const Trajectory tr = simulate(p, State(0, 0.39, 0), o);
                EXPECT_TRUE_MSG(tr.stopReason == StopReason::Settled,
                                std::string(name(f)) + " " + std::string(name(i)) + ": " + describeStop(tr));
            }
        }
    }

    // The underflow limit does not depend on t_end when the dynamics ask for small steps.
    void underflowIndependentOfEndTime() {
        Parameters p;
        p.formulation = Formulation::Ideal;
        p.law = SlipLaw::Exponential;
        p.v0 = 1e-8;
        SimulationOptions o;
        o.integrator = Integrator::DormandPrince;
        o.recordSamples = false;
        o.tEnd = 1e4;
        std::atomic<bool> stop{false};
        // Stop after 5 s of motion: the question is only whether the first seconds fail.
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o, CancelToken(&stop), [&](const Event& e) {
            if (e.t > 5.0) stop = true;
            return true;
        });
        EXPECT_TRUE_MSG(tr.stopReason == StopReason::Cancelled, describeStop(tr));
    }
};

QTEST_APPLESS_MAIN(TestEngine)
#include "tst_engine.moc"
