// The limit-cycle report (core/cycle.h) against independent figures: a long run's stick entries,
// the iteration map's fixed points and slopes, and verdicts of known cases; the alpha sweep that
// tells a physical cycle from the band's.
#include "test_scale.h"
#include "tolerances.h"

#include "core/attractors.h"
#include "core/cycle.h"
#include "core/iteration_map.h"
#include "core/paper_tables.h"
#include "core/simulation.h"

#include <QTest>

#include <atomic>
#include <random>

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
        // The report is the motion on the band whatever `accelerate` says (issue: the v = 0 map
        // gave 0.22575 m and an asymmetric cycle for Table 2, the motion 0.23071 m).
        QTest::newRow("table2 karnopp dopri5") << Parameters{} << Integrator::DormandPrince << true << sa << st;
        // The band's Coulomb cycle converges at 0.83 a turn of 5.9 s: the budget of 400 s ends
        // first, the amplitude is the sections' geometric limit and the period the last turn's.
        QTest::newRow("table3-b0 karnopp coulomb dopri5") << paperCase("table3-b0") << Integrator::DormandPrince << true
                                                          << sa << 1e-4;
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

    // The Karnopp Coulomb cycle at alpha = 1e-3 (b = 0) is the motion's: 0.0400 m, the fixed
    // point of the motion's section map (break-free from the creep at v = alpha), not the paper's
    // v = 0 map's small fixed point near 0.029 m, which the alpha table used to report.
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
        EXPECT_NEAR_MSG("the paper's map's Coulomb fixed point (m)", map.fixedPoints[0].x, 0.029, 0.001);
        AttractorScanOptions ao = defaultAttractorScanOptions(p);
        ao.simulation.integrator = Integrator::Exact;
        const AttractorScan motion = scanAttractors(p, ao);
        QCOMPARE(motion.stableCycles(), 1);
        const Attractor* cycle = &motion.attractors.front();
        for (const Attractor& a : motion.attractors)
            if (a.kind == AttractorKind::Cycle) cycle = &a;
        EXPECT_NEAR_MSG("the motion's Coulomb cycle (m)", cycle->amplitude, 0.0400, 0.0005);
        EXPECT_NEAR_MSG("the alpha sweep's first cycle against the motion's map", o.sweep.front().amplitude,
                        cycle->amplitude, 1e-5);
    }

    // Symmetric systems give symmetric cycles: the motion's stick entries on both sides.
    void symmetricCycle() {
        CycleOptions o = defaultCycleOptions(Parameters{});
        o.simulation.integrator = Integrator::DormandPrince;
        const CycleReport r = limitCycle(Parameters{}, State(0, 0.2, 0), o);
        QVERIFY2(r.verdict == CycleVerdict::LimitCycle, r.reason.c_str());
        EXPECT_NEAR_MSG("Table 2 motion amplitude (m)", r.amplitude, 0.23071, 2e-5);
        EXPECT_NEAR_MSG("x- = -x+", r.stickXNegative, -r.stickXPositive, 1e-6);
    }

    // Regressions of the issue's cases, one row each: the verdict, and the amplitude where one.
    void issueCases_data() {
        QTest::addColumn<Parameters>("p");
        QTest::addColumn<State>("z0");
        QTest::addColumn<Integrator>("integrator");
        QTest::addColumn<CycleVerdict>("verdict");
        QTest::addColumn<double>("amplitude");  // 0: not checked
        Parameters a;
        a.formulation = Formulation::Ideal;
        a.Kp = 18.333333333333332;
        a.Ki = 10;
        // A stick in S2 lasts 1023.9 s (closed form): followed, not read as "settles".
        QTest::newRow("ideal long stick is followed") << a << State(0, 0.2, 0) << Integrator::Automatic
                                                      << CycleVerdict::LimitCycle << 0.0504113;
        Parameters b;
        b.formulation = Formulation::Ideal;
        b.m = 2; b.Fs = 3; b.Fk = 1.5; b.b = 0.5; b.Kp = 8; b.Ki = 30; b.Kd = 6;
        // Sections 0.813 -> 0.759 fall faster and faster: not "unstable", a stable cycle below.
        QTest::newRow("falling sections are not unstable") << b << State(0, 0.8, 0) << Integrator::Automatic
                                                           << CycleVerdict::LimitCycle << 0.281444;
        Parameters c;
        c.Kp = 23.285714285714285;
        c.Ki = 10;
        QTest::newRow("karnopp small Ki cycles") << c << State(0, 0.2, 0) << Integrator::DormandPrince
                                                 << CycleVerdict::LimitCycle << 0.0;
        // A review's cases: a start already stuck (no stick event: its 400 s dwell is followed),
        // a slow loop (63 s a return), a micrometre cycle, a 640 s dwell on the ideal map, and an
        // RK4 period longer than a run may record.
        QTest::newRow("stuck start is followed") << Parameters{} << State(0, 1e-4, 0) << Integrator::RK4
                                                 << CycleVerdict::LimitCycle << 0.0;
        Parameters slow;
        slow.Kd = 200;
        slow.Ki = 1;
        QTest::newRow("slow loop") << slow << State(0, 0.5, 0) << Integrator::Exact << CycleVerdict::LimitCycle
                                   << 0.0742543;
        Parameters tiny;
        tiny.formulation = Formulation::Ideal;
        tiny.b = 2;
        tiny.Fs = 4e-5;
        tiny.Fk = 2e-5;
        QTest::newRow("micrometre cycle") << tiny << State(0, 1e-6, 0) << Integrator::Automatic
                                          << CycleVerdict::LimitCycle << 0.0;
        Parameters longDwell;
        longDwell.formulation = Formulation::Ideal;
        longDwell.Ki = 0.1;
        QTest::newRow("ideal 640 s dwell") << longDwell << State(0, 0.2, 0) << Integrator::Automatic
                                           << CycleVerdict::LimitCycle << 0.0985377;
        Parameters longPeriod;
        longPeriod.Ki = 0.002;
        QTest::newRow("rk4 period beyond a recorded run") << longPeriod << State(0, 0.2, 0) << Integrator::RK4
                                                          << CycleVerdict::LimitCycle << 0.0;
        Parameters d;
        d.control = Control::PD;
        // PD on the band: the mass creeps 0.6 m "stuck" for 600 s, then sticks for good in E_PD.
        QTest::newRow("pd band creep followed, rk4") << d << State(0, 1, 0) << Integrator::RK4 << CycleVerdict::Settles << 0.0;
        QTest::newRow("pd band creep followed, dopri5") << d << State(0, 1, 0) << Integrator::DormandPrince
                                                        << CycleVerdict::Settles << 0.0;
    }
    void issueCases() {
        QFETCH(Parameters, p);
        QFETCH(State, z0);
        QFETCH(Integrator, integrator);
        QFETCH(CycleVerdict, verdict);
        QFETCH(double, amplitude);
        CycleOptions o = defaultCycleOptions(p);
        o.simulation.integrator = integrator;
        const CycleReport r = limitCycle(p, z0, o);
        EXPECT_TRUE_MSG(r.verdict == verdict, "expected " + std::string(name(verdict)) + ", got " +
                                                  std::string(name(r.verdict)) + ": " + r.reason);
        if (amplitude > 0) EXPECT_NEAR_MSG("amplitude (m)", r.amplitude, amplitude, 1e-5);
        if (p.Fs < 1e-3) EXPECT_NEAR_MSG("micrometre amplitude (m)", r.amplitude, 1.23538e-6, 1e-9);
        if (p.control == Control::PD) {
            QVERIFY2(r.timeSimulated > 600.0, "the creep was not followed to its end");
            QVERIFY2(r.reason.find("E_PD") != std::string::npos, r.reason.c_str());
        }
    }

    // No alpha crashes the report: below the sweep's alphaMin the sweep still has its first point.
    void tinyAlpha() {
        for (const double alpha : {1e-7, 1e-9}) {
            Parameters p;
            p.alpha = alpha;
            BandOriginOptions bo = defaultBandOriginOptions(p);
            const BandOrigin o = bandOrigin(p, State(0, 0.2, 0), bo);
            QCOMPARE(o.sweep.size(), std::size_t(1));
            QCOMPARE(o.sweep.front().alpha, alpha);
            QVERIFY(!o.summary.empty());
        }
    }

    // A fixed-step "cycle" of a few steps, at a section of the wrong sign, is step noise.
    void stepNoiseIsNotACycle() {
        Parameters p;
        p.alpha = 1e-6;
        const CycleReport r = limitCycle(p, State(0, 0.2, 0), defaultCycleOptions(p));
        EXPECT_TRUE_MSG(r.verdict == CycleVerdict::Undecided && r.stepNoise,
                        "expected step noise (undecided), got " + std::string(name(r.verdict)) + ": " + r.reason);
        QVERIFY(r.reason.find("step noise") != std::string::npos);
    }

    // Ideal stiction, b = 0, K_p = 40, K_i = 10: from x = 0.2 the first slip slides into E_PID,
    // from x = 0.5 the motion hunts at 0.0254 m; both reports name both attractors or the cycle.
    void coexistingAttractors() {
        Parameters p = ideal(paperCase("table4-b0"));
        p.Kp = 40;
        p.Ki = 10;
        const CycleOptions o = defaultCycleOptions(p);
        const CycleReport near = limitCycle(p, State(0, 0.2, 0), o);
        const CycleReport far = limitCycle(p, State(0, 0.5, 0), o);
        EXPECT_TRUE_MSG(near.verdict == CycleVerdict::Settles, near.reason);
        EXPECT_TRUE_MSG(far.verdict == CycleVerdict::LimitCycle, far.reason);
        EXPECT_NEAR_MSG("the coexisting cycle (m)", far.amplitude, 0.0254, 1e-4);
        QVERIFY(near.attractors && far.attractors);
        QVERIFY2(near.attractors->multistable(), near.reason.c_str());
        QVERIFY2(near.reason.find("coexisting") != std::string::npos, near.reason.c_str());
        QCOMPARE(far.attractors->stableCycles(), 1);
    }

    // Randomized property: the report's amplitude is the motion's converged stick entry in S1
    // (a long simulate() of the same engine), over random stiction and exponential cases on both
    // formulations.
    void amplitudeIsTheMotions() {
        std::mt19937 rng(16);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const int wanted = testscale::count(12, 3);
        int checked = 0;
        for (int attempt = 0; attempt < 20 * wanted && checked < wanted; ++attempt) {
            Parameters p;
            p.law = u(rng) < 0.5 ? SlipLaw::Stiction : SlipLaw::Exponential;
            p.formulation = u(rng) < 0.5 ? Formulation::Ideal : Formulation::KarnoppBand;
            p.b = 2 * u(rng);
            p.Fk = p.Fs * (0.3 + 0.6 * u(rng));
            p.v0 = 0.03 + 0.1 * u(rng);
            p.Kp = 5 + 20 * u(rng);
            p.Ki = 20 + 150 * u(rng);
            p.Kd = 8 + 6 * u(rng);
            if (p.Kd * p.Kp <= p.m * p.Ki) continue;
            CycleOptions o = defaultCycleOptions(p);
            o.simulation.integrator = Integrator::DormandPrince;
            o.attractors = false;
            const State z0(0, 0.3 * u(rng) + 0.1, 0);
            const CycleReport r = limitCycle(p, z0, o);
            if (r.verdict != CycleVerdict::LimitCycle) continue;
            // A run long enough to converge: the report's turns and 30 more.
            const LongRunPeriod run = lastPeriod(p, z0, Integrator::DormandPrince,
                                                 r.timeSimulated + 30 * r.period + 10);
            if (!run.found) continue;
            const std::string what = std::string(name(p.law)) + " " + std::string(name(p.formulation)) +
                                     " Kp " + std::to_string(p.Kp) + " Ki " + std::to_string(p.Ki);
            EXPECT_NEAR_MSG("report amplitude vs simulate's stick entry, " + what, r.amplitude, run.amplitude,
                            1e-4 * std::abs(run.amplitude) + 1e-6);
            ++checked;
        }
        QVERIFY2(checked >= std::min(wanted, 3), "too few random cases cycled");
    }
};

QTEST_GUILESS_MAIN(TestCycle)
#include "tst_cycle.moc"
