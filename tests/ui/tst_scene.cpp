// The Scene as computeScene builds it, without any widget: the paper's geometry (eqs. 8-10, t_sf),
// the friction verdicts (eqs. 6, 11), the direction field, the cobweb, the bounds, the reasons
// when something is not available, the sharing of trajectories, the stale map of a partial
// delivery and the memory of long runs recorded for display.
#include "ui/compute/compute_worker.h"
#include "ui/scene/scene.h"

#include "core/display_trajectory.h"
#include "core/paper_tables.h"
#include "core/simulation.h"

#include <QElapsedTimer>
#include <QtTest>

#include <cmath>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

// Every tolerance and bound of this suite.
struct Limits {
    static constexpr double exact = 1e-12;        // closed forms computed from the same numbers
    static constexpr double cobwebToFixedPoint = 0.01;  // m: the cobweb ends this near x*
    // The longest allowed run (t_end / step = 2e7) recorded for display keeps at most the budget
    // plus both sides of every mode change; in bytes, at most this per trajectory (the budget's
    // 50 000 samples are 2.45 MB; mode changes add a few per cent).
    static constexpr std::size_t maxDisplayBytes = 3u * 1000u * 1000u;
};

ComputeRequest table2() {
    ComputeRequest r;
    r.initialState = State(0.0, 0.2, 0.0);
    r.wantMap = true;
    r.mapThreads = 2;
    return r;
}

QString text(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

class TestScene : public QObject {
    Q_OBJECT

private slots:
    void geometryOfTable2() {
        // Table 2: F_s = 4, K_p = 10, K_i = 100. E_PD: |x| <= 0.4 (eq. 8), E_PID: |y| <= 0.04
        // (eq. 9), S: |y + 0.1 x| <= 0.04 (eq. 10). The start (0, 0.2, 0) has |u| = 2 <= F_s and
        // x > 0: stuck in S1 until y + 0.1 x reaches 0.04, t_sf = (0.04 - 0.02) / 0.2 = 0.1 s.
        ComputeRequest r = table2();
        r.wantMap = false;
        const ScenePtr s = computeScene(r);
        const SceneGeometry& g = s->geometry;
        QVERIFY(g.pid && g.stickingBand);
        QVERIFY(g.noBandReason.empty());
        QCOMPARE(g.ePD.lo, -0.4);
        QCOMPARE(g.ePD.hi, 0.4);
        QCOMPARE(g.ePID.lo, -0.04);
        QCOMPARE(g.ePID.hi, 0.04);
        QCOMPARE(g.bandRatio, 0.1);
        QCOMPARE(g.initialRegion, Region::S1);
        QVERIFY2(std::abs(g.breakFreeTime - 0.1) < Limits::exact,
                 qPrintable(QStringLiteral("t_sf = %1 s, expected 0.1 s").arg(g.breakFreeTime)));
        // The S1 label lies beyond the motion's largest |x|.
        double xMax = 0.0;
        for (double x : s->main->x) xMax = std::max(xMax, std::abs(x));
        QVERIFY2(g.labelX > xMax, qPrintable(QStringLiteral("label at %1, motion up to %2").arg(g.labelX).arg(xMax)));
    }

    void noBandUnderPdOrWithoutIntegralTerm_data() {
        QTest::addColumn<bool>("pd");
        QTest::addColumn<QString>("named");
        QTest::newRow("PD") << true << QStringLiteral("PD");
        QTest::newRow("PID, K_i = 0") << false << QStringLiteral("K_i = 0");
    }

    void noBandUnderPdOrWithoutIntegralTerm() {
        QFETCH(bool, pd);
        QFETCH(QString, named);
        ComputeRequest r = table2();
        r.parameters.control = pd ? Control::PD : Control::PID;
        if (!pd) r.parameters.Ki = 0.0;
        const ScenePtr s = computeScene(r);
        QVERIFY(!s->geometry.stickingBand);
        QVERIFY2(text(s->geometry.noBandReason).contains(named),
                 qPrintable(QStringLiteral("reason \"%1\" should name %2").arg(text(s->geometry.noBandReason), named)));
        QVERIFY(!std::isfinite(s->geometry.breakFreeTime));
        // No map, and the reason instead of a map that never comes.
        QCOMPARE(s->mapStatus, MapStatus::Unavailable);
        QVERIFY(!s->map);
        QVERIFY2(text(s->mapReason).contains(QStringLiteral("Ki > 0")), s->mapReason.c_str());
    }

    void frictionVerdicts_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        QTest::addColumn<bool>("inU");
        QTest::addColumn<double>("vStar");  // m/s; inf: never climbs back to F_s
        // Coulomb + viscous: F_s + b v >= F_s, not in U. Stiction: F_k + b v < F_s up to
        // v* = (F_s - F_k)/b. Exponential with b = 0: below F_s for every v > 0.
        QTest::newRow("coulomb b=2") << int(SlipLaw::Coulomb) << 2.0 << false << 0.0;
        QTest::newRow("stiction b=2") << int(SlipLaw::Stiction) << 2.0 << true << 1.0;
        QTest::newRow("stiction b=0") << int(SlipLaw::Stiction) << 0.0 << true << double(INFINITY);
        QTest::newRow("exponential b=0") << int(SlipLaw::Exponential) << 0.0 << true << double(INFINITY);
    }

    void frictionVerdicts() {
        QFETCH(int, law);
        QFETCH(double, b);
        QFETCH(bool, inU);
        QFETCH(double, vStar);
        ComputeRequest r = table2();
        r.wantMap = false;
        r.parameters.law = SlipLaw(law);
        r.parameters.b = b;
        const ScenePtr s = computeScene(r);
        const FrictionCurve& f = s->friction;
        QCOMPARE(f.setU.inU, inU);
        QVERIFY(f.dissipative);
        if (std::isfinite(vStar))
            QVERIFY2(std::abs(f.setU.vStar - vStar) < 1e-3 * std::max(1.0, vStar) || !inU,
                     qPrintable(QStringLiteral("v* = %1, expected %2").arg(f.setU.vStar).arg(vStar)));
        else
            QVERIFY2(!std::isfinite(f.setU.vStar), qPrintable(QStringLiteral("v* = %1, expected ∞").arg(f.setU.vStar)));
        // The curve: F_slip on [0, V] with V covering the motion.
        QVERIFY(f.v.size() > 100 && f.v.size() == f.force.size());
        QCOMPARE(f.v.front(), 0.0);
        QCOMPARE(f.v.back(), f.velocityRange);
        QVERIFY(f.velocityRange >= s->largestSpeed);
        QVERIFY(f.forceMax >= r.parameters.Fs);
    }

    void directionFieldFollowsEquation2() {
        // x' = v, and m v' = u - F_d: above the axis the arrows point right, below it left.
        ComputeRequest r = table2();
        r.wantMap = false;
        const ScenePtr s = computeScene(r);
        const DirectionField& f = s->directionField;
        QCOMPARE(f.columns, directionFieldColumns);
        QCOMPARE(f.rows, directionFieldRows);
        QCOMPARE(int(f.arrows.size()), directionFieldColumns * directionFieldRows);
        QCOMPARE(f.ySlice, r.initialState[0]);
        // It covers the (x, v) bounds the scene suggests.
        QVERIFY(f.xLo < s->boundsXV.xLo && f.xHi > s->boundsXV.xHi);
        QVERIFY(f.vLo < s->boundsXV.yLo && f.vHi > s->boundsXV.yHi);
        for (const FieldArrow& a : f.arrows) {
            QCOMPARE(a.dx, a.v);
            const double u = r.parameters.controlForce(State(f.ySlice, a.x, a.v));
            const double fd = karnoppFriction(r.parameters, a.v, u);
            QVERIFY(std::abs(a.dv - (u - fd) / r.parameters.m) < Limits::exact * (1.0 + std::abs(u)));
        }
    }

    void boundsCoverMotionAndSets() {
        ComputeRequest r = table2();
        r.wantMap = false;
        r.launchedStarts = {State(0.0, -0.5, 0.3)};
        const ScenePtr s = computeScene(r);
        for (const Trajectory* t : s->trajectories())
            for (std::size_t i = 0; i < t->size(); ++i) {
                QVERIFY(t->x[i] >= s->boundsXV.xLo && t->x[i] <= s->boundsXV.xHi);
                QVERIFY(t->v[i] >= s->boundsXV.yLo && t->v[i] <= s->boundsXV.yHi);
                QVERIFY(t->y[i] >= s->boundsYX.xLo && t->y[i] <= s->boundsYX.xHi);
            }
        // E_PID lies inside the (y, x) and (y, v) bounds.
        QVERIFY(s->boundsYX.xLo <= s->geometry.ePID.lo && s->boundsYX.xHi >= s->geometry.ePID.hi);
        QVERIFY(s->boundsYV.xLo <= s->geometry.ePID.lo && s->boundsYV.xHi >= s->geometry.ePID.hi);
    }

    void mapCobwebAndBounds() {
        // Table 4, b = 2: a stable limit cycle; the cobweb from 0.3 m iterates the points to it.
        ComputeRequest r = table2();
        const PaperCase* paper = findPaperCase("table4-b2");
        QVERIFY(paper);
        r.parameters = paper->parameters();
        r.cobwebStart = 0.3;
        const ScenePtr s = computeScene(r);
        QCOMPARE(s->mapStatus, MapStatus::Ready);
        QVERIFY(s->mapShown());
        QVERIFY(s->mapReason.empty());
        QVERIFY(s->cobweb.onPoints);
        QVERIFY(s->cobweb.path.size() >= 5);
        QCOMPARE(s->cobweb.path.front().first, 0.3);
        double nearest = 1e9;
        for (const FixedPoint& fp : s->map->fixedPoints)
            if (fp.stable) nearest = std::min(nearest, std::abs(s->cobweb.path.back().first - fp.x));
        QVERIFY2(nearest < Limits::cobwebToFixedPoint,
                 qPrintable(QStringLiteral("cobweb ends %1 m from the stable fixed point").arg(nearest)));
        // The same range on both axes, covering the points and the cobweb.
        const PlaneBounds& b = s->boundsMap;
        QVERIFY(b.valid);
        QCOMPARE(b.xLo, b.yLo);
        QCOMPARE(b.xHi, b.yHi);
        for (const MapPoint& p : s->map->points)
            if (p.returned) QVERIFY(p.x >= b.xLo && p.next <= b.xHi && p.next >= b.xLo);
    }

    void mapNotWantedIsNotComputed() {
        ComputeRequest r = table2();
        r.wantMap = false;
        const ScenePtr s = computeScene(r);
        QCOMPARE(s->mapStatus, MapStatus::NotWanted);
        QVERIFY(!s->map);
        QVERIFY(s->cobweb.path.empty());
    }

    // The wide scan of the paper's map comes with the map (and stays with it, stale or reused):
    // it holds the map's own stable fixed point. Its cost beside the map's is printed (the
    // worker computes it on every slider step, on one thread).
    void mapScanComesWithTheMap() {
        ComputeRequest r = table2();
        r.mapThreads = 1;
        QElapsedTimer clock;
        clock.start();
        const MapResult map = iterationMap(r.parameters, mapOptionsFor(r));
        const double mapMs = clock.nsecsElapsed() / 1e6;
        clock.restart();
        const std::shared_ptr<const AttractorScan> scan = mapScanFor(r);
        const double scanMs = clock.nsecsElapsed() / 1e6;
        qInfo("Table 2 on RK4: map %.1f ms (%zu points), wide scan %.1f ms (%ld returns), one thread", mapMs,
              map.points.size(), scanMs, scan ? scan->evaluations : 0L);
        QVERIFY(scan);
        QCOMPARE(int(scan->map), int(SectionMap::Paper));
        for (const FixedPoint& fp : map.fixedPoints) {
            if (!fp.stable) continue;
            bool found = false;
            for (const FixedPoint& q : scan->fixedPoints) found = found || (q.stable && std::abs(q.x - fp.x) <= 0.02 * fp.x);
            QVERIFY2(found, qPrintable(QStringLiteral("the map's fixed point %1 m is not in the scan").arg(fp.x)));
        }
        const ScenePtr s = computeScene(r);
        QVERIFY(s->mapScan);
        Scene partial;
        QVERIFY(computeMotion(r, {}, s.get(), partial));
        markMapPending(s.get(), partial);
        QCOMPARE(partial.mapScan, s->mapScan);  // kept with the stale map
        Scene again;
        QVERIFY(computeMotion(r, {}, s.get(), again));
        QVERIFY(computeMapSection(r, {}, s.get(), again));
        QCOMPARE(again.mapScan, s->mapScan);  // reused with the map
        r.wantMap = false;
        QVERIFY(!computeScene(r)->mapScan);
    }

    void partialDeliveryMarksThePreviousMapStale() {
        const ScenePtr previous = computeScene(table2());
        QCOMPARE(previous->mapStatus, MapStatus::Ready);
        ComputeRequest r = table2();
        r.parameters.law = SlipLaw::Coulomb;
        Scene partial;
        QVERIFY(computeMotion(r, {}, previous.get(), partial));
        markMapPending(previous.get(), partial);
        QCOMPARE(partial.mapStatus, MapStatus::Stale);
        QVERIFY(partial.map && partial.map->parameters.law == SlipLaw::Stiction);
        // Without a previous map: computing, nothing drawn.
        Scene first;
        QVERIFY(computeMotion(r, {}, nullptr, first));
        markMapPending(nullptr, first);
        QCOMPARE(first.mapStatus, MapStatus::Computing);
        QVERIFY(!first.mapShown());
        // A stale map is never reused as the new parameters' map.
        QVERIFY(computeMapSection(r, {}, &partial, partial));
        QCOMPARE(partial.mapStatus, MapStatus::Ready);
        QCOMPARE(partial.map->parameters.law, SlipLaw::Coulomb);
    }

    void launchingOneMoreSharesTheOthers() {
        ComputeRequest r = table2();
        r.wantMap = false;
        r.launchedStarts = {State(0.0, -0.3, 0.0)};
        const ScenePtr first = computeScene(r);
        r.launchedStarts.push_back(State(0.01, 0.4, 0.0));
        const ScenePtr second = computeScene(r, {}, first.get());
        QCOMPARE(second->main.get(), first->main.get());               // shared, not copied
        QCOMPARE(second->launched[0].get(), first->launched[0].get());
        QVERIFY(second->launched[1] && second->launched[1]->size() > 0);
        // A copy of a scene (the partial delivery) shares its trajectories too.
        const Scene copy = *second;
        QCOMPARE(copy.main.get(), second->main.get());
        // Another parameter: everything recomputed.
        r.parameters.Kd = 12.0;
        const ScenePtr third = computeScene(r, {}, second.get());
        QVERIFY(third->main.get() != second->main.get());
    }

    void longRunsAreDecimatedForDisplay() {
        // t_end / step = 2e5 samples, 4 times the budget: every 4th sample plus the mode changes.
        SimulationOptions o;
        o.tEnd = 20.0;
        o.step = 1e-4;
        const Parameters p;
        const State z0(0.0, 0.2, 0.0);
        const Trajectory full = simulate(p, z0, o);
        const Trajectory shown = simulateForDisplay(p, z0, o);
        QVERIFY2(shown.size() < full.size() / 3,
                 qPrintable(QStringLiteral("%1 of %2 samples kept").arg(shown.size()).arg(full.size())));
        QVERIFY(shown.size() >= displaySampleBudget / 2);
        QCOMPARE(shown.t.front(), full.t.front());
        QCOMPARE(shown.t.back(), full.t.back());
        QCOMPARE(shown.events.size(), full.events.size());
        QCOMPARE(shown.steps, full.steps);
        // Every change of mode is kept with the samples on both sides of it.
        auto changes = [](const Trajectory& t) {
            std::vector<std::pair<double, double>> c;
            for (std::size_t i = 1; i < t.size(); ++i)
                if (t.mode[i] != t.mode[i - 1]) c.emplace_back(t.t[i - 1], t.t[i]);
            return c;
        };
        QVERIFY(changes(shown) == changes(full));
        // Below the budget nothing is dropped.
        o.step = 1e-3;
        QCOMPARE(simulateForDisplay(p, z0, o).size(), simulate(p, z0, o).size());
    }

    void longestRunFitsTheDisplayBudget() {
        // The longest run allowed, t_end / step = 2e7 (200 s at h = 1e-5), in memory for display.
        SimulationOptions o;
        o.tEnd = 200.0;
        o.step = 1e-5;
        QVERIFY(!validate(Parameters{}, o));
        QCOMPARE(expectedSamples(o), std::size_t(20000001));
        const Trajectory t = simulateForDisplay(Parameters{}, State(0.0, 0.2, 0.0), o);
        QCOMPARE(t.t.back(), o.tEnd);
        const std::size_t bytes = sampleBytes(t);
        qInfo("200 s at h = 1e-5: %zu of %zu samples kept, %.2f MB (64 launched + main: %.0f MB)",
              t.size(), expectedSamples(o), bytes / 1e6, 65 * bytes / 1e6);
        QVERIFY2(bytes <= Limits::maxDisplayBytes,
                 qPrintable(QStringLiteral("%1 bytes, expected at most %2").arg(bytes).arg(Limits::maxDisplayBytes)));
    }
};

QTEST_GUILESS_MAIN(TestScene)
#include "tst_scene.moc"
