// Acceptance tests: the paper's Tables 3, 4 and 5 (Karnopp band, RK4 at h = 1e-3 s, the default
// range [F_s/(4K_p), 9F_s/(8K_p)] with 36 points) and Table 1.
#include "tolerances.h"

#include "core/paper_tables.h"

#include <QTest>

#include <map>

using namespace stickslip;

class TestPaperTables : public QObject {
    Q_OBJECT

    std::map<std::string, MapResult> karnopp_;

    const MapResult& karnoppMap(const PaperCase& c) {
        auto it = karnopp_.find(c.id);
        if (it != karnopp_.end()) return it->second;
        const Parameters p = c.parameters();
        MapOptions o = defaultMapOptions(p);
        o.simulation.integrator = Integrator::RK4;
        o.simulation.step = 1e-3;
        return karnopp_.emplace(c.id, iterationMap(p, o)).first->second;
    }

    static void addRows(int table) {
        QTest::addColumn<QString>("id");
        for (const PaperCase& c : paperCases())
            if (c.table == table) QTest::newRow(c.id.c_str()) << QString::fromStdString(c.id);
    }

private slots:
    void defaultRangeIsThePapers() {
        const MapOptions o = defaultMapOptions(Parameters{});
        EXPECT_NEAR_MSG("default map range start (m)", o.from, 0.1, 1e-15);
        EXPECT_NEAR_MSG("default map range end (m)", o.to, 0.45, 1e-15);
        QCOMPARE(o.points, 36);
    }

    void table5_data() { addRows(5); }
    void table5() {
        QFETCH(QString, id);
        const PaperCase& c = *findPaperCase(id.toStdString());
        const MapResult& r = karnoppMap(c);
        QCOMPARE(static_cast<int>(r.points.size()), 36);
        for (const MapPoint& pt : r.points) EXPECT_TRUE_MSG(pt.returned, "every x_i returns to S1");
        EXPECT_NEAR_MSG(c.id + " a0", r.fit.a0, c.a0, tolerance::table5A0);
        EXPECT_NEAR_MSG(c.id + " a1", r.fit.a1, c.a1, tolerance::table5A1);
        EXPECT_NEAR_MSG(c.id + " a2", r.fit.a2, c.a2, tolerance::table5A2);
        QVERIFY(r.fitFixed.found);
        EXPECT_NEAR_MSG(c.id + " fit fixed point (m)", r.fitFixed.x, c.x, c.epsilon);
    }

    void table4_data() { addRows(4); }
    void table4() {
        QFETCH(QString, id);
        const PaperCase& c = *findPaperCase(id.toStdString());
        const MapResult& r = karnoppMap(c);
        QVERIFY(r.fitFixed.found);
        EXPECT_NEAR_MSG(c.id + " fit fixed point (m)", r.fitFixed.x, c.x,
                        c.epsilon + tolerance::table4Extra);
        // Beyond the paper: the map's own fixed point is a stable limit cycle near it.
        QVERIFY2(!r.fixedPoints.empty(), "the stiction map crosses the diagonal");
        EXPECT_NEAR_MSG(c.id + " map fixed point (m)", r.fixedPoints.front().x, c.x,
                        c.epsilon + tolerance::table4Extra);
        QVERIFY2(r.fixedPoints.front().stable, "the stiction limit cycle is stable (|slope| < 1)");
    }

    void table3_data() { addRows(3); }
    void table3() {
        QFETCH(QString, id);
        const PaperCase& c = *findPaperCase(id.toStdString());
        const MapResult& r = karnoppMap(c);
        EXPECT_NEAR_MSG(c.id + " a1", r.fit.a1, c.a1, tolerance::table3A1);
        QVERIFY(r.fitFixed.found);
        EXPECT_TRUE_MSG(std::abs(r.fitFixed.x) < tolerance::table3FixedPointBound,
                        c.id + ": the Coulomb fit's fixed point stays below 0.01 m, got " +
                            std::to_string(r.fitFixed.x));
    }

    // The paper's Coulomb claim, honestly: the ideal model has no limit cycle anywhere (its map is
    // below the diagonal from 0.002 m to 0.45 m), while the Karnopp-band Coulomb map, with its
    // crossings located, has a small stable fixed point of its own below the fit range.
    void table3BelowTheFitRange_data() { addRows(3); }
    void table3BelowTheFitRange() {
        QFETCH(QString, id);
        const PaperCase& c = *findPaperCase(id.toStdString());
        Parameters p = c.parameters();
        MapOptions o = defaultMapOptions(p);
        o.from = kBelowFrom;
        o.to = 0.45;
        o.points = 60;
        o.simulation.integrator = Integrator::DormandPrince;
        const MapResult karnopp = iterationMap(p, o);
        QCOMPARE(karnopp.fixedPoints.size(), std::size_t(1));
        const FixedPoint& fp = karnopp.fixedPoints.front();
        EXPECT_TRUE_MSG(fp.stable && fp.x > 0.01 && fp.x < 0.05,
                        c.id + ": the band's own stable cycle below the fit range, got x = " +
                            std::to_string(fp.x) + ", slope " + std::to_string(fp.slope));
        p.formulation = Formulation::Ideal;
        o.simulation.integrator = Integrator::Exact;
        const MapResult ideal = iterationMap(p, o);
        QVERIFY2(ideal.fixedPoints.empty(), "the ideal Coulomb model has no limit cycle");
        for (const MapPoint& pt : ideal.points)
            EXPECT_TRUE_MSG(pt.returned && pt.next < pt.x,
                            c.id + ": ideal map below the diagonal at x = " + std::to_string(pt.x));
        // The band's cycle shrinks with the band (alpha / 10): it is the band's, not friction's.
        Parameters narrow = c.parameters();
        narrow.alpha *= 0.1;
        o.simulation.integrator = Integrator::DormandPrince;
        const MapResult k10 = iterationMap(narrow, o);
        EXPECT_TRUE_MSG(k10.fixedPoints.empty() || k10.fixedPoints.front().x < 0.5 * fp.x,
                        c.id + ": the band's cycle shrinks as alpha falls");
    }

    void table1() {
        for (const Table1Row& row : stickslip::table1()) {
            const std::string what = std::string(name(row.law)) + ": set U membership (Table 1)";
            EXPECT_TRUE_MSG(row.computed.inU == row.paperInU, what);
        }
    }
};

QTEST_GUILESS_MAIN(TestPaperTables)
#include "tst_papertables.moc"
