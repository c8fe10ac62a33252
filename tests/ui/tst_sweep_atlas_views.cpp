// The sweep and gain-atlas views (ui/views/analysis/sweep_view.h, atlas_view.h) run by the analysis
// controller (ui/window/analysis_controller.h) and its background jobs (ui/compute/analysis_jobs.h),
// under QT_QPA_PLATFORM=offscreen: what they draw is core's result for the same inputs, clicks set
// the model's parameters as one undo step (refused outside a row's range), a changed input cancels
// the job in flight, cancel keeps a partial atlas, the views' Run and Cancel reach the controller,
// and the headless export (stickslip-explorer --export, whose path is the first argument) has
// content.
#include "sweep_atlas_tolerances.h"

#include "ui/views/view_factory.h"
#include "ui/compute/analysis_jobs.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/window/analysis_controller.h"
#include "ui/window/main_window.h"
#include "ui/output/export.h"
#include "ui/style/style.h"
#include "ui/model/undo.h"
#include "ui/views/analysis/atlas_view.h"
#include "ui/views/analysis/sweep_view.h"

#include "core/atlas.h"
#include "core/sweep.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;
using T = stickslip::ui::sweepatlas::Tolerances;

namespace {

QString explorerPath;

// Table 2 with stiction, b = 1, ideal stick-slip (exact integrator): quick and with a cycle.
ComputeRequest quickRequest() {
    ComputeRequest r;
    r.parameters.law = SlipLaw::Stiction;
    r.parameters.b = 1.0;
    r.parameters.formulation = Formulation::Ideal;
    r.simulation.integrator = Integrator::Exact;
    r.generation = 1;
    return r;
}

ScenePtr sceneOf(const ComputeRequest& r) {
    ScenePtr s = computeScene(r);
    if (!s) qFatal("the test scene was not computed");
    return s;
}

SweepView::Settings smallSweep() {
    SweepView::Settings s;
    s.row = findSweepRow("Kp");
    s.from = 6.0;
    s.to = 40.0;
    s.points = 12;
    s.logarithmic = true;
    return s;
}

AtlasView::Settings smallAtlas(int nx = 6, int ny = 5) {
    AtlasView::Settings s;
    s.x = {findSweepRow("Kp"), 2.0, 40.0, nx, false};
    s.y = {findSweepRow("Ki"), 20.0, 300.0, ny, false};
    return s;
}

double differingFraction(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return 1.0;
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    long differ = 0;
    for (int j = 0; j < x.height(); ++j)
        for (int i = 0; i < x.width(); ++i)
            if (x.pixel(i, j) != y.pixel(i, j)) ++differ;
    return double(differ) / (double(x.width()) * x.height());
}

// The colour a cell should have, by the rule of atlasview.h: amplitudes from the smallest to the
// largest cycle, logarithmic beyond a ratio of AtlasView::logAbove, else linear from 0 unless the
// smallest is more than a quarter of the largest.
QColor expectedColour(const AtlasCell& c, double lo, double hi) {
    switch (c.kind) {
    case CellKind::Settles: return style::analysis::settles();
    case CellKind::Unstable: return style::analysis::unstable();
    case CellKind::Undecided: return style::analysis::undecided();
    case CellKind::LimitCycle: {
        double t = 1.0;
        if (hi > AtlasView::logAbove * lo) t = std::log(c.amplitude / lo) / std::log(hi / lo);
        else {
            const double from = lo < 0.25 * hi ? 0.0 : lo;
            if (hi > from) t = (c.amplitude - from) / (hi - from);
        }
        return style::analysis::amplitude(t);
    }
    default: return Qt::white;
    }
}

}  // namespace

class TestSweepAtlasViews : public QObject {
    Q_OBJECT

private slots:
    // ---- the sweep ----------------------------------------------------------------------
    void sweepDrawsCoreBranches() {
        const ScenePtr scene = sceneOf(quickRequest());
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(scene);
        QVERIFY(controller.setSettings(&view, smallSweep()));
        QTRY_VERIFY_WITH_TIMEOUT(view.result() && !controller.jobRunning(&view), T::jobTimeoutMs);
        QVERIFY(!view.jobRunning());
        QVERIFY(view.resultCurrent());

        // Core for the same inputs, written out here: the model's parameters, the sweep's
        // defaults with the model's integrator and step.
        SweepOptions o = defaultSweepOptions();
        o.row = findSweepRow("Kp");
        o.from = 6.0;
        o.to = 40.0;
        o.points = 12;
        o.logarithmic = true;
        o.simulation.integrator = scene->simulation.integrator;
        o.simulation.step = scene->simulation.step;
        const SweepResult core = continueFixedPoints(scene->parameters, o);
        const SweepResult& shown = *view.result();
        QVERIFY2(!core.branches.empty(), "Table 2 with stiction hunts: the sweep has a branch");
        QCOMPARE(shown.branches.size(), core.branches.size());
        std::size_t stable = 0, unstable = 0;
        for (std::size_t b = 0; b < core.branches.size(); ++b) {
            QCOMPARE(shown.branches[b].points.size(), core.branches[b].points.size());
            for (std::size_t k = 0; k < core.branches[b].points.size(); ++k) {
                const BranchPoint& c = core.branches[b].points[k];
                const BranchPoint& s = shown.branches[b].points[k];
                QCOMPARE(s.value, c.value);
                QVERIFY2(std::abs(s.x - c.x) <= T::sameNumber * std::max(1.0, std::abs(c.x)),
                         qPrintable(QStringLiteral("branch %1 point %2: x %3, core %4").arg(b).arg(k).arg(s.x).arg(c.x)));
                QCOMPARE(s.stable, c.stable);
                (c.stable ? stable : unstable) += 1;
            }
        }
        // What is drawn: every branch point lies on a drawn branch curve of its style (solid
        // for stable, dashed for unstable).
        int onCurve = 0;
        for (const Branch& b : core.branches)
            for (const BranchPoint& p : b.points) {
                bool found = false;
                for (QwtPlotItem* item : view.plot()->itemList(QwtPlotItem::Rtti_PlotCurve)) {
                    auto* c = static_cast<QwtPlotCurve*>(item);
                    if (!c->isVisible() || c->testItemAttribute(QwtPlotItem::Legend)) continue;
                    if ((c->pen().style() == Qt::SolidLine) != p.stable) continue;
                    for (size_t i = 0; i < c->dataSize() && !found; ++i)
                        found = c->sample(i) == QPointF(p.value, p.x);
                }
                onCurve += found ? 1 : 0;
            }
        QCOMPARE(std::size_t(onCurve), stable + unstable);
    }

    // A fold is drawn on the branches, labelled with its value: Coulomb friction on a wide band
    // (alpha = 0.3 m/s, dopri5), K_p from 4.5 to 6, where a stable and an unstable cycle appear
    // together near K_p = 4.93 (tests/core/tst_sweep checks where).
    void sweepDrawsFoldsWithTheirValue() {
        ComputeRequest r;
        r.parameters.law = SlipLaw::Coulomb;
        r.parameters.alpha = 0.3;
        r.parameters.Kp = 5.0;
        r.simulation.integrator = Integrator::DormandPrince;
        r.generation = 1;
        const ScenePtr scene = sceneOf(r);
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(scene);
        SweepView::Settings settings;
        settings.row = findSweepRow("Kp");
        settings.from = 4.5;
        settings.to = 6.0;
        settings.points = 16;
        QVERIFY(controller.setSettings(&view, settings));
        QVERIFY(controller.runToCompletion(&view));
        QVERIFY(!controller.jobRunning(&view));  // the job the settings started is dropped
        QVERIFY(view.resultCurrent());
        const SweepResult& shown = *view.result();
        QCOMPARE(shown.folds.size(), std::size_t(1));
        const Fold& f = shown.folds.front();
        bool diamond = false;
        for (QwtPlotItem* item : view.plot()->itemList(QwtPlotItem::Rtti_PlotCurve)) {
            auto* c = static_cast<QwtPlotCurve*>(item);
            if (!c->isVisible() || !c->symbol() || c->symbol()->style() != QwtSymbol::Diamond) continue;
            for (size_t i = 0; i < c->dataSize(); ++i) diamond = diamond || c->sample(i) == QPointF(f.value, f.x);
        }
        QVERIFY2(diamond, "the fold's diamond at (value, x)");
        bool label = false;
        for (QwtPlotItem* item : view.plot()->itemList(QwtPlotItem::Rtti_PlotMarker)) {
            auto* m = static_cast<QwtPlotMarker*>(item);
            if (m->isVisible() && m->value() == QPointF(f.value, f.x))
                label = m->label().text().contains(QStringLiteral("4.93"));
        }
        QVERIFY2(label, "the fold's label with its value");
    }

    void sweepClickSetsTheParameterAndUndoRestoresIt() {
        ExplorerModel m;
        UndoController undo(&m);
        QVERIFY(m.setParameters(quickRequest().parameters));
        QVERIFY(m.setIntegrator(Integrator::Exact));
        m.computeNow();
        undo.stack()->clear();
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller(&m);
        QVERIFY(controller.attach(&view));
        view.setScene(m.scene());
        const double before = m.parameters().Kp;
        view.clickAt(QPointF(15.2345, 0.1));
        QCOMPARE(m.parameters().Kp, 15.2);  // 3 significant digits, as a slider gives
        QCOMPARE(undo.stack()->count(), 1);
        QVERIFY2(!view.statusIsError(), qPrintable(view.statusText()));
        undo.stack()->undo();
        QCOMPARE(m.parameters().Kp, before);
    }

    void sweepDraggingTheCurrentValueSetsItOnRelease() {
        ExplorerModel m;
        UndoController undo(&m);
        m.computeNow();
        undo.stack()->clear();
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller(&m);
        QVERIFY(controller.attach(&view));
        view.resize(T::renderSize);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setScene(m.scene());
        QCoreApplication::processEvents();
        QWidget* canvas = view.plot()->canvas();
        const int y = canvas->height() / 2;
        const int from = int(std::lround(view.plot()->transform(QwtAxis::XBottom, m.parameters().Kp))) + 2;
        const int to = int(std::lround(view.plot()->transform(QwtAxis::XBottom, 20.0)));
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, QPoint(from, y));
        for (int x = from; x <= to; x += 10) QTest::mouseMove(canvas, QPoint(x, y));
        QCOMPARE(m.parameters().Kp, Parameters{}.Kp);  // a preview until released
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, QPoint(to, y));
        QVERIFY2(std::abs(m.parameters().Kp - 20.0) <= 0.02 * 20.0,
                 qPrintable(QStringLiteral("K_p = %1 after the drag to 20").arg(m.parameters().Kp)));
        QCOMPARE(undo.stack()->count(), 1);
        QVERIFY2(!view.userNavigated(), "the drag moved the line, it did not zoom");
    }

    void sweepClickOutsideTheRowsRangeIsRefused() {
        ExplorerModel m;
        UndoController undo(&m);
        m.computeNow();
        undo.stack()->clear();
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller(&m);
        QVERIFY(controller.attach(&view));
        view.setScene(m.scene());
        const ParameterRow* kp = findSweepRow("Kp");
        QSignalSpy requested(&view, &AnalysisPlotView::valuesRequested);
        view.clickAt(QPointF(kp->max * 1.5, 0.1));
        QCOMPARE(requested.count(), 0);
        QCOMPARE(undo.stack()->count(), 0);
        QCOMPARE(m.parameters().Kp, Parameters{}.Kp);
        QVERIFY(view.statusIsError());
        QVERIFY2(view.statusText().contains(QStringLiteral("outside")), qPrintable(view.statusText()));
    }

    void sweepChangedInputCancelsTheRunningJob() {
        ComputeRequest r = quickRequest();
        const ScenePtr first = sceneOf(r);
        r.parameters.b = 0.5;
        const ScenePtr second = sceneOf(r);
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(first);
        SweepView::Settings s = smallSweep();
        s.points = 200;  // long enough to be in flight
        QVERIFY(controller.setSettings(&view, s));
        QVERIFY(controller.jobRunning(&view));
        QVERIFY(view.jobRunning());  // the view says so
        QSignalSpy shown(&view, &AnalysisPlotView::resultShown);
        view.setScene(second);  // the running job's inputs are stale now
        QCOMPARE(controller.job(&view)->replaced(), 1);
        QVERIFY(!controller.jobRunning(&view));
        QVERIFY(!view.jobRunning());
        QVERIFY(controller.run(&view));
        QTRY_VERIFY_WITH_TIMEOUT(view.result() && !controller.jobRunning(&view), T::jobTimeoutMs);
        // Only the second job's result was ever drawn.
        QCOMPARE(shown.count(), 1);
        QCOMPARE(view.resultsShown(), 1);
        QCOMPARE(view.result()->parameters.b, 0.5);
        QVERIFY(view.resultCurrent());
    }

    void sweepRerunsByItselfAfterAModelChange() {
        ComputeRequest r = quickRequest();
        SweepView view;
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.resize(T::renderSize);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setScene(sceneOf(r));
        QVERIFY(controller.setSettings(&view, smallSweep()));
        QTRY_VERIFY_WITH_TIMEOUT(view.resultCurrent(), T::jobTimeoutMs);
        r.parameters.b = 1.5;
        view.setScene(sceneOf(r));
        QVERIFY(!view.resultCurrent());
        QTRY_VERIFY_WITH_TIMEOUT(view.resultCurrent() && view.result()->parameters.b == 1.5, T::jobTimeoutMs);
        // Setting the swept parameter (a click) does not invalidate the sweep.
        r.parameters.Kp = 20.0;
        view.setScene(sceneOf(r));
        QVERIFY(view.resultCurrent());
    }

    void sweepRefusesBadSettingsWhereTyped() {
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(sceneOf(quickRequest()));
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        auto* from = view.findChild<QLineEdit*>(QStringLiteral("sweepFrom"));
        QVERIFY(from);
        const QString before = from->text();
        const double accepted = view.settings().from;
        from->setFocus();
        from->selectAll();
        QTest::keyClicks(from, QStringLiteral("abc"));
        QTest::keyClick(from, Qt::Key_Return);
        QVERIFY(view.statusIsError());
        QCOMPARE(from->text(), before);  // the last accepted value back
        // A logarithmic sweep from a negative value: core's refusal, said in the view.
        from->selectAll();
        QTest::keyClicks(from, QStringLiteral("-1"));
        QTest::keyClick(from, Qt::Key_Return);
        QVERIFY(view.statusIsError());
        QVERIFY2(view.statusText().contains(QStringLiteral("log")), qPrintable(view.statusText()));
        QCOMPARE(view.settings().from, accepted);  // the accepted settings stand
    }

    void sweepUnderPdSaysWhy() {
        ComputeRequest r = quickRequest();
        r.parameters.control = Control::PD;
        SweepView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(sceneOf(r));
        QVERIFY(!controller.run(&view));
        QVERIFY(!controller.jobRunning(&view));
        QVERIFY2(view.messageText().contains(QStringLiteral("PID")), qPrintable(view.messageText()));
    }

    // ---- the atlas ----------------------------------------------------------------------
    void atlasFillsEveryCellWithCoresKinds() {
        const ScenePtr scene = sceneOf(quickRequest());
        AtlasView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.resize(T::renderSize);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setScene(scene);
        QVERIFY(controller.setSettings(&view, smallAtlas()));
        QTRY_VERIFY_WITH_TIMEOUT(view.result() && !controller.jobRunning(&view), T::jobTimeoutMs);
        const AtlasResult& shown = *view.result();
        QVERIFY(!shown.cancelled);
        QCOMPARE(shown.computed, 30);

        AtlasOptions o = defaultAtlasOptions(scene->parameters);
        o.x = smallAtlas().x;
        o.y = smallAtlas().y;
        o.initialState = scene->initialState;
        o.cycle.simulation.integrator = scene->simulation.integrator;
        o.cycle.simulation.step = scene->simulation.step;
        const AtlasResult core = gainAtlas(scene->parameters, o);
        QCOMPARE(shown.cells.size(), core.cells.size());
        QSet<int> kinds;
        for (std::size_t k = 0; k < core.cells.size(); ++k) {
            QVERIFY2(shown.cells[k].kind != CellKind::Pending, qPrintable(QStringLiteral("cell %1 pending").arg(k)));
            QCOMPARE(int(shown.cells[k].kind), int(core.cells[k].kind));
            QVERIFY(std::abs(shown.cells[k].amplitude - core.cells[k].amplitude) <= T::sameNumber);
            kinds.insert(int(core.cells[k].kind));
        }
        QVERIFY2(kinds.size() >= 2, "the small atlas crosses the Routh–Hurwitz line: more than one kind");
        // Hovering a cell names its verdict.
        const QString hover = view.describeAt(QPointF(o.x.value(2), o.y.value(3)));
        QVERIFY2(hover.contains(QString::fromUtf8(name(core.cell(2, 3).kind).data())), qPrintable(hover));

        // Painted: the centre pixel of (most) cells is the colour of its kind.
        view.plot()->replot();
        const QImage canvas = view.plot()->canvas()->grab().toImage();
        double lo = 0, hi = 0;
        bool any = false;
        for (const AtlasCell& c : core.cells)
            if (c.kind == CellKind::LimitCycle) {
                lo = any ? std::min(lo, c.amplitude) : c.amplitude;
                hi = any ? std::max(hi, c.amplitude) : c.amplitude;
                any = true;
            }
        int right = 0;
        for (int iy = 0; iy < o.y.cells; ++iy)
            for (int ix = 0; ix < o.x.cells; ++ix) {
                const int px = int(std::lround(view.plot()->transform(QwtAxis::XBottom, o.x.value(ix))));
                const int py = int(std::lround(view.plot()->transform(QwtAxis::YLeft, o.y.value(iy))));
                const double dpr = canvas.devicePixelRatio();
                const QColor got = canvas.pixelColor(int(px * dpr), int(py * dpr));
                const QColor want = expectedColour(core.cell(ix, iy), lo, hi);
                if (std::abs(got.red() - want.red()) + std::abs(got.green() - want.green()) +
                        std::abs(got.blue() - want.blue()) <= 6)
                    ++right;
            }
        const double share = double(right) / double(o.x.cells * o.y.cells);
        QVERIFY2(share >= T::minCellsPaintedTheirColour,
                 qPrintable(QStringLiteral("%1 of the cells are painted in their kind's colour, expected at least %2")
                                .arg(share).arg(T::minCellsPaintedTheirColour)));
    }

    void atlasClickLoadsTheCellsParameters() {
        ExplorerModel m;
        UndoController undo(&m);
        QVERIFY(m.setParameters(quickRequest().parameters));
        QVERIFY(m.setIntegrator(Integrator::Exact));
        m.computeNow();
        undo.stack()->clear();
        AtlasView view;
        view.setAutoRun(false);
        AnalysisController controller(&m);
        QVERIFY(controller.attach(&view));
        view.setScene(m.scene());
        QVERIFY(controller.setSettings(&view, smallAtlas()));
        const AtlasAxis x = smallAtlas().x, y = smallAtlas().y;
        // A point inside cell (4, 1), off its centre.
        view.clickAt(QPointF(x.value(4) + 0.2 * (x.value(5) - x.value(4)), y.value(1) - 0.1 * (y.value(1) - y.value(0))));
        QCOMPARE(m.parameters().Kp, x.value(4));
        QCOMPARE(m.parameters().Ki, y.value(1));
        QCOMPARE(undo.stack()->count(), 1);  // both values in one step
        undo.stack()->undo();
        QCOMPARE(m.parameters().Kp, Parameters{}.Kp);
        QCOMPARE(m.parameters().Ki, Parameters{}.Ki);
        // Outside the plane: nothing; outside a row's range: refused.
        QSignalSpy requested(&view, &AnalysisPlotView::valuesRequested);
        view.clickAt(QPointF(x.to * 3, y.from));
        QCOMPARE(requested.count(), 0);
        AtlasView::Settings wide = smallAtlas();
        wide.y.to = findSweepRow("Ki")->max * 2;
        QVERIFY(controller.setSettings(&view, wide));
        view.clickAt(QPointF(wide.x.value(0), wide.y.value(wide.y.cells - 1)));
        QCOMPARE(requested.count(), 0);
        QVERIFY(view.statusIsError());
        QCOMPARE(undo.stack()->count(), 1);
    }

    void atlasRefusesBadSettingsWhereTyped() {
        AtlasView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(sceneOf(quickRequest()));
        // The same parameter on both axes.
        auto* x = view.findChild<QComboBox*>(QStringLiteral("xParameter"));
        QVERIFY(x);
        const int ki = x->findData(QStringLiteral("Ki"));
        QVERIFY(ki >= 0);
        x->setCurrentIndex(ki);
        emit x->activated(ki);
        QVERIFY(view.statusIsError());
        QVERIFY2(view.statusText().contains(QStringLiteral("different")), qPrintable(view.statusText()));
        QCOMPARE(view.settings().x.row, findSweepRow("Kp"));
        QCOMPARE(x->currentData().toString(), QStringLiteral("Kp"));  // the chooser put back
        // Too many cells for the view.
        auto* cells = view.findChild<QLineEdit*>(QStringLiteral("yCells"));
        QVERIFY(cells);
        cells->setText(QString::number(AtlasView::maxCellsPerAxis + 1));
        cells->setModified(true);
        emit cells->editingFinished();
        QVERIFY(view.statusIsError());
        QCOMPARE(view.settings().y.cells, AtlasView::defaultCells);
        QCOMPARE(cells->text(), QString::number(AtlasView::defaultCells));
    }

    void atlasChangedInputCancelsTheRunningJob() {
        ComputeRequest r = quickRequest();
        const ScenePtr first = sceneOf(r);
        r.parameters.b = 0.5;
        const ScenePtr second = sceneOf(r);
        AtlasView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(first);
        QVERIFY(controller.setSettings(&view, smallAtlas(24, 24)));
        QVERIFY(controller.jobRunning(&view));
        QVERIFY(view.jobRunning());
        QSignalSpy shown(&view, &AnalysisPlotView::resultShown);
        view.setScene(second);
        QCOMPARE(controller.job(&view)->replaced(), 1);
        QVERIFY(controller.setSettings(&view, smallAtlas()));
        QTRY_VERIFY_WITH_TIMEOUT(view.result() && !controller.jobRunning(&view), T::jobTimeoutMs);
        QCOMPARE(shown.count(), 1);
        QCOMPARE(view.result()->parameters.b, 0.5);
        QCOMPARE(view.result()->options.x.cells, 6);
        // The partial pictures drawn were all of the current job's inputs.
        QCOMPARE(view.shown()->parameters.b, 0.5);
    }

    void atlasCancelKeepsAPartialAtlasMarkedCancelled() {
        ComputeRequest r;  // Table 2: the Karnopp band on the fixed step, slower per cell
        r.generation = 1;
        AtlasView view;
        view.setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(sceneOf(r));
        QVERIFY(controller.setSettings(&view, smallAtlas(40, 40)));
        // Until the first cell (the corner of the coarsest block, which covers them all) is drawn.
        QTRY_VERIFY_WITH_TIMEOUT(view.partialsShown() > 0 && view.shown()->cell(0, 0).kind != CellKind::Pending,
                                 T::jobTimeoutMs);
        const QString dir = qEnvironmentVariable("STICKSLIP_SCREENSHOT_DIR");
        if (!dir.isEmpty()) renderViewImage(view, T::renderSize).save(QDir(dir).filePath(QStringLiteral("atlas-partial.png")));
        controller.cancel(&view);
        QTRY_VERIFY_WITH_TIMEOUT(!controller.jobRunning(&view), T::jobTimeoutMs);
        QVERIFY(!view.jobRunning());
        if (!dir.isEmpty()) renderViewImage(view, T::renderSize).save(QDir(dir).filePath(QStringLiteral("atlas-cancelled.png")));
        QVERIFY(view.result());
        const AtlasResult& a = *view.result();
        QVERIFY(a.cancelled);
        QVERIFY(a.computed > 0);
        QVERIFY(a.computed < 1600);
        int computed = 0;
        for (const AtlasCell& c : a.cells) computed += c.kind != CellKind::Pending ? 1 : 0;
        QCOMPARE(computed, a.computed);
        QVERIFY(!view.resultCurrent());
        QVERIFY2(view.statusText().contains(QStringLiteral("Cancelled")), qPrintable(view.statusText()));
        // Every pending cell is drawn from a computed coarser one.
        for (int iy = 0; iy < 40; ++iy)
            for (int ix = 0; ix < 40; ++ix) QVERIFY(coveringCell(a, ix, iy) != nullptr);
    }

    // ---- both -----------------------------------------------------------------------------
    // A view closed while its job runs: the job is cancelled and waited for, nothing is delivered
    // to the freed view, and the controller lets the view go (run under ASan or valgrind to see a
    // regression). The same when the controller goes first: its jobs stop, the views stay whole.
    void viewDestroyedWhileItsJobRuns() {
        ComputeRequest r;
        r.generation = 1;
        const ScenePtr scene = sceneOf(r);
        for (int k = 0; k < 3; ++k) {
            auto controller = std::make_unique<AnalysisController>();
            auto* atlas = new AtlasView();
            atlas->setAutoRun(false);
            QVERIFY(controller->attach(atlas));
            atlas->setScene(scene);
            QVERIFY(controller->setSettings(atlas, smallAtlas(40, 40)));
            auto* sweep = new SweepView();
            sweep->setAutoRun(false);
            QVERIFY(controller->attach(sweep));
            sweep->setScene(scene);
            SweepView::Settings s = smallSweep();
            s.points = 400;
            QVERIFY(controller->setSettings(sweep, s));
            QVERIFY(controller->jobRunning(atlas) && controller->jobRunning(sweep));
            if (k >= 1) QTRY_VERIFY_WITH_TIMEOUT(atlas->partialsShown() > 0, T::jobTimeoutMs);
            if (k == 2) {
                const int sweeps = sweep->resultsShown(), atlases = atlas->resultsShown(), partials = atlas->partialsShown();
                controller.reset();  // the jobs cancelled and waited for; nothing reaches the views
                QCoreApplication::processEvents();
                QCOMPARE(sweep->resultsShown(), sweeps);
                QCOMPARE(atlas->resultsShown(), atlases);
                QCOMPARE(atlas->partialsShown(), partials);
            }
            const View* atlasKey = atlas;
            const View* sweepKey = sweep;
            delete atlas;
            delete sweep;
            if (controller) QVERIFY(!controller->attached(atlasKey) && !controller->attached(sweepKey));
            QCoreApplication::processEvents();  // anything posted by the jobs is dropped with them
        }
    }

    // The view's Run and Cancel are requests: alone, the view starts nothing; attached, the
    // controller runs the job, the button turns to Cancel and cancels it (the partial atlas drawn,
    // marked cancelled). "auto" states the controller's delay.
    void runAndCancelAreRequestsToTheController() {
        ComputeRequest r;  // Table 2: the Karnopp band on the fixed step, slower per cell
        r.generation = 1;
        AtlasView view;
        view.setAutoRun(false);
        view.setScene(sceneOf(r));
        auto* button = view.findChild<QPushButton*>(QStringLiteral("runButton"));
        QVERIFY(button);
        QSignalSpy runs(&view, &AnalysisPlotView::runRequested);
        QSignalSpy cancels(&view, &AnalysisPlotView::cancelRequested);
        button->click();
        QCOMPARE(runs.count(), 1);
        QVERIFY2(!view.jobRunning(), "a view alone starts no job");
        QCOMPARE(button->text(), QStringLiteral("Run"));

        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        QVERIFY(controller.attach(&view));  // once, however often asked
        QVERIFY(controller.attached(&view));
        auto* autoRun = view.findChild<QCheckBox*>(QStringLiteral("autoRun"));
        QVERIFY(autoRun);
        QVERIFY2(autoRun->toolTip().contains(QString::number(AnalysisController::rerunDelayMs)),
                 qPrintable(autoRun->toolTip()));
        button->click();
        QCOMPARE(runs.count(), 2);
        QVERIFY(controller.jobRunning(&view));
        QVERIFY(view.jobRunning());
        QCOMPARE(button->text(), QStringLiteral("Cancel"));
        button->click();
        QCOMPARE(cancels.count(), 1);
        QTRY_VERIFY_WITH_TIMEOUT(!controller.jobRunning(&view), T::jobTimeoutMs);
        QVERIFY(!view.jobRunning());
        QCOMPARE(button->text(), QStringLiteral("Run"));
        QVERIFY(view.result());
        QVERIFY(view.result()->cancelled);
        QCOMPARE(controller.job(&view)->replaced(), 0);

        // Detached, the view's requests reach nothing again.
        controller.detach(&view);
        QVERIFY(!controller.attached(&view));
        QVERIFY(!controller.job(&view));
        button->click();
        QCOMPARE(runs.count(), 3);
        QVERIFY(!view.jobRunning());
        QVERIFY2(!controller.attach(nullptr), "nothing to attach");
    }

    // In the window: tabs beside the iteration map (the map in front) at 1920x1080 and at
    // 1280x720; raised, a view computes by itself, and its clicks reach the model. With
    // STICKSLIP_SCREENSHOT_DIR set, the window is saved there with each view raised.
    void windowHasThemBesideTheMap_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1920x1080") << QSize(1920, 1080);
        QTest::newRow("1280x720") << QSize(1280, 720);
    }
    void windowHasThemBesideTheMap() {
        QFETCH(QSize, size);
        ExplorerModel m;
        MainWindow w(&m);
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(!m.busy() && m.scene(), T::jobTimeoutMs);
        QDockWidget* map = w.dock(QStringLiteral("iteration-map"));
        QVERIFY(map);
        QTRY_VERIFY(w.isViewShown(QStringLiteral("iteration-map")));
        const QString dir = qEnvironmentVariable("STICKSLIP_SCREENSHOT_DIR");
        for (const QString& name : {QStringLiteral("sweep"), QStringLiteral("atlas")}) {
            QDockWidget* dock = w.dock(name);
            QVERIFY(dock);
            QVERIFY2(w.tabifiedDockWidgets(map).contains(dock), qPrintable(name + QStringLiteral(" beside the map")));
            QVERIFY(!w.isViewShown(name));  // the map is in front
            auto* view = qobject_cast<AnalysisPlotView*>(w.view(name));
            QVERIFY(view);
            QVERIFY(w.analysisController()->attached(view));
            QVERIFY(!view->hasResult());  // nothing computed behind the tab
            dock->raise();
            QTRY_VERIFY_WITH_TIMEOUT(view->resultCurrent(), T::jobTimeoutMs);
            if (!dir.isEmpty()) {
                QTest::qWait(200);
                w.grab().save(QDir(dir).filePath(QStringLiteral("window-%1-%2x%3.png").arg(name).arg(size.width()).arg(size.height())));
            }
        }
        // A click in the raised atlas loads its cell into the model.
        auto* atlas = qobject_cast<AtlasView*>(w.view(QStringLiteral("atlas")));
        const AtlasAxis x = atlas->settings().x, y = atlas->settings().y;
        atlas->clickAt(QPointF(x.value(3), y.value(5)));
        QCOMPARE(m.parameters().Kp, x.value(3));
        QCOMPARE(m.parameters().Ki, y.value(5));
        QVERIFY(w.undoController()->stack()->canUndo());
    }

    void controlsLeaveTheCanvasRoomAtDockSize_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("sweep") << QStringLiteral("sweep");
        QTest::newRow("atlas") << QStringLiteral("atlas");
    }
    void controlsLeaveTheCanvasRoomAtDockSize() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        auto* view = qobject_cast<AnalysisPlotView*>(v.get());
        QVERIFY(view);
        view->setAutoRun(false);
        view->resize(T::dockSize);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view));
        view->setScene(sceneOf(quickRequest()));
        QCoreApplication::processEvents();
        const double share = double(view->plot()->canvas()->height()) / view->height();
        QVERIFY2(share >= T::minCanvasHeightShare,
                 qPrintable(QStringLiteral("canvas %1 of the height, expected at least %2").arg(share).arg(T::minCanvasHeightShare)));
    }

    // A made-up atlas (no job): settles everywhere, one column multistable (its motion settles),
    // one fold segment along that column's left edge. The multistable cells show the dot pattern
    // over the settles colour, the others are plain; the fold line is drawn in its own ink; the
    // legend lists the dots, the fold and the initial state; the hover and the counts say it.
    void atlasDrawsMultistableDotsFoldsAndTheirLegend() {
        const ScenePtr scene = sceneOf(quickRequest());
        AtlasView view;
        view.setAutoRun(false);
        view.resize(T::renderSize);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        AnalysisController controller;
        QVERIFY(controller.attach(&view));
        view.setScene(scene);
        QVERIFY(controller.setSettings(&view, smallAtlas(6, 5)));
        auto atlas = std::make_shared<AtlasResult>();
        atlas->parameters = scene->parameters;
        atlas->options = defaultAtlasOptions(scene->parameters);
        atlas->options.x = smallAtlas(6, 5).x;
        atlas->options.y = smallAtlas(6, 5).y;
        atlas->options.initialState = scene->initialState;
        atlas->cells.resize(30);
        const int multiColumn = 4;
        for (int iy = 0; iy < 5; ++iy)
            for (int ix = 0; ix < 6; ++ix) {
                AtlasCell& c = atlas->cells[std::size_t(iy * 6 + ix)];
                c.kind = ix == multiColumn ? CellKind::Multistable : CellKind::Settles;
                c.motion = CellKind::Settles;
                c.attractors = ix == multiColumn ? 2 : 1;
                c.fixedPoints = ix == multiColumn ? 2 : 0;
                if (ix == multiColumn) c.smallestCycle = c.largestCycle = 0.12f;
            }
        atlas->computed = 30;
        atlas->folds = foldLines(*atlas);
        QVERIFY(!atlas->folds.empty());
        view.showPartial(atlas, *view.currentInputs());
        view.plot()->replot();
        const QImage canvas = view.plot()->canvas()->grab().toImage().convertToFormat(QImage::Format_RGB32);
        // To look at it: STICKSLIP_SAVE_IMAGES=DIR writes the whole view there.
        if (const QString dir = qEnvironmentVariable("STICKSLIP_SAVE_IMAGES"); !dir.isEmpty())
            view.grab().save(QDir(dir).filePath(QStringLiteral("atlas-multistable.png")));
        const double dpr = canvas.devicePixelRatio();
        const QColor plain = style::analysis::settles();
        // The share of pixels in a cell's inner square (away from its edges, the fold and the
        // cross-hair) that are not the settles colour.
        auto dotted = [&](int ix, int iy) {
            const AtlasAxis& ax = atlas->options.x;
            const AtlasAxis& ay = atlas->options.y;
            const double cx = view.plot()->transform(QwtAxis::XBottom, ax.value(ix));
            const double cy = view.plot()->transform(QwtAxis::YLeft, ay.value(iy));
            const double hw = 0.25 * std::abs(view.plot()->transform(QwtAxis::XBottom, ax.value(1)) -
                                              view.plot()->transform(QwtAxis::XBottom, ax.value(0)));
            const double hh = 0.25 * std::abs(view.plot()->transform(QwtAxis::YLeft, ay.value(1)) -
                                              view.plot()->transform(QwtAxis::YLeft, ay.value(0)));
            int other = 0, all = 0;
            for (int j = int((cy - hh) * dpr); j <= int((cy + hh) * dpr); ++j)
                for (int i = int((cx - hw) * dpr); i <= int((cx + hw) * dpr); ++i) {
                    if (i < 0 || j < 0 || i >= canvas.width() || j >= canvas.height()) continue;
                    const QColor got = canvas.pixelColor(i, j);
                    ++all;
                    if (std::abs(got.red() - plain.red()) + std::abs(got.green() - plain.green()) +
                            std::abs(got.blue() - plain.blue()) > 30)
                        ++other;
                }
            return all ? double(other) / all : 0.0;
        };
        // The bottom row (away from the legend in the upper left), columns away from the
        // cross-hair at K_p = 10.
        const double multi = dotted(multiColumn, 0), plainShare = dotted(2, 0);
        QVERIFY2(multi > 0.04 && multi < 0.5,
                 qPrintable(QStringLiteral("dots cover %1 of a multistable cell, expected 4 %..50 %").arg(multi)));
        QVERIFY2(plainShare < 0.02, qPrintable(QStringLiteral("a settles cell has %1 other pixels").arg(plainShare)));
        // The fold: its ink on the column's left edge, halfway up the plane.
        {
            const double ex = 0.5 * (atlas->options.x.value(multiColumn - 1) + atlas->options.x.value(multiColumn));
            const double px = view.plot()->transform(QwtAxis::XBottom, ex);
            const double py = view.plot()->transform(QwtAxis::YLeft, atlas->options.y.value(0));
            bool ink = false;
            for (int di = -3; di <= 3 && !ink; ++di) {
                const QColor got = canvas.pixelColor(int((px + di) * dpr), int(py * dpr));
                ink = got.red() > 150 && got.green() < 60 && got.blue() > 80;  // magenta
            }
            QVERIFY2(ink, "the fold line is drawn on the cell edge");
        }
        // The legend lists them.
        QStringList legend;
        for (QwtPlotItem* item : view.plot()->itemList())
            if (item->isVisible() && item->testItemAttribute(QwtPlotItem::Legend)) legend << item->title().text();
        const QString all = legend.join(QStringLiteral(" | "));
        QVERIFY2(all.contains(QStringLiteral("multistable")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("fold")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("(y, x, v) = ")), qPrintable(all));
        // The hover names the attractors and the motion from the initial state; the counts too.
        const QString hover = view.describeAt(QPointF(atlas->options.x.value(multiColumn), atlas->options.y.value(2)));
        QVERIFY2(hover.contains(QStringLiteral("multistable: 2 attractors")) && hover.contains(QStringLiteral("the motion: settles")),
                 qPrintable(hover));
        const QString counts = AtlasView::countsText(*atlas);
        QVERIFY2(counts.contains(QStringLiteral("5 multistable")) && counts.contains(QStringLiteral("(y, x, v) =")),
                 qPrintable(counts));
    }

    void headlessExportHasContent_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("sweep") << QStringLiteral("sweep");
        QTest::newRow("atlas") << QStringLiteral("atlas");
    }
    void headlessExportHasContent() {
        QFETCH(QString, name);
        if (explorerPath.isEmpty()) QSKIP("no stickslip-explorer path given");
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString file = dir.filePath(name + QStringLiteral(".png"));
        const QSize size = T::renderSize;
        QProcess p;
        p.start(explorerPath, {QStringLiteral("--export"), file, QStringLiteral("--view"), name, QStringLiteral("--size"),
                               QStringLiteral("%1x%2").arg(size.width()).arg(size.height())});
        QVERIFY(p.waitForFinished(T::jobTimeoutMs * 2));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QImage exported(file);
        QCOMPARE(exported.size(), size);
        // The same view of the same model without a result: its frame alone.
        ComputeRequest table2;
        table2.generation = 1;
        std::unique_ptr<View> empty(createView(name));
        qobject_cast<AnalysisPlotView*>(empty.get())->setAutoRun(false);
        empty->setScene(sceneOf(table2));
        const QImage frame = renderViewImage(*empty, size);
        const double changed = differingFraction(exported, frame);
        QVERIFY2(changed >= T::minContentFraction,
                 qPrintable(QStringLiteral("%1 of the pixels differ from the render without a result, expected at least %2")
                                .arg(changed).arg(T::minContentFraction)));
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    // The first argument not starting with '-' is stickslip-explorer; the rest go to QtTest.
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (explorerPath.isEmpty() && argv[i][0] != '-') explorerPath = QString::fromLocal8Bit(argv[i]);
        else rest.push_back(argv[i]);
    }
    TestSweepAtlasViews test;
    return QTest::qExec(&test, int(rest.size()), rest.data());
}

#include "tst_sweep_atlas_views.moc"
