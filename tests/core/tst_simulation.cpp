// simulate(): samples, events, stop reasons; PD trajectories end in E_PD (paper, PD section).
#include "test_scale.h"
#include "tolerances.h"

#include "core/friction.h"
#include "core/geometry.h"
#include "core/simulation.h"

#include <QTest>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

using namespace stickslip;

class TestSimulation : public QObject {
    Q_OBJECT
private slots:
    void rk4HasOneSamplePerStep() {
        SimulationOptions o;
        o.step = 1e-3;
        o.tEnd = 2.0;
        const Trajectory tr = simulate(Parameters{}, State(0, 0.2, 0), o);
        QCOMPARE(tr.size(), std::size_t(2001));
        EXPECT_NEAR_MSG("last sample time", tr.t.back(), 2.0, 0);
        QCOMPARE(tr.stopReason, StopReason::EndTime);
        QCOMPARE(tr.integrator, Integrator::RK4);
    }

    void stickEventsAlternateSidesInTheLimitCycle() {
        // Fig. 6: under PID with stiction the mass sticks on both sides of the origin.
        SimulationOptions o;
        o.tEnd = 20;
        for (Formulation f : {Formulation::KarnoppBand, Formulation::Ideal}) {
            Parameters p;
            p.formulation = f;
            const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
            int positive = 0, negative = 0;
            for (const Event& e : tr.events)
                if (e.kind == EventKind::Stick && e.t > 10) (e.z[1] > 0 ? positive : negative)++;
            EXPECT_TRUE_MSG(positive >= 2 && negative >= 2,
                            std::string(name(f)) + ": sticks on both sides, got " +
                                std::to_string(positive) + " and " + std::to_string(negative));
        }
    }

    // RK4 decides a stick entry at the first sample inside the band with |u| <= F_s. From slipping
    // starts whose first event is a stick, that sample at h = 1e-3 comes at most
    // rk4StickLateSteps steps after the entry located at h = 1e-5, at the same x to the step's
    // resolution. (A stage that straddles the band edge already feels the band's force, so the
    // sample just after the entry can still lie just outside the band; later sticks drift apart
    // by such step noise, cycle after cycle.)
    void rk4StickEntryMatchesAFineStep_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
            for (double b : {0.0, 2.0})
                QTest::newRow((std::string(name(law)) + " b=" + std::to_string(int(b))).c_str())
                    << int(law) << b;
    }
    void rk4StickEntryMatchesAFineStep() {
        QFETCH(int, law);
        QFETCH(double, b);
        Parameters p;
        p.law = SlipLaw(law);
        p.b = b;
        SimulationOptions coarse;
        coarse.tEnd = 3.0;
        coarse.step = 1e-3;
        coarse.recordSamples = false;
        SimulationOptions fine = coarse;
        fine.step = 1e-5;
        auto firstEvent = [&](const State& z0, const SimulationOptions& o) {
            const Trajectory tr = simulate(p, z0, o);
            return tr.events.empty() ? Event{-1.0, EventKind::Reversal, State::Zero()}
                                     : tr.events.front();
        };
        for (const State& z0 : {State(0, 0.3, -0.5), State(0.01, 0.2, -0.3), State(0.02, 0.1, -0.4),
                                State(0, 0.3, -0.3), State(0, -0.1, 0.6)}) {
            const Event c = firstEvent(z0, coarse), f = firstEvent(z0, fine);
            const std::string what = "first stick from (" + std::to_string(z0[0]) + ", " +
                                     std::to_string(z0[1]) + ", " + std::to_string(z0[2]) + ")";
            QVERIFY2(f.t > 0 && c.kind == EventKind::Stick && f.kind == EventKind::Stick,
                     (what + ": the first event is a stick at both steps").c_str());
            const double latest = f.t + tolerance::rk4StickLateSteps * coarse.step;
            EXPECT_TRUE_MSG(c.t >= f.t - tolerance::rk4EventDrift &&
                                c.t <= latest + tolerance::rk4EventDrift,
                            what + ": at h = 1e-3 at t = " + std::to_string(c.t) +
                                " s, expected in [" + std::to_string(f.t) + ", " +
                                std::to_string(latest) + "] s (entry at h = 1e-5, plus " +
                                std::to_string(tolerance::rk4StickLateSteps) + " steps)");
            EXPECT_NEAR_MSG(what + ", x (m)", c.z[1], f.z[1], tolerance::rk4StickX);
        }
    }

    // Issue 6, item 8: the mass sticks while creeping at v < 0 inside the band, breaks free the way
    // it was creeping (x > 0 drives u down to -F_s), slides to x < 0 and turns round there with
    // |u| > F_s, without sticking: that turn is a reversal.
    void reversalAfterSameDirectionBreakFreeIsReported() {
        const Parameters p;  // Table 2, stiction
        const State z0(-0.09, 1.0, -0.002);  // u = -0.98 N: decelerates into the band and sticks
        SimulationOptions o;
        o.tEnd = 1.5;
        const Trajectory tr = simulate(p, z0, o);
        std::string kinds;
        for (const Event& e : tr.events) kinds += (kinds.empty() ? "" : " ") + std::string(name(e.kind));
        QCOMPARE(QString::fromStdString(kinds), QString("stick breakfree reversal"));
        const Event& stuck = tr.events[0];
        const Event& free = tr.events[1];
        const Event& reversal = tr.events[2];
        EXPECT_TRUE_MSG(stuck.z[2] < 0 && free.z[2] < 0,
                        "stuck and breaking free while creeping at v < 0");
        EXPECT_TRUE_MSG(p.controlForce(free.z) < -p.Fs, "breaks free towards v < 0 (u < -F_s)");
        // Reported at the first sample with v > 0, the sample before has v < 0 ...
        const auto k = static_cast<std::size_t>(std::lround(reversal.t / o.step));
        EXPECT_NEAR_MSG("reversal at a sample time (s)", tr.t[k], reversal.t, 0.0);
        EXPECT_TRUE_MSG(tr.v[k - 1] < 0 && tr.v[k] > 0 && reversal.z[2] == tr.v[k],
                        "v changes sign within the step that ends at the reversal");
        EXPECT_TRUE_MSG(std::abs(p.controlForce(reversal.z)) > p.Fs, "turns with |u| > F_s");
        // ... and the zero crossing of v, resolved at h = 1e-6, lies within that step.
        SimulationOptions fine = o;
        fine.step = 1e-6;
        double crossing = -1, tPrev = 0, vPrev = 0;
        auto findCrossing = [&](double t, const State& z, double, double, Mode) {
            if (crossing < 0 && t > free.t && vPrev < 0 && z[2] >= 0)
                crossing = tPrev + (t - tPrev) * vPrev / (vPrev - z[2]);
            tPrev = t;
            vPrev = z[2];
        };
        const Trajectory ref = simulate(p, z0, fine, {}, {}, findCrossing);
        EXPECT_TRUE_MSG(crossing > reversal.t - o.step - tolerance::rk4EventDrift &&
                            crossing <= reversal.t + tolerance::rk4EventDrift,
                        "v = 0 at t = " + std::to_string(crossing) +
                            " s (h = 1e-6), expected within the step ending at the reversal, t = " +
                            std::to_string(reversal.t) + " s");
        int reversals = 0;
        for (const Event& e : ref.events) reversals += e.kind == EventKind::Reversal;
        QCOMPARE(reversals, 1);
    }

    // The event rule of the RK4 path (core/rk4_karnopp.h), recomputed from the samples, from a
    // seeded spread of general states (v != 0, inside and outside the band, both sides) for
    // each law and b in {0, 2, 20}: the same events at the same samples, and every sample's mode
    // the Karnopp band's for its v and u.
    void rk4EventsFollowTheDirectionRule() {
        std::mt19937_64 random(20240601);
        auto uniform = [&](double lo, double hi) {
            return lo + (hi - lo) * static_cast<double>(random() >> 11) * 0x1p-53;
        };
        const int n = testscale::count(300, 12);
        int reversals = 0, sameDirectionBreakFrees = 0;
        for (int i = 0; i < n; ++i) {
            Parameters p;
            p.law = SlipLaw(i % 3);
            p.b = std::array<double, 3>{0.0, 2.0, 20.0}[(i / 3) % 3];
            const double v = i % 4 == 0 ? uniform(-p.alpha, p.alpha) : uniform(-1.0, 1.0);
            const State z0(uniform(-0.1, 0.1), uniform(-0.6, 0.6), v);
            SimulationOptions o;
            o.tEnd = 3.0;
            const Trajectory tr = simulate(p, z0, o);
            const std::string from = std::string(name(p.law)) + " b=" + std::to_string(p.b) +
                                     " from (" + std::to_string(z0[0]) + ", " +
                                     std::to_string(z0[1]) + ", " + std::to_string(z0[2]) + ")";
            QCOMPARE(tr.size(), std::size_t(tr.steps + 1));
            std::vector<std::pair<std::size_t, EventKind>> expected;
            int sign = tr.v[0] > 0 ? 1 : (tr.v[0] < 0 ? -1 : 0);
            auto direction = [](Mode m) {
                return m == Mode::SlipPositive ? 1 : (m == Mode::SlipNegative ? -1 : 0);
            };
            int dir = direction(tr.mode[0]);
            for (std::size_t k = 0; k < tr.size(); ++k) {
                const double vk = tr.v[k], uk = tr.u[k];
                EXPECT_TRUE_MSG(std::isfinite(vk) && std::isfinite(uk) && std::isfinite(tr.friction[k]),
                                from + ": finite samples");
                EXPECT_NEAR_MSG(from + ": u of the sample (N)", uk, p.controlForce(tr.state(k)), 0.0);
                const Mode mode = vk > p.alpha    ? Mode::SlipPositive
                                  : vk < -p.alpha ? Mode::SlipNegative
                                  : std::abs(uk) <= p.Fs ? Mode::Stick
                                  : uk > 0 ? Mode::SlipPositive : Mode::SlipNegative;
                EXPECT_TRUE_MSG(tr.mode[k] == mode, from + ": the Karnopp mode at t = " +
                                                        std::to_string(tr.t[k]));
                if (k == 0) continue;
                const Mode before = tr.mode[k - 1];
                if (mode == Mode::Stick && before != Mode::Stick) {
                    expected.push_back({k, EventKind::Stick});
                    dir = 0;
                } else if (mode != Mode::Stick && before == Mode::Stick) {
                    expected.push_back({k, EventKind::BreakFree});
                    dir = direction(mode);
                    sameDirectionBreakFrees += dir * vk > 0;
                }
                const int s = vk > 0 ? 1 : (vk < 0 ? -1 : 0);
                if (s != 0 && s != sign) {
                    if (mode != Mode::Stick) {
                        if (dir == -s) expected.push_back({k, EventKind::Reversal});
                        dir = s;
                    }
                    sign = s;
                }
            }
            auto list = [&](auto&& kindAt, std::size_t count) {
                std::string out;
                for (std::size_t j = 0; j < count; ++j) out += " " + std::string(name(kindAt(j)));
                return out;
            };
            EXPECT_TRUE_MSG(tr.events.size() == expected.size(),
                            from + ": events" +
                                list([&](std::size_t j) { return tr.events[j].kind; }, tr.events.size()) +
                                ", expected" +
                                list([&](std::size_t j) { return expected[j].second; }, expected.size()));
            for (std::size_t j = 0; j < expected.size(); ++j) {
                const Event& e = tr.events[j];
                const std::size_t k = expected[j].first;
                EXPECT_TRUE_MSG(e.kind == expected[j].second && e.t == tr.t[k] &&
                                    e.z == tr.state(k),
                                from + ": event " + std::to_string(j + 1) + " is " +
                                    std::string(name(expected[j].second)) + " at t = " +
                                    std::to_string(tr.t[k]) + ", got " +
                                    std::string(name(e.kind)) + " at t = " + std::to_string(e.t));
                reversals += e.kind == EventKind::Reversal;
            }
        }
        // The spread covers what the rule is about.
        EXPECT_TRUE_MSG(reversals > 0 && sameDirectionBreakFrees > 0,
                        "the states include reversals (" + std::to_string(reversals) +
                            ") and break-frees the way the mass creeps (" +
                            std::to_string(sameDirectionBreakFrees) + ")");
    }

    // The RK4 loop and slipForce() use the same law: the friction of every slipping sample
    // outside the band is F_slip(v) (the exponential law's through a series, to rounding).
    void rk4FrictionIsTheSlipLaw_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("v0");
        for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
            for (double b : {0.0, 2.0})
                QTest::newRow((std::string(name(law)) + " b=" + std::to_string(int(b))).c_str())
                    << int(law) << b << 0.1;
        QTest::newRow("exponential v0=1e-3") << int(SlipLaw::Exponential) << 0.0 << 1e-3;
    }
    void rk4FrictionIsTheSlipLaw() {
        QFETCH(int, law);
        QFETCH(double, b);
        QFETCH(double, v0);
        Parameters p;
        p.law = SlipLaw(law);
        p.b = b;
        p.v0 = v0;
        for (double h : {1e-3, 1e-4}) {
            SimulationOptions o;
            o.step = h;
            o.tEnd = 5.0;
            const Trajectory tr = simulate(p, State(0, 0.3, 0.5), o);
            double worst = 0;
            std::size_t slipping = 0;
            for (std::size_t i = 0; i < tr.size(); ++i) {
                if (std::abs(tr.v[i]) <= p.alpha) continue;
                ++slipping;
                const double expected = slipForce(p, tr.v[i]);
                worst = std::max(worst, std::abs(tr.friction[i] - expected) / std::abs(expected));
            }
            QVERIFY2(slipping > tr.size() / 4, "the run slips");
            EXPECT_NEAR_MSG("largest relative difference from F_slip(v) at h = " +
                                std::to_string(h),
                            worst, 0.0, p.law == SlipLaw::Exponential ? tolerance::rk4SlipLaw : 0.0);
        }
    }

    void pdTrajectoriesEndInEquilibriumSet_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<int>("formulation");
        for (int law = 0; law < 3; ++law)
            for (int f = 0; f < 2; ++f)
                QTest::newRow((std::string(name(SlipLaw(law))) + " " +
                               std::string(name(Formulation(f)))).c_str())
                    << law << f;
    }
    void pdTrajectoriesEndInEquilibriumSet() {
        QFETCH(int, law);
        QFETCH(int, formulation);
        Parameters p;
        p.control = Control::PD;
        p.Kd = 1.0;
        p.law = SlipLaw(law);
        p.formulation = Formulation(formulation);
        SimulationOptions o;
        o.tEnd = 30;
        const Interval e = equilibriumSetPD(p);
        for (double x0 : {-2.0, -0.9, 0.7, 1.5, 3.0})
            for (double v0 : {-2.0, 0.0, 1.0}) {
                const Trajectory tr = simulate(p, State(0, x0, v0), o);
                const std::string where = "from (" + std::to_string(x0) + ", " + std::to_string(v0) + ")";
                EXPECT_TRUE_MSG(e.contains(tr.x.back()), "ends with |x| <= F_s/K_p " + where +
                                                             ", x = " + std::to_string(tr.x.back()));
                EXPECT_TRUE_MSG(std::abs(tr.v.back()) <= p.alpha, "ends at rest " + where);
                EXPECT_TRUE_MSG(tr.mode.back() == Mode::Stick, "ends stuck " + where);
            }
    }

    void divergenceStops() {
        Parameters p;
        p.Kd = 1.0;  // K_d K_p = 10 < m K_i = 100: the linear loop is unstable
        p.law = SlipLaw::Coulomb;
        p.Fs = 0.0;
        SimulationOptions o;
        o.tEnd = 1000;
        o.divergenceBound = 1e3;
        for (Integrator i : {Integrator::RK4, Integrator::Exact}) {
            p.formulation = i == Integrator::RK4 ? Formulation::KarnoppBand : Formulation::Ideal;
            o.integrator = i;
            const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
            QCOMPARE(tr.stopReason, StopReason::Diverged);
            QVERIFY(tr.t.back() < 1000);
        }
    }

    void eventLimitStops() {
        Parameters p;
        SimulationOptions o;
        o.maxEvents = 5;
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
        QCOMPARE(tr.stopReason, StopReason::EventLimit);
        QCOMPARE(tr.events.size(), std::size_t(6));
        QVERIFY(!describeStop(tr).empty());
    }

    void cancellationStops() {
        std::atomic<bool> flag{true};
        SimulationOptions o;
        o.tEnd = 1000;
        o.step = 1e-4;
        const Trajectory tr = simulate(Parameters{}, State(0, 0.2, 0), o, CancelToken(&flag));
        QCOMPARE(tr.stopReason, StopReason::Cancelled);
        QVERIFY(tr.t.back() < 1.0);
    }

    void invalidInputThrows() {
        Parameters p;
        p.m = -1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, simulate(p, State(0, 0.2, 0), {}));
    }
};

QTEST_GUILESS_MAIN(TestSimulation)
#include "tst_simulation.moc"
