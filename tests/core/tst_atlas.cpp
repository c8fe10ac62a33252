// The gain atlas (core/atlas.h): cells of known kind, the coarse-to-fine order, progress and
// cancel, the same cells on one thread and on all, and the Routh–Hurwitz boundary.
#include "test_scale.h"
#include "tolerances.h"

#include "core/atlas.h"
#include "core/cycle.h"
#include "core/iteration_map.h"
#include "core/paper_tables.h"
#include "core/sweep.h"

#include <QTest>

#include <atomic>
#include <set>

using namespace stickslip;

namespace {

Parameters paperCase(const char* id) {
    const PaperCase* c = findPaperCase(id);
    if (!c) qFatal("no paper case %s", id);
    return c->parameters();
}

// K_p in {5, 10} × K_i in {100, 300}: (10, 100) is Table 2, (10, 300) an unstable linear loop
// (K_d K_p = 100 < m K_i = 300).
AtlasOptions knownPlane(const Parameters& p) {
    AtlasOptions o = defaultAtlasOptions(p);
    o.x = {findSweepRow("Kp"), 5.0, 10.0, 2, false};
    o.y = {findSweepRow("Ki"), 100.0, 300.0, 2, false};
    return o;
}

}  // namespace

class TestAtlas : public QObject {
    Q_OBJECT

private slots:
    void knownCells() {
        // Table 4 (stiction, b = 0) on the Karnopp band: a cycle with the core's amplitude.
        const Parameters t4 = paperCase("table4-b0");
        const AtlasOptions o = knownPlane(t4);
        const AtlasResult a = gainAtlas(t4, o);
        QCOMPARE(a.computed, 4);
        const AtlasCell& table2 = a.cell(1, 0);
        QCOMPARE(int(table2.kind), int(CellKind::LimitCycle));
        QVERIFY(!table2.bandArtefact);  // the ideal model cycles too
        const CycleReport core = limitCycle(t4, o.initialState, o.cycle);
        EXPECT_NEAR_MSG("the cell's amplitude against limitCycle", table2.amplitude, core.amplitude, 1e-12);
        const MapResult map = iterationMap(t4, defaultMapOptions(t4));
        QCOMPARE(map.fixedPoints.size(), std::size_t(1));
        EXPECT_NEAR_MSG("the cell's amplitude against the map's fixed point", table2.amplitude, map.fixedPoints[0].x,
                        tolerance::cycleRk4Amplitude);
        QCOMPARE(int(a.cell(1, 1).kind), int(CellKind::Unstable));  // unstable linear loop diverges

        // The ideal Coulomb model settles; the Karnopp band's Coulomb cycle is the band's.
        Parameters coulomb = paperCase("table3-b2");
        const AtlasResult k = gainAtlas(coulomb, knownPlane(coulomb));
        QCOMPARE(int(k.cell(1, 0).kind), int(CellKind::LimitCycle));
        QVERIFY2(k.cell(1, 0).bandArtefact, "the Karnopp Coulomb cycle should be marked as the band's");
        coulomb.formulation = Formulation::Ideal;
        const AtlasResult i = gainAtlas(coulomb, knownPlane(coulomb));
        QCOMPARE(int(i.cell(1, 0).kind), int(CellKind::Settles));
        QCOMPARE(int(i.cell(1, 1).kind), int(CellKind::Unstable));
    }

    void refused() {
        const Parameters p;
        AtlasOptions o = defaultAtlasOptions(p);
        QVERIFY(!validate(p, o));
        AtlasOptions same = o;
        same.y.row = same.x.row;
        QVERIFY(validate(p, same));
        AtlasOptions empty = o;
        empty.x.to = empty.x.from;
        QVERIFY(validate(p, empty));
        AtlasOptions many = o;
        many.x.cells = many.y.cells = 1000;
        QVERIFY(validate(p, many));
        AtlasOptions none = o;
        none.x.row = findSweepRow("step");
        QVERIFY(validate(p, none));
    }

    void coarseToFine() {
        for (const auto& [nx, ny] : {std::pair{1, 1}, std::pair{5, 3}, std::pair{16, 16}, std::pair{17, 9}}) {
            std::vector<int> strides;
            const std::vector<int> order = coarseToFineOrder(nx, ny, &strides);
            QCOMPARE(int(order.size()), nx * ny);
            QCOMPARE(int(std::set<int>(order.begin(), order.end()).size()), nx * ny);
            QCOMPARE(order.front(), 0);
            for (std::size_t k = 1; k < order.size(); ++k)
                QVERIFY(strides[std::size_t(order[k])] <= strides[std::size_t(order[k - 1])]);
        }
        // While cells are pending, the covering cell is the corner of a computed coarse block.
        const Parameters p = [] { Parameters q; q.formulation = Formulation::Ideal; return q; }();
        AtlasOptions o = defaultAtlasOptions(p);
        o.x.cells = o.y.cells = 8;
        AtlasResult partial;
        partial.options = o;
        partial.cells.assign(64, AtlasCell{});
        QVERIFY(!coveringCell(partial, 3, 5));
        partial.cells[0].kind = CellKind::Settles;
        QCOMPARE(coveringCell(partial, 3, 5), &partial.cells[0]);
        partial.cells[4 * 8 + 0].kind = CellKind::Unstable;
        QCOMPARE(coveringCell(partial, 3, 5), &partial.cells[4 * 8 + 0]);
        partial.cells[5 * 8 + 3].kind = CellKind::LimitCycle;
        QCOMPARE(coveringCell(partial, 3, 5), &partial.cells[5 * 8 + 3]);
    }

    // The same cells on one thread and on all of them; progress once per cell, coarse first.
    void threadsAndProgress() {
        Parameters p;
        p.formulation = Formulation::Ideal;
        AtlasOptions o = defaultAtlasOptions(p);
        o.x.cells = testscale::count(12, 3);
        o.y.cells = testscale::count(10, 3);
        o.threads = 1;
        // On one thread the cells are reported in the order they are computed: coarse first, the
        // first reported of a coarser stride than the last. (On several threads a slow coarse
        // cell may be reported after finer ones.)
        std::vector<int> order;
        const AtlasResult one =
            gainAtlas(p, o, [&](int cell, const AtlasCell&, int, int) { order.push_back(cell); });
        QCOMPARE(int(order.size()), o.x.cells * o.y.cells);
        QVERIFY2(one.cells[std::size_t(order.front())].stride > one.cells[std::size_t(order.back())].stride,
                 "expected the coarse cells first");
        o.threads = 0;
        std::vector<int> seen;
        int lastDone = 0;
        const AtlasResult all = gainAtlas(p, o, [&](int cell, const AtlasCell& c, int done, int total) {
            QCOMPARE(total, o.x.cells * o.y.cells);
            QCOMPARE(done, lastDone + 1);
            lastDone = done;
            QVERIFY(c.kind != CellKind::Pending);
            seen.push_back(cell);
        });
        QCOMPARE(int(seen.size()), o.x.cells * o.y.cells);
        QCOMPARE(int(std::set<int>(seen.begin(), seen.end()).size()), o.x.cells * o.y.cells);  // once each
        for (std::size_t k = 0; k < one.cells.size(); ++k) {
            QCOMPARE(int(all.cells[k].kind), int(one.cells[k].kind));
            QCOMPARE(all.cells[k].amplitude, one.cells[k].amplitude);
        }
        std::set<int> kinds;
        for (const AtlasCell& c : one.cells) kinds.insert(int(c.kind));
        QVERIFY2(kinds.count(int(CellKind::LimitCycle)) && kinds.count(int(CellKind::Unstable)),
                 "the default plane should hold both cycles and unstable loops");
    }

    void cancel() {
        Parameters p;
        p.formulation = Formulation::Ideal;
        AtlasOptions o = defaultAtlasOptions(p);
        o.x.cells = o.y.cells = 16;
        o.threads = 2;
        std::atomic<bool> stop{false};
        const AtlasResult a = gainAtlas(p, o, [&](int, const AtlasCell&, int done, int) {
            if (done == 5) stop = true;
        }, CancelToken(&stop));
        QVERIFY(a.cancelled);
        QVERIFY(a.computed >= 5 && a.computed < 256);
    }

    void routhHurwitz() {
        const Parameters p;  // K_d = 10, m = 1
        AtlasOptions o = defaultAtlasOptions(p);
        const auto lines = routhHurwitzBoundary(p, o.x, o.y);
        QCOMPARE(lines.size(), std::size_t(1));
        QVERIFY(lines[0].size() > 10);
        for (const PlanePoint& pt : lines[0]) {
            EXPECT_NEAR_MSG("K_i on the boundary", pt.y, p.Kd * pt.x / p.m, 1e-9 * pt.y);
            QVERIFY(pt.y >= o.y.from && pt.y <= o.y.to);
        }
        // Kd across, m up: m = K_d K_p / K_i = 0.1 K_d.
        const AtlasAxis kd{findSweepRow("Kd"), 1.0, 20.0, 8, false};
        const AtlasAxis m{findSweepRow("m"), 0.1, 3.0, 8, false};
        const auto l2 = routhHurwitzBoundary(p, kd, m);
        QCOMPARE(l2.size(), std::size_t(1));
        for (const PlanePoint& pt : l2[0]) EXPECT_NEAR_MSG("m on the boundary", pt.y, pt.x * p.Kp / p.Ki, 1e-12);
        // Neither axis in the condition: no boundary.
        const AtlasAxis b{findSweepRow("b"), 0.0, 2.0, 4, false};
        const AtlasAxis v0{findSweepRow("v0"), 0.05, 0.2, 4, false};
        QVERIFY(routhHurwitzBoundary(p, b, v0).empty());
    }

    // A multistable cell has a stable cycle and a start that does not reach it: the motion from
    // the atlas's initial state settles or grows (or cycles elsewhere), while a start on the
    // scanned cycle's stick entry hunts there (the second method: limitCycle from another start).
    void multistableCells() {
        Parameters p = findPaperCase("table4-b0")->parameters();
        p.formulation = Formulation::Ideal;
        AtlasOptions o = defaultAtlasOptions(p);
        o.x = {findSweepRow("Kp"), 15.0, 40.0, testscale::count(6, 3), false};
        o.y = {findSweepRow("Ki"), 10.0, 30.0, 3, false};
        const AtlasResult a = gainAtlas(p, o);
        int multistable = 0;
        for (int iy = 0; iy < o.y.cells; ++iy)
            for (int ix = 0; ix < o.x.cells; ++ix) {
                const AtlasCell& c = a.cell(ix, iy);
                if (c.kind != CellKind::Multistable) continue;
                ++multistable;
                QVERIFY2(c.attractors >= 2, "a multistable cell with fewer than two attractors");
                QVERIFY2(c.smallestCycle > 0, "a multistable cell without a stable cycle");
                Parameters q = p;
                q.Kp = o.x.value(ix);
                q.Ki = o.y.value(iy);
                CycleOptions co = defaultCycleOptions(q);
                co.attractors = false;
                const CycleReport onCycle = limitCycle(q, mapStartState(q, c.smallestCycle), co);
                EXPECT_TRUE_MSG(onCycle.verdict == CycleVerdict::LimitCycle,
                                "from the scanned cycle's stick entry the motion should hunt: " + onCycle.reason);
                EXPECT_NEAR_MSG("the cycle reached from its stick entry (m)", onCycle.amplitude, c.smallestCycle, 1e-4);
                QVERIFY2(c.motion != CellKind::LimitCycle || std::abs(c.amplitude - c.smallestCycle) > 1e-4 ||
                             c.largestCycle > c.smallestCycle * 1.001,
                         "the motion from the initial state reaches the only cycle: not multistable");
            }
        QVERIFY2(multistable > 0, "expected multistable cells at K_i = 10 (a first slip slides into E_PID)");
        // The fold lines run along the cells' edges inside the plane.
        for (const auto& [s, e] : a.folds) {
            QVERIFY(s.x >= o.x.from - 1e-9 && e.x <= o.x.to + 1e-9);
            QVERIFY(s.y >= o.y.from - 1e-9 && e.y <= o.y.to + 1e-9);
        }
    }

    // Cells the engines refuse, or with no band S1 to take sections on, never end the atlas:
    // PD on the Karnopp band (the ideal map needs K_i > 0), F_s = 0, an RK4 period past a run.
    void awkwardPlanesComplete() {
        Parameters pd;
        pd.control = Control::PD;
        AtlasOptions o = defaultAtlasOptions(pd);
        o.cycle.simulation.integrator = Integrator::Exact;
        o.x = {findSweepRow("Kp"), 1.0, 40.0, 3, false};
        o.y = {findSweepRow("Kd"), 0.0, 2.0, 3, false};
        QCOMPARE(gainAtlas(pd, o).computed, 9);
        Parameters noFriction;
        noFriction.Fs = 0;
        noFriction.Fk = 0;
        AtlasOptions f = defaultAtlasOptions(noFriction);
        f.x.cells = 2;
        f.y.cells = 2;
        QCOMPARE(gainAtlas(noFriction, f).computed, 4);
        Parameters slow;
        AtlasOptions s = defaultAtlasOptions(slow);
        s.x = {findSweepRow("Kp"), 10.0, 11.0, 2, false};
        s.y = {findSweepRow("Ki"), 0.001, 0.002, 2, false};
        QCOMPARE(gainAtlas(slow, s).computed, 4);
    }
};

QTEST_GUILESS_MAIN(TestAtlas)
#include "tst_atlas.moc"
