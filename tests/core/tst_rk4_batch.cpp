// The iteration map's batched RK4 (core/rk4_batch.h) against the scalar engine's mapNext(): the
// same returns, x_{i+1} within 1e-9 m, for every law, several b and both paper steps, on every
// instruction set's kernel this processor runs (the others are skipped, and say so).
#include "test_scale.h"
#include "tolerances.h"

#include "core/iteration_map.h"
#include "core/rk4_batch.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <string>

using namespace stickslip;

class TestRk4Batch : public QObject {
    Q_OBJECT

private slots:
    void sameAsScalar_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("step");
        QTest::addColumn<double>("v0");
        QTest::addColumn<double>("Kd");
        QTest::addColumn<int>("isa");
        const Parameters defaults;
        for (const detail::BatchIsa isa : {detail::BatchIsa::Baseline, detail::BatchIsa::Avx512}) {
            for (const SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
                for (const double b : {0.0, 1.0, 2.0})
                    for (const double step : {1e-3, 1e-4}) {
                        const std::string row = std::string(detail::name(isa)) + " " + std::string(name(law)) +
                                                " b=" + std::to_string(int(b)) + " h=" + (step == 1e-3 ? "1e-3" : "1e-4");
                        QTest::newRow(row.c_str()) << int(law) << b << step << defaults.v0 << defaults.Kd << int(isa);
                    }
            // The exponential law's exp over a wide range (v_0 small: exp(-|v|/v_0) underflows
            // to the subnormals and to 0), and a loop that is unstable (K_d = 0: K_d K_p < m K_i, lanes stop
            // as the scalar engine does).
            const std::string at = std::string(detail::name(isa));
            QTest::newRow((at + " exponential v0=1e-3").c_str()) << int(SlipLaw::Exponential) << 0.0 << 1e-4 << 1e-3 << defaults.Kd << int(isa);
            QTest::newRow((at + " exponential v0=0.5").c_str()) << int(SlipLaw::Exponential) << 1.0 << 1e-4 << 0.5 << defaults.Kd << int(isa);
            QTest::newRow((at + " stiction unstable Kd=0").c_str()) << int(SlipLaw::Stiction) << 0.0 << 1e-4 << defaults.v0 << 0.0 << int(isa);
        }
    }
    void sameAsScalar() {
        QFETCH(int, law);
        QFETCH(double, b);
        QFETCH(double, step);
        QFETCH(double, v0);
        QFETCH(double, Kd);
        QFETCH(int, isa);
        const auto kernel = detail::BatchIsa(isa);
        if (!detail::available(kernel))
            QSKIP(qPrintable(QStringLiteral("this processor has no %1").arg(detail::name(kernel))));
        Parameters p;
        p.law = SlipLaw(law);
        p.b = b;
        p.v0 = v0;
        p.Kd = Kd;
        MapOptions m = defaultMapOptions(p);
        m.simulation.integrator = Integrator::RK4;
        m.simulation.step = step;
        // Starts across and beyond the default range, more than the lanes, so lanes are refilled.
        const int n = testscale::count(step == 1e-3 ? 40 : 12, 2 * detail::kLanes / 2 + 1);
        std::vector<double> xs;
        for (int i = 0; i < n; ++i) xs.push_back(0.01 + 0.6 * i / (n - 1));
        const std::vector<MapStep> batch = detail::mapNextBatchRK4(p, xs, m.simulation, {}, kernel);
        QCOMPARE(batch.size(), xs.size());
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const MapStep scalar = mapNext(p, xs[i], m.simulation);
            const std::string at = "x_i = " + std::to_string(xs[i]);
            QVERIFY2(batch[i].returned == scalar.returned, ("returned differs at " + at).c_str());
            QCOMPARE(int(batch[i].stopReason), int(scalar.stopReason));
            QVERIFY2(batch[i].endedStuck == scalar.endedStuck, ("ended stuck differs at " + at).c_str());
            if (!scalar.returned) continue;
            EXPECT_NEAR_MSG("x_{i+1} at " + at, batch[i].next, scalar.next, tolerance::rk4Batch);
            EXPECT_NEAR_MSG("return time at " + at, batch[i].time, scalar.time, 1e-12);
            EXPECT_NEAR_MSG("x of the stick in S2 at " + at, batch[i].xOpposite, scalar.xOpposite, tolerance::rk4Batch);
        }
    }

    // iterationMap uses the batch on RK4: its points are mapNext's.
    void iterationMapUsesIt() {
        Parameters p;
        MapOptions m = defaultMapOptions(p);
        m.findMapFixedPoints = false;
        for (const int threads : {1, 2}) {
            m.threads = threads;
            const MapResult r = iterationMap(p, m);
            for (const MapPoint& pt : r.points) {
                const MapStep s = mapNext(p, pt.x, m.simulation);
                QCOMPARE(pt.returned, s.returned);
                EXPECT_NEAR_MSG("map point", pt.next, s.next, tolerance::rk4Batch);
            }
        }
    }

    // The map's fixed points on RK4 are refined through the lanes (nine-section of each bracket):
    // each is a change of sign of g(x) = map(x) - x as the scalar engine computes it, within
    // tolerance::rk4FixedPointBracket, and it lies in a grid cell where g changes sign.
    void fixedPointsAreSignChangesOfTheMap_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("v0");
        const Parameters defaults;
        for (const double b : {0.0, 1.0, 2.0}) {
            QTest::newRow(("stiction b=" + std::to_string(int(b))).c_str()) << int(SlipLaw::Stiction) << b << defaults.v0;
            QTest::newRow(("exponential v0=0.1 b=" + std::to_string(int(b))).c_str()) << int(SlipLaw::Exponential) << b << 0.1;
        }
        QTest::newRow("exponential v0=0.05 b=0") << int(SlipLaw::Exponential) << 0.0 << 0.05;
    }
    void fixedPointsAreSignChangesOfTheMap() {
        QFETCH(int, law);
        QFETCH(double, b);
        QFETCH(double, v0);
        Parameters p;
        p.law = SlipLaw(law);
        p.b = b;
        p.v0 = v0;
        MapOptions m = defaultMapOptions(p);
        m.simulation.integrator = Integrator::RK4;
        m.simulation.step = 1e-3;
        const MapResult r = iterationMap(p, m);
        QVERIFY2(!r.fixedPoints.empty(), "expected a fixed point of the map in the default range");
        const auto g = [&](double x) {
            const MapStep s = mapNext(p, x, m.simulation);
            return s.returned ? s.next - x : std::numeric_limits<double>::quiet_NaN();
        };
        for (const FixedPoint& fp : r.fixedPoints) {
            const std::string at = "fixed point x = " + std::to_string(fp.x);
            const double d = tolerance::rk4FixedPointBracket;
            const double g0 = g(fp.x), below = g(fp.x - d), above = g(fp.x + d);
            QVERIFY2(std::isfinite(g0) && std::isfinite(below) && std::isfinite(above),
                     ("the map returns around the " + at).c_str());
            const bool change = g0 == 0.0 || (below > 0) != (g0 > 0) || (above > 0) != (g0 > 0);
            QVERIFY2(change, ("expected map(x) - x to change sign within " + std::to_string(d) + " m of the " + at +
                              "; g = " + std::to_string(below) + ", " + std::to_string(g0) + ", " + std::to_string(above))
                                 .c_str());
            bool inCell = false;
            for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
                const MapPoint& a = r.points[i];
                const MapPoint& c = r.points[i + 1];
                if (a.returned && c.returned && a.x <= fp.x && fp.x <= c.x &&
                    ((a.next - a.x > 0) != (c.next - c.x > 0) || a.next == a.x || c.next == c.x))
                    inCell = true;
            }
            QVERIFY2(inCell, ("expected the " + at + " inside a grid cell where map(x) - x changes sign").c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestRk4Batch)
#include "tst_rk4_batch.moc"
