// The ideal formulation against closed forms, the exact propagator against Dormand–Prince, and
// the Karnopp band converging to the ideal model as alpha -> 0.
#include "tolerances.h"

#include "core/geometry.h"
#include "core/iteration_map.h"
#include "core/simulation.h"

#include <QTest>

#include <cmath>

using namespace stickslip;

namespace {

Parameters ideal(SlipLaw law, double b) {
    Parameters p;
    p.law = law;
    p.b = b;
    p.formulation = Formulation::Ideal;
    return p;
}

SimulationOptions tight(Integrator integrator, double tEnd) {
    SimulationOptions o;
    o.integrator = integrator;
    o.tEnd = tEnd;
    o.step = 1e-3;
    o.relTol = 1e-12;
    o.absTol = 1e-14;
    return o;
}

}  // namespace

class TestFormulations : public QObject {
    Q_OBJECT
private slots:
    void idealCoulombHasNoLimitCycle_data() {
        QTest::addColumn<double>("b");
        QTest::newRow("b=0") << 0.0;
        QTest::newRow("b=1") << 1.0;
        QTest::newRow("b=2") << 2.0;
    }
    void idealCoulombHasNoLimitCycle() {
        QFETCH(double, b);
        const Parameters p = ideal(SlipLaw::Coulomb, b);
        const MapResult r = iterationMap(p, defaultMapOptions(p));
        for (const MapPoint& pt : r.points) {
            QVERIFY2(pt.returned, "every x_i returns to S1");
            EXPECT_TRUE_MSG(pt.next < pt.x, "ideal Coulomb map below the diagonal at x = " +
                                                std::to_string(pt.x) + ", next = " +
                                                std::to_string(pt.next));
        }
        QVERIFY2(r.fixedPoints.empty(), "no limit cycle: the map has no fixed point in the range");
        // Homogeneity: with F_slip(0+) = F_s the map is linear through the origin.
        EXPECT_NEAR_MSG("ideal Coulomb intercept a0", r.fit.a0, 0.0, tolerance::idealCoulombIntercept);
        EXPECT_NEAR_MSG("ideal Coulomb curvature a2", r.fit.a2, 0.0, tolerance::idealCoulombIntercept);
    }

    void exactAgreesWithDormandPrince_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        QTest::addColumn<int>("control");
        QTest::newRow("stiction b=0 PID") << int(SlipLaw::Stiction) << 0.0 << int(Control::PID);
        QTest::newRow("stiction b=2 PID") << int(SlipLaw::Stiction) << 2.0 << int(Control::PID);
        QTest::newRow("coulomb b=1 PID") << int(SlipLaw::Coulomb) << 1.0 << int(Control::PID);
        QTest::newRow("stiction b=0 PD") << int(SlipLaw::Stiction) << 0.0 << int(Control::PD);
    }
    void exactAgreesWithDormandPrince() {
        QFETCH(int, law);
        QFETCH(double, b);
        QFETCH(int, control);
        Parameters p = ideal(SlipLaw(law), b);
        p.control = Control(control);
        if (p.control == Control::PD) p.Kd = 1.0;  // underdamped: several half-cycles
        const State z0(0.0, p.control == Control::PD ? 1.5 : 0.3, 0.0);
        const Trajectory exact = simulate(p, z0, tight(Integrator::Exact, 5.0));
        const Trajectory dopri = simulate(p, z0, tight(Integrator::DormandPrince, 5.0));
        QCOMPARE(exact.events.size(), dopri.events.size());
        QVERIFY(exact.events.size() >= 2);
        for (std::size_t i = 0; i < exact.events.size(); ++i) {
            QCOMPARE(int(exact.events[i].kind), int(dopri.events[i].kind));
            EXPECT_NEAR_MSG("event time (s) #" + std::to_string(i), exact.events[i].t,
                            dopri.events[i].t, tolerance::exactVsDopri);
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR_MSG("event state #" + std::to_string(i), exact.events[i].z[k],
                                dopri.events[i].z[k], tolerance::exactVsDopri);
        }
        QCOMPARE(exact.size(), dopri.size());
        for (std::size_t i = 0; i < exact.size(); ++i) {
            EXPECT_NEAR_MSG("sample time (s)", exact.t[i], dopri.t[i], 1e-12);
            EXPECT_NEAR_MSG("x at t = " + std::to_string(exact.t[i]), exact.x[i], dopri.x[i],
                            tolerance::exactVsDopri);
            EXPECT_NEAR_MSG("v at t = " + std::to_string(exact.t[i]), exact.v[i], dopri.v[i],
                            tolerance::exactVsDopri);
        }
    }

    // Inside S the mass stays put and y grows at rate x until the closed-form t_sf.
    void stickPhaseEndsAtClosedFormBreakFree_data() {
        QTest::addColumn<int>("integrator");
        QTest::addColumn<double>("x0");
        QTest::newRow("exact, S1") << int(Integrator::Exact) << 0.1;
        QTest::newRow("exact, S2") << int(Integrator::Exact) << -0.15;
        QTest::newRow("dopri5, S1") << int(Integrator::DormandPrince) << 0.1;
    }
    void stickPhaseEndsAtClosedFormBreakFree() {
        QFETCH(int, integrator);
        QFETCH(double, x0);
        const Parameters p = ideal(SlipLaw::Stiction, 0.0);
        const State z0(-(p.Kp / p.Ki) * x0, x0, 0.0);  // on the band's centre line
        QCOMPARE(classify(p, z0), x0 > 0 ? Region::S1 : Region::S2);
        const double tsf = breakFreeTime(p, z0);
        EXPECT_NEAR_MSG("t_sf (s)", tsf, (p.Fs / p.Ki) / std::abs(x0), 1e-15);
        const Trajectory tr = simulate(p, z0, tight(Integrator(integrator), 2.0));
        QVERIFY(!tr.events.empty());
        QCOMPARE(int(tr.events.front().kind), int(EventKind::BreakFree));
        EXPECT_NEAR_MSG("break-free time (s)", tr.events.front().t, tsf, tolerance::closedForm);
        for (std::size_t i = 0; i < tr.size() && tr.t[i] < tsf; ++i) {
            QCOMPARE(tr.v[i], 0.0);
            QCOMPARE(tr.x[i], x0);
            EXPECT_NEAR_MSG("stuck y(t)", tr.y[i], z0[0] + x0 * tr.t[i], tolerance::closedForm);
        }
    }

    // PD, no damping, Coulomb: each half-cycle is a cosine about -sign(v) F_s/K_p, so the
    // amplitude drops by 2F_s/K_p per half period pi/omega, and the mass sticks once
    // |K_p x| <= F_s.
    void coulombHalfCyclesMatchClosedForm_data() {
        QTest::addColumn<int>("integrator");
        QTest::newRow("exact") << int(Integrator::Exact);
        QTest::newRow("dopri5") << int(Integrator::DormandPrince);
    }
    void coulombHalfCyclesMatchClosedForm() {
        QFETCH(int, integrator);
        Parameters p = ideal(SlipLaw::Coulomb, 0.0);
        p.control = Control::PD;
        p.Kd = 0.0;
        const double x0 = 3.0, w = std::sqrt(p.Kp / p.m), d = 2 * p.Fs / p.Kp;
        const Trajectory tr = simulate(p, State(0, x0, 0), tight(Integrator(integrator), 5.0));
        QCOMPARE(tr.events.size(), std::size_t(4));
        for (int k = 1; k <= 4; ++k) {
            const Event& e = tr.events[k - 1];
            QCOMPARE(int(e.kind), int(k < 4 ? EventKind::Reversal : EventKind::Stick));
            EXPECT_NEAR_MSG("half-cycle end time (s)", e.t, k * M_PI / w, tolerance::closedForm);
            EXPECT_NEAR_MSG("half-cycle end x (m)", e.z[1], (k % 2 ? -1 : 1) * (x0 - k * d),
                            tolerance::closedForm);
        }
        QCOMPARE(tr.stopReason, StopReason::Settled);
        QVERIFY(equilibriumSetPD(p).contains(tr.x.back()));
    }

    // alpha -> 0: the event-located Karnopp band converges to the ideal map.
    void karnoppBandApproachesIdeal() {
        Parameters p;
        p.law = SlipLaw::Stiction;
        p.b = 2.0;
        SimulationOptions o;
        o.integrator = Integrator::DormandPrince;
        o.tEnd = 60;
        const double xi = 0.3;
        Parameters pi = p;
        pi.formulation = Formulation::Ideal;
        const MapStep idealStep = mapNext(pi, xi, o);
        QVERIFY(idealStep.returned);
        double previous = 1e9;
        for (double alpha : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
            p.alpha = alpha;
            const MapStep s = mapNext(p, xi, o);
            QVERIFY(s.returned);
            const double gap = std::abs(s.next - idealStep.next);
            EXPECT_TRUE_MSG(gap < previous, "the gap to the ideal map shrinks with alpha = " +
                                                std::to_string(alpha) + ": " + std::to_string(gap));
            previous = gap;
        }
        EXPECT_TRUE_MSG(previous < 1e-4, "alpha = 1e-6 is within 1e-4 m of the ideal map, gap " +
                                             std::to_string(previous));
        // The fixed-step RK4 map at the paper's alpha and h lies near the event-located one.
        p.alpha = 1e-3;
        SimulationOptions rk4 = o;
        rk4.integrator = Integrator::RK4;
        EXPECT_NEAR_MSG("RK4 vs event-located Karnopp map at x = 0.3 m", mapNext(p, xi, rk4).next,
                        mapNext(p, xi, o).next, 3e-3);
    }

    // With the band crossings located, the Karnopp map has no step noise: one fixed point.
    void eventLocatedKarnoppMapIsSmooth() {
        Parameters p;
        p.b = 2.0;
        MapOptions o = defaultMapOptions(p);
        o.simulation.integrator = Integrator::DormandPrince;
        const MapResult r = iterationMap(p, o);
        QCOMPARE(r.fixedPoints.size(), std::size_t(1));
        EXPECT_NEAR_MSG("Table 4 b = 2 limit cycle (m)", r.fixedPoints[0].x, 0.136, 0.003 + 0.003);
        QVERIFY(r.fixedPoints[0].stable);
        // A smooth map has second differences of one sign on a uniform grid; the fixed-step
        // map's step noise flips their sign from point to point.
        auto signFlips = [](const MapResult& m) {
            int flips = 0;
            double previous = 0;
            for (std::size_t i = 1; i + 1 < m.points.size(); ++i) {
                const double d2 = m.points[i + 1].next - 2 * m.points[i].next + m.points[i - 1].next;
                if (i > 1 && (d2 > 0) != (previous > 0)) ++flips;
                previous = d2;
            }
            return flips;
        };
        EXPECT_TRUE_MSG(signFlips(r) == 0, "event-located map is smooth, second differences flip "
                                               + std::to_string(signFlips(r)) + " times");
        o.simulation.integrator = Integrator::RK4;
        EXPECT_TRUE_MSG(signFlips(iterationMap(p, o)) > 5, "the fixed-step map shows step noise");
    }
};

QTEST_GUILESS_MAIN(TestFormulations)
#include "tst_formulations.moc"
