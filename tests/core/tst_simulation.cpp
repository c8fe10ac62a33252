// simulate(): samples, events, stop reasons; PD trajectories end in E_PD (paper, PD section).
#include "tolerances.h"

#include "core/geometry.h"
#include "core/simulation.h"

#include <QTest>

#include <atomic>
#include <thread>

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
            for (const Event& e : tr.events)
                if (e.kind == EventKind::Stick && f == Formulation::KarnoppBand)
                    QVERIFY(std::abs(e.z[2]) <= p.alpha && std::abs(p.controlForce(e.z)) <= p.Fs);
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
