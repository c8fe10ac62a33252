// Continuation of the map's fixed points (core/sweep.h) against brute force on the paper's cases:
// the fixed points of Tables 4 and 5 as b varies, each continued value against the iteration map
// recomputed from scratch at that value, and the orbit diagram against the stable branch.
#include "test_scale.h"
#include "tolerances.h"

#include "core/iteration_map.h"
#include "core/paper_tables.h"
#include "core/sweep.h"

#include <QTest>

#include <atomic>
#include <random>

using namespace stickslip;

Q_DECLARE_METATYPE(stickslip::Parameters)

namespace {

Parameters paperCase(const char* id) {
    const PaperCase* c = findPaperCase(id);
    if (!c) qFatal("no paper case %s", id);
    return c->parameters();
}

// The brute-force fixed points at one value: the map on a fine grid, roots refined.
std::vector<FixedPoint> bruteForce(const Parameters& p, double from, double to) {
    MapOptions m = defaultMapOptions(p);
    m.from = from;
    m.to = to;
    m.points = 60;
    return iterationMap(p, m).fixedPoints;
}

// The parameters of a sweep at one of its values.
Parameters at(const SweepResult& r, double value) {
    Parameters q = r.parameters;
    SimulationOptions unused;
    r.options.row->set(q, unused, value);
    return q;
}

// Whether the sign change of g in [a, b] is a jump of the map, not a root: bisected to a width of
// 1e-9 a, g is still large at both ends (above 1e-3 of x).
bool jumpIn(const Parameters& q, const SimulationOptions& sim, double a, double ga, double b, double gb) {
    while (b - a > 1e-9 * a) {
        const double m = 0.5 * (a + b);
        const MapStep s = mapNext(q, m, sim);
        if (!s.returned) return true;  // the map is not continuous there either
        const double gm = s.next - m;
        if ((gm > 0) == (ga > 0)) {
            a = m;
            ga = gm;
        } else {
            b = m;
            gb = gm;
        }
    }
    return std::min(std::abs(ga), std::abs(gb)) > 1e-3 * a;
}

// An independent fine scan of g = map(x) - x at one value: the cells [a, b] of a grid even in
// log x (not the sweep's grid) between returned points where g changes sign, jumps left out.
std::vector<std::pair<double, double>> signChanges(const Parameters& q, const SimulationOptions& sim, double from,
                                                    double to, int points) {
    std::vector<std::pair<double, double>> cells;
    double xa = 0.0, ga = std::nan("");
    for (int i = 0; i < points; ++i) {
        const double x = from * std::pow(to / from, double(i) / (points - 1));
        const MapStep s = mapNext(q, x, sim);
        const double gx = s.returned ? s.next - x : std::nan("");
        if (std::isfinite(ga) && std::isfinite(gx) && ((ga > 0) != (gx > 0) || gx == 0.0) && !jumpIn(q, sim, xa, ga, x, gx))
            cells.emplace_back(xa, x);
        xa = x;
        ga = gx;
    }
    return cells;
}

// Every sign change of the fine scan at every valid value lies within tol of a branch point at
// that value; "where" names the sweep in the failure.
void everySignChangeOnABranch(const SweepResult& r, int points, double tol, const QString& where) {
    for (std::size_t j = 0; j < r.values.size(); ++j) {
        const Parameters q = at(r, r.values[j]);
        if (validate(q)) continue;
        const MapRange range = sweepScanRange(q, r.options);
        for (const auto& [a, b] : signChanges(q, r.options.simulation, range.from, range.to, points)) {
            bool on = false;
            for (const Branch& br : r.branches)
                for (const BranchPoint& bp : br.points)
                    on = on || (bp.index == int(j) && bp.x >= a - tol && bp.x <= b + tol);
            QVERIFY2(on, qPrintable(QStringLiteral("%1, %2 = %3: g changes sign in [%4, %5] m, no branch point there")
                                        .arg(where, QString::fromUtf8(r.options.row->key.data(), int(r.options.row->key.size())))
                                        .arg(r.values[j]).arg(a, 0, 'g', 8).arg(b, 0, 'g', 8)));
        }
    }
}

// The brute-force pair test at a value: the smallest phi = sigma g on a fine even grid of
// [lo, hi] (sigma: phi < 0 between the pair), negative when the pair is there.
double gridMinimum(const Parameters& q, const SimulationOptions& sim, double lo, double hi, double sigma, int points) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < points; ++i) {
        const double x = lo + (hi - lo) * i / (points - 1);
        const MapStep s = mapNext(q, x, sim);
        if (s.returned) best = std::min(best, sigma * (s.next - x));
    }
    return best;
}

}  // namespace

class TestSweep : public QObject {
    Q_OBJECT

private slots:
    void rows() {
        for (const char* name : {"m", "Fs", "Fk", "b", "v0", "alpha", "Kp", "Ki", "Kd", "kp", "fs", "alpha"})
            QVERIFY2(findSweepRow(name), name);
        for (const char* name : {"step", "tEnd", "t-end", "law", "K_p", "", "foo"})
            QVERIFY2(!findSweepRow(name), name);
        QCOMPARE(findSweepRow("kp"), findSweepRow("Kp"));
        QCOMPARE(sweepRowList(), std::string("Fs, Fk, b, v0, alpha, m, Kp, Ki, Kd"));
    }

    void values() {
        const std::vector<double> lin = sweepValues(0.0, 2.0, 5, false);
        QCOMPARE(lin.size(), std::size_t(5));
        QCOMPARE(lin.front(), 0.0);
        QCOMPARE(lin.back(), 2.0);
        EXPECT_NEAR_MSG("linear spacing", lin[1], 0.5, 1e-15);
        const std::vector<double> lg = sweepValues(1e-3, 1e-6, 4, true);
        QCOMPARE(lg.front(), 1e-3);
        QCOMPARE(lg.back(), 1e-6);
        EXPECT_NEAR_MSG("geometric spacing", lg[1], 1e-4, 1e-18);
    }

    void refused() {
        const Parameters p;
        SweepOptions o = defaultSweepOptions();
        QVERIFY(validate(p, o));  // no parameter
        o.row = findSweepRow("b");
        o.from = o.to = 1.0;
        QVERIFY(validate(p, o));  // empty range
        o.to = 2.0;
        QVERIFY(!validate(p, o));
        o.from = 0.0;
        o.logarithmic = true;
        QVERIFY(validate(p, o));  // log through 0
        o.logarithmic = false;
        o.points = 1;
        QVERIFY(validate(p, o));
        o.points = kMaxSweepPoints + 1;
        QVERIFY(validate(p, o));
    }

    // Tables 4 and 5 as b varies: each continued fixed point is the brute-force one there.
    void continuationAgainstBruteForce_data() {
        QTest::addColumn<Parameters>("p");
        QTest::addColumn<double>("bTo");
        QTest::addColumn<double>("tol");
        QTest::addColumn<double>("orbitTol");
        Parameters t4 = paperCase("table4-b0");
        Parameters t5 = paperCase("table5-b0-v0.10");
        Parameters t4i = t4, t5i = t5;
        t4i.formulation = t5i.formulation = Formulation::Ideal;
        QTest::newRow("table 4, Karnopp band, RK4") << t4 << 2.0 << tolerance::sweepRk4 << tolerance::orbitRk4;
        QTest::newRow("table 4, ideal, exact") << t4i << 2.0 << tolerance::sweepSmooth << tolerance::orbitSmooth;
        QTest::newRow("table 5 (v0 = 0.1), Karnopp band, RK4") << t5 << 1.0 << tolerance::sweepRk4 << tolerance::orbitRk4;
        QTest::newRow("table 5 (v0 = 0.1), ideal, dopri5") << t5i << 1.0 << tolerance::sweepSmooth << tolerance::orbitSmooth;
    }
    void continuationAgainstBruteForce() {
        QFETCH(Parameters, p);
        QFETCH(double, bTo);
        QFETCH(double, tol);
        QFETCH(double, orbitTol);
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("b");
        o.from = 0.0;
        o.to = bTo;
        o.points = testscale::count(21, 5);
        const SweepResult r = continueFixedPoints(p, o);
        QVERIFY(r.skipped.empty());
        QCOMPARE(r.branches.size(), std::size_t(1));
        const Branch& branch = r.branches.front();
        QCOMPARE(branch.points.size(), r.values.size());  // continued through every value
        const int checks = testscale::count(5, 3);
        for (int c = 0; c < checks; ++c) {
            const std::size_t j = static_cast<std::size_t>(c * (static_cast<int>(r.values.size()) - 1) / (checks - 1));
            const BranchPoint& bp = branch.points[j];
            Parameters q = p;
            q.b = r.values[j];
            const std::vector<FixedPoint> brute = bruteForce(q, 0.02, 0.6);
            QCOMPARE(brute.size(), std::size_t(1));
            const std::string where = "b = " + std::to_string(q.b);
            EXPECT_NEAR_MSG("continued fixed point against brute force at " + where, bp.x, brute[0].x, tol);
            QCOMPARE(bp.stable, brute[0].stable);
            const OrbitColumn& column = r.orbit[j];
            QVERIFY(!column.xs.empty());
            for (const double x : column.xs)
                EXPECT_NEAR_MSG("orbit diagram after transients at " + where, x, bp.x, orbitTol);
        }
        // The paper's fixed points at the values of b it tabulates (x ± eps, plus the slack for
        // its unstated fit range), on the Karnopp band.
        if (p.formulation == Formulation::KarnoppBand) {
            for (const PaperCase& pc : paperCases()) {
                if (pc.law != p.law || pc.table < 4 || (pc.law == SlipLaw::Exponential && pc.v0 != p.v0)) continue;
                for (const BranchPoint& bp : branch.points)
                    if (std::abs(bp.value - pc.b) < 1e-12)
                        EXPECT_NEAR_MSG(pc.id + " fixed point", bp.x, pc.x, pc.epsilon + tolerance::table4Extra);
            }
        }
    }

    // The issue's sweeps that lost branches: K_p from 5 to 20 on dopri5 (the paper's cycle at
    // K_p = 10 printed "none"), and K_p from 100 to 800, ideal ("none" at 200 .. 550). Every
    // sign change of g at every value has a fixed point on a branch.
    void issueSweepsKeepEveryBranch_data() {
        QTest::addColumn<int>("formulation");
        QTest::addColumn<int>("integrator");
        QTest::addColumn<double>("from");
        QTest::addColumn<double>("to");
        QTest::addColumn<int>("points");
        QTest::newRow("Kp 5..20, Karnopp band, dopri5") << int(Formulation::KarnoppBand) << int(Integrator::DormandPrince)
                                                         << 5.0 << 20.0 << 16;
        QTest::newRow("Kp 100..800, ideal") << int(Formulation::Ideal) << int(Integrator::Automatic) << 100.0 << 800.0 << 15;
    }
    void issueSweepsKeepEveryBranch() {
        QFETCH(int, formulation);
        QFETCH(int, integrator);
        QFETCH(double, from);
        QFETCH(double, to);
        QFETCH(int, points);
        Parameters p;  // Table 2, stiction
        p.formulation = Formulation(formulation);
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Kp");
        o.from = from;
        o.to = to;
        o.points = points;
        o.simulation.integrator = Integrator(integrator);
        o.orbit = false;
        const SweepResult r = continueFixedPoints(p, o);
        QVERIFY(r.skipped.empty());
        everySignChangeOnABranch(r, testscale::count(120, 40), 1e-6, QString::fromUtf8(QTest::currentDataTag()));
        if (p.formulation == Formulation::KarnoppBand) {
            // K_p = 10: the paper's Table 4 cycle (b = 0), stable.
            const PaperCase* pc = findPaperCase("table4-b0");
            bool found = false;
            for (const Branch& b : r.branches)
                for (const BranchPoint& bp : b.points)
                    if (bp.value == 10.0 && bp.stable && std::abs(bp.x - pc->x) <= pc->epsilon + tolerance::table4Extra)
                        found = true;
            QVERIFY2(found, "K_p = 10: no stable fixed point at the paper's x = 0.219 m");
        }
    }

    // A fold located by the sweep against an independent bisection on the parameter, whose test
    // at each trial is a brute-force fine grid of g around the pair (not the sweep's golden
    // section): the two agree to 1e-4 relative, and the fine grid sees the pair on the side the
    // fold says and not on the other.
    // The case: Coulomb friction on a wide Karnopp band (alpha = 0.3 m/s), dopri5, K_p from 4.5
    // to 6: a small stable cycle (x ~ 0.013 m) and an unstable one beside it appear together near
    // K_p = 4.93.
    void foldLocatedAgainstBruteForce() {
        Parameters p;
        p.law = SlipLaw::Coulomb;
        p.alpha = 0.3;
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Kp");
        o.from = 4.5;
        o.to = 6.0;
        o.points = 16;
        o.simulation.integrator = Integrator::DormandPrince;
        o.orbit = false;
        const SweepResult r = continueFixedPoints(p, o);
        QCOMPARE(r.folds.size(), std::size_t(1));
        QVERIFY(r.folds[0].cyclesAbove);
        QCOMPARE(r.branches.size(), std::size_t(2));
        for (const Branch& b : r.branches) QCOMPARE(b.points.size(), std::size_t(11));  // K_p = 5 .. 6
        for (const Fold& f : r.folds) {
            QVERIFY(f.located);
            QVERIFY(f.valueError <= 5e-5 * std::abs(f.value));
            QVERIFY(f.branches[0] >= 0 && f.branches[1] >= 0 && f.branches[0] != f.branches[1]);
            QVERIFY2(f.stable[0] != f.stable[1], "a stable and an unstable branch meet");
            // The bracket: the sweep values either side.
            double present = 0, absent = 0;
            for (const double v : r.values) {
                if ((v > f.value) == f.cyclesAbove && (present == 0 || std::abs(v - f.value) < std::abs(present - f.value))) present = v;
                if ((v > f.value) != f.cyclesAbove && (absent == 0 || std::abs(v - f.value) < std::abs(absent - f.value))) absent = v;
            }
            QVERIFY(present != 0 && absent != 0);
            const double lo = 0.7 * f.x, hi = 1.3 * f.x;
            const MapStep mid = mapNext(at(r, present), f.x, r.options.simulation);
            QVERIFY(mid.returned);
            const double sigma = mid.next - f.x > 0 ? -1.0 : 1.0;
            const int grid = testscale::count(401, 201);
            QVERIFY2(gridMinimum(at(r, present), r.options.simulation, lo, hi, sigma, grid) < 0, "the pair at the sweep value");
            QVERIFY2(gridMinimum(at(r, absent), r.options.simulation, lo, hi, sigma, grid) > 0, "no pair at the other value");
            double a = present, b = absent;
            while (std::abs(b - a) > 2e-5 * std::abs(f.value)) {
                const double m = 0.5 * (a + b);
                (gridMinimum(at(r, m), r.options.simulation, lo, hi, sigma, grid) < 0 ? a : b) = m;
            }
            EXPECT_NEAR_MSG("fold against brute-force bisection", f.value, 0.5 * (a + b), 1e-4 * std::abs(f.value));
        }
    }

    // Randomized: over random parameter sets (seeded; STICKSLIP_TEST_SCALE scales the count),
    // every sign change of g found by an independent fine scan at a sweep value lies on a branch.
    void randomSweepsKeepEverySignChange() {
        std::mt19937_64 rng(20261224);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const int cases = testscale::count(6, 2);
        for (int c = 0; c < cases; ++c) {
            Parameters p;
            p.formulation = Formulation::Ideal;
            p.law = u(rng) < 0.5 ? SlipLaw::Stiction : SlipLaw::Exponential;
            p.Kp = 5.0 * std::pow(20.0, u(rng));
            p.b = 2.0 * u(rng);
            SweepOptions o = defaultSweepOptions();
            const char* rows[] = {"Kp", "b", "Ki", "Kd"};
            o.row = findSweepRow(rows[std::uniform_int_distribution<int>(0, 3)(rng)]);
            SimulationOptions unused;
            const double v = o.row->value(p, unused);
            o.from = v > 0 ? 0.5 * v : 0.0;
            o.to = v > 0 ? 2.0 * v : 2.0;
            o.points = 7;
            o.orbit = false;
            if (validate(p, o)) continue;
            const SweepResult r = continueFixedPoints(p, o);
            everySignChangeOnABranch(r, testscale::count(100, 40), 1e-6,
                                     QStringLiteral("case %1 (%2 = %3 .. %4, K_p = %5, b = %6)")
                                         .arg(c).arg(QString::fromUtf8(o.row->key.data(), int(o.row->key.size())))
                                         .arg(o.from).arg(o.to).arg(p.Kp).arg(p.b));
            if (QTest::currentTestFailed()) return;
        }
    }

    // A branch is followed where the steps of the parameter are coarse: K_i from 60 to 100 in
    // steps of 5.
    void continuesWithCoarseSteps() {
        Parameters p = paperCase("table4-b0");
        p.formulation = Formulation::Ideal;
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Ki");
        o.from = 60.0;
        o.to = 100.0;
        o.points = 9;  // steps of 5 in K_i
        o.orbit = false;
        const SweepResult r = continueFixedPoints(p, o);
        QCOMPARE(r.branches.size(), std::size_t(1));
        QCOMPARE(r.branches[0].points.size(), r.values.size());
        Parameters q = p;
        q.Ki = r.values.back();
        const std::vector<FixedPoint> brute = bruteForce(q, 0.02, 0.6);
        QCOMPARE(brute.size(), std::size_t(1));
        EXPECT_NEAR_MSG("continued to Ki = 100", r.branches[0].points.back().x, brute[0].x, tolerance::sweepSmooth);
    }

    // Beside a stable cycle the orbit diagram must not say "settles": at K_p = 550 and 560
    // (ideal, Table 2) it did, when a stick that outlasted mapNext's time limit for one return
    // ended the column as settled; sticks are now followed to their end (core/follow.h).
    void orbitBesideAStableCycleDoesNotSettle() {
        Parameters p;
        p.formulation = Formulation::Ideal;
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Kp");
        o.from = 500.0;
        o.to = 560.0;
        o.points = 7;
        const SweepResult r = continueFixedPoints(p, o);
        QString settles;
        for (const OrbitColumn& c : r.orbit) {
            bool stable = false;
            for (const Branch& b : r.branches)
                for (const BranchPoint& bp : b.points) stable = stable || (bp.index == c.index && bp.stable);
            QVERIFY2(stable, "a stable branch point at every value");
            if (c.end == OrbitEnd::Settles) settles += QStringLiteral(" %1").arg(c.value);
        }
        QVERIFY2(settles.isEmpty(), qPrintable(QStringLiteral("orbit settles beside a stable cycle at K_p =") + settles));
    }

    void invalidValuesSkipped() {
        Parameters p = paperCase("table4-b0");
        p.formulation = Formulation::Ideal;
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("m");
        o.from = -1.0;  // m <= 0 is refused by validate()
        o.to = 1.0;
        o.points = 3;
        o.orbit = true;
        const SweepResult r = continueFixedPoints(p, o);
        QCOMPARE(r.skipped.size(), std::size_t(2));  // m = -1 and m = 0
        QCOMPARE(r.orbit.size(), std::size_t(1));
        QCOMPARE(r.branches.size(), std::size_t(1));
        QCOMPARE(r.branches[0].points.front().index, 2);
    }

    // An orbit column says what is known of its end: under an unstable loop (K_d K_p < m K_i
    // with Table 2's other values) the motion never settles, so no column may say it does; the
    // ideal Coulomb loop's stick positions go to 0: it settles.
    void orbitEndsAsKnown() {
        Parameters p;  // Table 2
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Kp");
        o.from = 5.0;
        o.to = 9.0;
        o.points = 3;
        o.transients = 4;
        o.orbitSamples = 4;
        for (const Formulation f : {Formulation::KarnoppBand, Formulation::Ideal}) {
            p.formulation = f;
            const SweepResult r = continueFixedPoints(p, o);
            QCOMPARE(r.orbit.size(), std::size_t(3));
            for (const OrbitColumn& c : r.orbit) {
                Parameters q = p;
                q.Kp = c.value;
                QVERIFY2((q.Kd + q.b) * q.Kp < q.m * q.integralGain(), "the case is meant to be an unstable loop");
                QVERIFY2(c.end != OrbitEnd::Settles,
                         qPrintable(QStringLiteral("K_p = %1 (%2): an unstable loop's orbit was said to settle")
                                        .arg(c.value).arg(f == Formulation::Ideal ? "ideal" : "Karnopp band")));
            }
        }
        Parameters coulomb = paperCase("table3-b0");
        coulomb.formulation = Formulation::Ideal;
        o.row = findSweepRow("b");
        o.from = 0.0;
        o.to = 1.0;
        o.points = 2;
        o.transients = 60;
        const SweepResult settles = continueFixedPoints(coulomb, o);
        for (const OrbitColumn& c : settles.orbit)
            QVERIFY2(c.end == OrbitEnd::Settles, qPrintable(QStringLiteral("ideal Coulomb, b = %1: expected settles").arg(c.value)));
    }

    void progressAndCancel() {
        Parameters p = paperCase("table4-b0");
        p.formulation = Formulation::Ideal;
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("b");
        o.from = 0;
        o.to = 2;
        o.points = 10;
        std::atomic<bool> stop{false};
        int calls = 0;
        const SweepResult r = continueFixedPoints(p, o, CancelToken(&stop), [&](int done, int total) {
            QCOMPARE(total, 10);
            QCOMPARE(done, calls + 1);
            if (++calls == 3) stop = true;
        });
        QVERIFY(r.cancelled);
        QCOMPARE(calls, 3);
    }

    // A convex contraction towards a stable cycle is no settling: the Karnopp Coulomb cycle along
    // alpha (its Aitken limit from far above lands near 0, the iterates go to the cycle).
    void orbitDoesNotSettleAboveAStableCycle() {
        Parameters p = findPaperCase("table3-b0")->parameters();
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("alpha");
        o.from = 1e-5;
        o.to = 1e-3;
        o.points = 3;
        o.logarithmic = true;
        o.simulation.integrator = Integrator::Exact;
        const SweepResult r = continueFixedPoints(p, o);
        for (const OrbitColumn& c : r.orbit)
            QVERIFY2(c.end != OrbitEnd::Settles,
                     qPrintable(QStringLiteral("alpha = %1: the orbit was said to settle beside a stable cycle").arg(c.value)));
    }
};

QTEST_GUILESS_MAIN(TestSweep)
#include "tst_sweep.moc"
