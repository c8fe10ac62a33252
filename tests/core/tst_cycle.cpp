// The limit-cycle report (core/cycle.h) against independent figures: a long run's stick entries,
// the iteration map's fixed points and slopes, and verdicts of known cases; the alpha sweep that
// tells a physical cycle from the band's.
#include "tolerances.h"

#include "core/cycle.h"
#include "core/iteration_map.h"
#include "core/paper_tables.h"
#include "core/simulation.h"

#include <QTest>

#include <atomic>

using namespace stickslip;

Q_DECLARE_METATYPE(stickslip::Parameters)
Q_DECLARE_METATYPE(stickslip::State)
Q_DECLARE_METATYPE(stickslip::Integrator)
Q_DECLARE_METATYPE(stickslip::CycleVerdict)
Q_DECLARE_METATYPE(stickslip::CycleOrigin)

namespace {

Parameters paperCase(const char* id) {
    const PaperCase* c = findPaperCase(id);
    if (!c) qFatal("no paper case %s", id);
    return c->parameters();
}

Parameters ideal(Parameters p) {
    p.formulation = Formulation::Ideal;
    return p;
}

// The last full period of a long run, read from its stick and break-free events alone.
struct LongRunPeriod {
    bool found = false;
    double amplitude = 0, period = 0, dwellPositive = 0, stickXNegative = 0, slipNegative = 0;
};

LongRunPeriod lastPeriod(const Parameters& p, const State& z0, Integrator integrator, double tEnd) {
    SimulationOptions o;
    o.integrator = integrator;
    o.tEnd = tEnd;
    o.step = 1e-3;
    o.recordSamples = false;
    const Trajectory tr = simulate(p, z0, o);
    std::vector<std::size_t> s1;
    for (std::size_t i = 0; i < tr.events.size(); ++i)
        if (tr.events[i].kind == EventKind::Stick && tr.events[i].z[1] > 0) s1.push_back(i);
    LongRunPeriod r;
    if (s1.size() < 3) return r;
    const std::size_t a = s1[s1.size() - 2], b = s1.back();
    r.amplitude = tr.events[b].z[1];
    r.period = tr.events[b].t - tr.events[a].t;
    for (std::size_t i = a + 1; i < b; ++i) {
        const Event& e = tr.events[i];
        if (e.kind == EventKind::BreakFree && r.dwellPositive == 0) {
            r.dwellPositive = e.t - tr.events[a].t;
            for (std::size_t k = i + 1; k < b; ++k)
                if (tr.events[k].kind == EventKind::Stick) {
                    r.slipNegative = tr.events[k].t - e.t;
                    r.stickXNegative = tr.events[k].z[1];
                    break;
                }
        }
    }
    r.found = true;
    return r;
}

}  // namespace

class TestCycle : public QObject {
    Q_OBJECT

private slots:
    void againstLongRun_data() {
        QTest::addColumn<Parameters>("p");
        QTest::addColumn<Integrator>("integrator");
        QTest::addColumn<bool>("accelerate");
        QTest::addColumn<double>("amplitudeTol");
        QTest::addColumn<double>("timeTol");
        const double sa = tolerance::cycleSmoothAmplitude, st = tolerance::cycleSmoothTime;
        QTest::newRow("table4-b0 ideal exact") << ideal(paperCase("table4-b0")) << Integrator::Exact << true << sa << st;
        QTest::newRow("table4-b2 ideal exact") << ideal(paperCase("table4-b2")) << Integrator::Exact << true << sa << st;
        QTest::newRow("table5-b0-v0.10 ideal dopri5") << ideal(paperCase("table5-b0-v0.10")) << Integrator::DormandPrince
                                                     << true << sa << st;
        QTest::newRow("table4-b1 karnopp exact, no map") << paperCase("table4-b1") << Integrator::Exact << false << sa << st;
        QTest::newRow("table4-b0 karnopp rk4") << paperCase("table4-b0") << Integrator::RK4 << true
                                               << tolerance::cycleRk4Amplitude << tolerance::cycleRk4Time;
    }
    void againstLongRun() {
        QFETCH(Parameters, p);
        QFETCH(Integrator, integrator);
        QFETCH(bool, accelerate);
        QFETCH(double, amplitudeTol);
        QFETCH(double, timeTol);
        const State z0(0.0, 0.1, 0.0);
        CycleOptions o = defaultCycleOptions(p);
        o.simulation.integrator = integrator;
        o.accelerate = accelerate;
        const CycleReport r = limitCycle(p, z0, o);
        EXPECT_TRUE_MSG(r.verdict == CycleVerdict::LimitCycle, "expected a limit cycle, got: " + r.reason);
        QCOMPARE(r.sectionPeriod, 1);
        const LongRunPeriod run = lastPeriod(p, z0, integrator, 600.0);
        QVERIFY2(run.found, "the long run has fewer than three stick entries in S1");
        EXPECT_NEAR_MSG("amplitude (x at the S1 stick entry)", r.amplitude, run.amplitude, amplitudeTol);
        EXPECT_NEAR_MSG("x at the S1 stick entry of the period", r.stickXPositive, run.amplitude, amplitudeTol);
        EXPECT_NEAR_MSG("x at the S2 stick entry", r.stickXNegative, run.stickXNegative, amplitudeTol);
        EXPECT_NEAR_MSG("period", r.period, run.period, timeTol);
        EXPECT_NEAR_MSG("dwell in S1", r.dwellPositive, run.dwellPositive, timeTol);
        EXPECT_NEAR_MSG("slip from S1 to S2", r.slipNegative, run.slipNegative, timeTol);
        // One period: the two sides' stick and slip times add up to it.
        EXPECT_NEAR_MSG("dwell + slip on both sides", r.dwellPositive + r.dwellNegative + r.slipNegative + r.slipPositive,
                        r.period, timeTol);
        QVERIFY(r.peakX >= std::abs(r.stickXNegative) - 1e-12 && r.peakX >= r.amplitude - 1e-12);
        QVERIFY(r.peakV > 0);
        QVERIFY2(!r.periodSamples.t.empty(), "the period's samples were not recorded");
        EXPECT_NEAR_MSG("samples span one period", r.periodSamples.t.back(), r.period, 1e-9 + o.simulation.step);
        QVERIFY(r.cyclesToConverge >= 1);
        QVERIFY(r.multiplier && std::abs(*r.multiplier) < 1.0);
    }

    // The multiplier is the slope of the iteration map at its fixed point.
    void multiplierIsTheMapSlope() {
        const Parameters p = ideal(paperCase("table4-b2"));
        const CycleReport r = limitCycle(p, State(0.0, 0.3, 0.0), defaultCycleOptions(p));
        QVERIFY2(r.verdict == CycleVerdict::LimitCycle, r.reason.c_str());
        const MapResult map = iterationMap(p, defaultMapOptions(p));
        QCOMPARE(map.fixedPoints.size(), std::size_t(1));
        EXPECT_NEAR_MSG("cycle amplitude against the map's fixed point", r.amplitude, map.fixedPoints[0].x,
                        tolerance::cycleSmoothAmplitude);
        QVERIFY(r.multiplier.has_value());
        EXPECT_NEAR_MSG("multiplier against the map's slope", *r.multiplier, map.fixedPoints[0].slope,
                        tolerance::cycleMultiplier);
    }

    void verdicts_data() {
        QTest::addColumn<Parameters>("p");
        QTest::addColumn<State>("z0");
        QTest::addColumn<CycleVerdict>("expected");
        Parameters coulomb = paperCase("table3-b2");
        QTest::newRow("ideal Coulomb settles") << ideal(coulomb) << State(0, 0.2, 0) << CycleVerdict::Settles;
        QTest::newRow("Karnopp Coulomb cycles") << coulomb << State(0, 0.2, 0) << CycleVerdict::LimitCycle;
        Parameters unstable;
        unstable.Ki = 300;  // K_d K_p = 100 < m K_i = 300
        QTest::newRow("unstable loop, Karnopp") << unstable << State(0, 0.2, 0) << CycleVerdict::Unstable;
        QTest::newRow("unstable loop, ideal") << ideal(unstable) << State(0, 0.2, 0) << CycleVerdict::Unstable;
        Parameters slow;
        slow.Ki = 120;  // just past Routh–Hurwitz: grows by a few per cent a turn
        QTest::newRow("slowly growing, ideal") << ideal(slow) << State(0, 0.2, 0) << CycleVerdict::Unstable;
        Parameters pd;
        pd.control = Control::PD;
        QTest::newRow("PD stuck from the start") << ideal(pd) << State(0, 0.2, 0) << CycleVerdict::Settles;
        QTest::newRow("PD slips, then sticks in E_PD") << ideal(pd) << State(0, 1.0, 0) << CycleVerdict::Settles;
        QTest::newRow("PD Karnopp sticks in E_PD") << pd << State(0, 1.0, 0) << CycleVerdict::Settles;
    }
    void verdicts() {
        QFETCH(Parameters, p);
        QFETCH(State, z0);
        QFETCH(CycleVerdict, expected);
        const CycleReport r = limitCycle(p, z0, defaultCycleOptions(p));
        EXPECT_TRUE_MSG(r.verdict == expected, "expected " + std::string(name(expected)) + ", got " +
                                                   std::string(name(r.verdict)) + ": " + r.reason);
        if (expected == CycleVerdict::Unstable && r.growthRatio) QVERIFY(std::abs(*r.growthRatio) > 1.0);
    }

    void cancelled() {
        std::atomic<bool> stop{true};
        const Parameters p;
        const CycleReport r = limitCycle(p, State(0, 0.2, 0), defaultCycleOptions(p), CancelToken(&stop));
        QVERIFY(r.cancelled);
    }

    void realOrTheBands_data() {
        QTest::addColumn<QString>("id");
        QTest::addColumn<CycleOrigin>("expected");
        for (const char* id : {"table4-b0", "table4-b1", "table4-b2"}) QTest::newRow(id) << QString(id) << CycleOrigin::Physical;
        for (const char* id : {"table3-b0", "table3-b2"}) QTest::newRow(id) << QString(id) << CycleOrigin::BandArtefact;
    }
    void realOrTheBands() {
        QFETCH(QString, id);
        QFETCH(CycleOrigin, expected);
        const Parameters p = paperCase(id.toStdString().c_str());
        const BandOrigin o = bandOrigin(p, State(0, 0.2, 0), defaultBandOriginOptions(p));
        EXPECT_TRUE_MSG(o.origin == expected, "expected " + std::string(name(expected)) + ", got " + o.summary);
        QVERIFY(!o.summary.empty());
        QVERIFY(o.sweep.size() >= 2);
        QCOMPARE(o.sweep.front().alpha, p.alpha);
        for (std::size_t i = 1; i < o.sweep.size(); ++i) QVERIFY(o.sweep[i].alpha < o.sweep[i - 1].alpha);
        if (expected == CycleOrigin::Physical) {
            QVERIFY(o.ideal.verdict == CycleVerdict::LimitCycle);
            // The band enlarges the cycle; shrinking alpha brings it down towards the ideal one.
            QVERIFY(o.sweep.back().amplitude < o.sweep.front().amplitude);
            QVERIFY(o.sweep.back().amplitude > o.ideal.amplitude);
        } else {
            QVERIFY(o.ideal.verdict == CycleVerdict::Settles);
        }
    }

    // The Karnopp Coulomb cycle at alpha = 1e-3 is the map's small stable fixed point near
    // 0.029 m (b = 0), below the map's default range [0.1, 0.45] m.
    void karnoppCoulombFixedPoint() {
        const Parameters p = paperCase("table3-b0");
        const BandOrigin o = bandOrigin(p, State(0, 0.2, 0), defaultBandOriginOptions(p));
        MapOptions m = defaultMapOptions(p);
        m.from = 0.005;
        m.to = 0.1;
        m.points = 20;
        m.simulation.integrator = Integrator::Exact;
        const MapResult map = iterationMap(p, m);
        QCOMPARE(map.fixedPoints.size(), std::size_t(1));
        QVERIFY(map.fixedPoints[0].stable);
        EXPECT_NEAR_MSG("the band's Coulomb fixed point (m)", map.fixedPoints[0].x, 0.029, 0.001);
        EXPECT_NEAR_MSG("the alpha sweep's first cycle against the map", o.sweep.front().amplitude, map.fixedPoints[0].x,
                        tolerance::cycleSmoothAmplitude);
    }
};

QTEST_GUILESS_MAIN(TestCycle)
#include "tst_cycle.moc"
