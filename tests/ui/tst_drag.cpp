// A slider drag, offscreen, in the default window (no wall-clock assertions):
//  - the K_i slider moved step by step with the event loop running between the steps, as a
//    drag is: intermediate scenes reach every visible view during the drag (not only the last),
//    each view's scenes come in increasing generations, and once it stops every visible view has
//    painted the newest generation, with the slider's last value;
//  - requests that arrive while one is computed are dropped except the newest: a burst of
//    requests behind a long computation makes the worker compute the one in flight and the newest
//    pending, nothing in between.
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"
#include "ui/views/frame/view.h"
#include "ui/views/frame/plot_view.h"

#include <qwt_plot.h>

#include <QSlider>
#include <QtTest>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

// Every threshold of this suite.
struct Thresholds {
    static constexpr int dragSteps = 30;
    static constexpr int eventLoopMsPerStep = 20;  // the event loop between two steps (not timed)
    // Scenes older than the last one each visible view must have painted during the drag.
    static constexpr int minIntermediateScenes = 2;
    static constexpr int burstRequests = 25;
};

bool waitIdle(ExplorerModel& m, int timeoutMs = 120000) {
    QElapsedTimer clock;
    clock.start();
    QCoreApplication::processEvents();
    while ((m.busy() || !m.scene() || m.scene()->generation != m.requestedGeneration()) &&
           clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QCoreApplication::processEvents();
    return !m.busy() && m.scene() && m.scene()->generation == m.requestedGeneration();
}

// The generations each watched plot's canvas painted, in order.
class PaintLog : public QObject {
public:
    explicit PaintLog(const std::vector<PlotView*>& views) {
        for (PlotView* v : views) canvases_[v->plot()->canvas()] = v;
    }
    std::map<PlotView*, std::vector<unsigned long>> painted;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint)
            if (auto it = canvases_.find(watched); it != canvases_.end() && it->second->scene())
                painted[it->second].push_back(it->second->scene()->generation);
        return false;
    }

private:
    std::map<QObject*, PlotView*> canvases_;
};

}  // namespace

class TestDrag : public QObject {
    Q_OBJECT

private slots:
    void dragShowsIntermediateScenesAndEndsOnTheNewest() {
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(waitIdle(model));
        std::vector<PlotView*> visible;
        for (View* v : window.views())
            if (window.isViewShown(v->viewName()))
                if (auto* p = qobject_cast<PlotView*>(v)) visible.push_back(p);
        QVERIFY2(visible.size() >= 2, "the default layout shows several plots");
        auto* slider = window.findChild<QSlider*>(QStringLiteral("slider_Ki"));
        QVERIFY2(slider, "the K_i slider");

        PaintLog log(visible);
        qApp->installEventFilter(&log);
        const unsigned long before = model.requestedGeneration();
        slider->setSliderDown(true);  // a drag: pressed, moved, released
        const int from = slider->value();
        const int span = std::max(Thresholds::dragSteps, (slider->maximum() - slider->minimum()) / 4);
        for (int k = 1; k <= Thresholds::dragSteps; ++k) {
            slider->setValue(from - span * k / Thresholds::dragSteps > slider->minimum()
                                 ? from - span * k / Thresholds::dragSteps
                                 : from + span * k / Thresholds::dragSteps);
            QTest::qWait(Thresholds::eventLoopMsPerStep);
        }
        slider->setSliderDown(false);
        QVERIFY(waitIdle(model));
        QTest::qWait(50);  // the last paints
        qApp->removeEventFilter(&log);

        const unsigned long newest = model.requestedGeneration();
        QVERIFY2(newest - before >= unsigned(Thresholds::dragSteps) / 2, "the drag made requests");
        const double lastKi = model.parameters().Ki;
        for (PlotView* v : visible) {
            QVERIFY(v->scene());
            QCOMPARE(v->scene()->generation, newest);  // expected: every view shows the newest
            QCOMPARE(v->scene()->parameters.Ki, lastKi);
            const std::vector<unsigned long>& gens = log.painted[v];
            QVERIFY2(!gens.empty() && gens.back() == newest,
                     qPrintable(v->viewName() + QStringLiteral(": the newest scene painted last")));
            QVERIFY2(std::is_sorted(gens.begin(), gens.end()),
                     qPrintable(v->viewName() + QStringLiteral(": scenes painted in the order of their requests")));
            const std::set<unsigned long> during(gens.begin(), gens.end());
            const int intermediate = int(std::count_if(during.begin(), during.end(), [&](unsigned long g) {
                return g > before && g < newest;
            }));
            QVERIFY2(intermediate >= Thresholds::minIntermediateScenes,
                     qPrintable(QStringLiteral("%1 painted %2 scenes of the drag before the last, expected "
                                               "at least %3")
                                    .arg(v->viewName())
                                    .arg(intermediate)
                                    .arg(Thresholds::minIntermediateScenes)));
        }
        // The drag's scenes go without the map's wide scan (several times the map's cost); the
        // pause after it brings the scan, and the iteration map shows it.
        if (model.scene()->mapStatus == MapStatus::Ready) {
            QTRY_VERIFY_WITH_TIMEOUT(model.scene()->mapScan != nullptr, 20000);
            for (View* v : window.views())
                if (auto* p = qobject_cast<PlotView*>(v);
                    p && v->viewName() == QStringLiteral("iteration-map") && window.isViewShown(v->viewName()))
                    QTRY_VERIFY_WITH_TIMEOUT(p->scene() && p->scene()->mapScan, 5000);
        }
    }

    void requestsBehindALongComputationAreDroppedButTheNewest() {
        ExplorerModel model;
        QVERIFY(waitIdle(model));
        // A long computation (2 million RK4 steps), submitted at once.
        const unsigned long startedBefore = model.worker().startedCount();
        QVERIFY(model.setValue(QStringLiteral("step"), 1e-5));
        model.flush();
        // The worker picks it up; then a burst of requests, no event processed in between (the
        // worker only replaces the pending one).
        QElapsedTimer guard;
        guard.start();
        while (model.worker().startedCount() == startedBefore && guard.elapsed() < 10000)
            QThread::yieldCurrentThread();
        QCOMPARE(model.worker().startedCount(), startedBefore + 1);
        for (int k = 0; k < Thresholds::burstRequests; ++k) {
            QVERIFY(model.setValue(QStringLiteral("Ki"), 60.0 + k));
            model.flush();
        }
        QVERIFY(waitIdle(model));
        // The one in flight and the newest pending; the others never started.
        QVERIFY2(model.worker().startedCount() - startedBefore <= 2,
                 qPrintable(QStringLiteral("%1 requests computed after the long one started, expected at "
                                           "most the long one and the newest")
                                .arg(model.worker().startedCount() - startedBefore)));
        QCOMPARE(model.scene()->parameters.Ki, 60.0 + Thresholds::burstRequests - 1);
        QCOMPARE(model.scene()->generation, model.requestedGeneration());
    }
};

QTEST_MAIN(TestDrag)
#include "tst_drag.moc"
