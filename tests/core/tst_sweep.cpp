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

    // A branch is followed where the scan grid is too coarse to see it: Ki from 20 to 60 with
    // no rescan after the first value.
    void continuesBetweenScans() {
        Parameters p = paperCase("table4-b0");
        p.formulation = Formulation::Ideal;
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Ki");
        o.from = 60.0;
        o.to = 100.0;
        o.points = 9;  // steps of 5 in K_i: continuation needs neighbouring values close
        o.rescanEvery = 1000;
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
};

QTEST_GUILESS_MAIN(TestSweep)
#include "tst_sweep.moc"
