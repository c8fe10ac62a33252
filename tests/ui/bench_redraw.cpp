// Benchmarks of the explorer's responsiveness (not part of ctest; run bin/bench_redraw under
// QT_QPA_PLATFORM=offscreen or a real display):
//
//  - changeToRedraw: from a parameter change (K_i) to every visible view of the default window
//    redrawn, for the Table 2 PID scene with its 20 s orbit (the iteration map included, since the
//    map view is visible by default). Each iteration alternates K_i so that nothing is reused.
//    Twice: with the orbits' layers painted ahead on the thread pool (LayerAhead; the window's
//    default on four cores or more) and painted by each view's paint in turn, so the two compare
//    under the same load.
//  - sceneDeliveryBreakdown: the GUI thread's share per visible view (setScene, repaint) and the
//    analysis panel, beside the compute.
//  - eventLoopLatencyDuringMap: a 5 ms QTimer on the GUI thread while the worker computes a
//    200-point iteration map; reports the largest lateness of a tick while the map is computed,
//    and separately once the scene has arrived (the GUI thread then redraws the views).
//
// Besides QBENCHMARK's mean, each prints the median over its runs ("median ..." lines).
#include "ui/analysispanel.h"
#include "ui/computeworker.h"
#include "ui/explorermodel.h"
#include "ui/mainwindow.h"
#include "ui/view.h"
#include "ui/views/polylineraster.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool waitIdle(ExplorerModel& m, int timeoutMs = 60000) {
    QElapsedTimer clock;
    clock.start();
    QCoreApplication::processEvents();
    while ((m.busy() || !m.scene() || m.scene()->generation != m.requestedGeneration()) &&
           clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    return !m.busy() && m.scene() && m.scene()->generation == m.requestedGeneration();
}

}  // namespace

class BenchRedraw : public QObject {
    Q_OBJECT
    const bool defaultAhead_ = LayerAhead::enabled();

private slots:
    void changeToRedraw_data() {
        QTest::addColumn<bool>("ahead");
        QTest::newRow("orbits painted ahead") << true;  // on the thread pool (the default on >= 4 cores)
        QTest::newRow("orbits painted in the paint") << false;  // one after another, for comparison
    }

    void changeToRedraw() {
        QFETCH(bool, ahead);
        LayerAhead::setEnabled(ahead);
        ExplorerModel model;
        QElapsedTimer clock;
        double deliveredAt = 0.0, shownAt = 0.0;
        // Connected before the window's own connection: runs first, when the scene arrives.
        connect(&model, &ExplorerModel::sceneChanged, this,
                [&] { deliveredAt = double(clock.nsecsElapsed()) / 1e6; });
        double submittedAt = 0.0;
        connect(&model, &ExplorerModel::busyChanged, this, [&](bool busy) {
            if (busy) submittedAt = double(clock.nsecsElapsed()) / 1e6;
        });
        std::atomic<qint64> emittedAt{0};
        connect(&model.worker(), &ComputeWorker::sceneReady, this,
                [&] { emittedAt = clock.nsecsElapsed(); }, Qt::DirectConnection);
        MainWindow window(&model);
        connect(&window, &MainWindow::sceneShown, this,
                [&] { shownAt = double(clock.nsecsElapsed()) / 1e6; });
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(waitIdle(model));
        QTest::qWait(200);

        std::vector<double> total, compute, redraw, arrive, handle, emitted, setValueMs, submitted;
        int flip = 0;
        auto once = [&] {
            // Nothing of the previous change left to paint: each run measures its own change.
            QTest::qWait(30);
            clock.start();
            model.setValue(QStringLiteral("Ki"), (flip++ % 2) ? 100.0 : 99.0);
            setValueMs.push_back(double(clock.nsecsElapsed()) / 1e6);
            QVERIFY(waitIdle(model));
            QCoreApplication::processEvents();  // the paint events the new scene posted
            const double computed = double(clock.nsecsElapsed()) / 1e6;
            // The views got the scene in sceneChanged (setScene + replot); paint what is visible.
            for (View* v : window.views())
                if (window.isViewShown(v->viewName())) v->repaint();
            const double done = double(clock.nsecsElapsed()) / 1e6;
            total.push_back(done);
            compute.push_back(computed);
            redraw.push_back(done - computed);
            arrive.push_back(deliveredAt);
            emitted.push_back(double(emittedAt.load()) / 1e6);
            submitted.push_back(submittedAt);
            handle.push_back(shownAt - deliveredAt);
        };
        const unsigned long aheadStarted = LayerAhead::startedCount();
        const unsigned long aheadAdopted = LayerAhead::adoptedCount();
        QBENCHMARK { once(); }
        for (int i = 0; i < 15; ++i) once();
        qInfo("orbit layers painted ahead on the thread pool: %lu, blitted by the paint: %lu",
              LayerAhead::startedCount() - aheadStarted, LayerAhead::adoptedCount() - aheadAdopted);
        const QList<View*> views = window.views();
        const auto visible = std::count_if(views.begin(), views.end(), [&window](View* v) {
            return window.isViewShown(v->viewName());
        });
        qInfo("median change->redraw %.1f ms (until the model is idle and the posted paint events are done: %.1f ms; "
              "forced repaint of the visible views after that: %.1f ms; the worker's own compute: %.1f ms; "
              "setValue returns after %.1f ms, the request goes to the worker after %.1f ms, the worker emits the scene after %.1f ms, it arrives after %.1f ms, handing it to the views and the panel takes %.1f ms) "
              "over %zu runs; visible views: %lld",
              median(total), median(compute), median(redraw), model.lastComputeMilliseconds(),
              median(setValueMs), median(submitted), median(emitted), median(arrive), median(handle), total.size(), qlonglong(visible));
        LayerAhead::setEnabled(defaultAhead_);
    }

    // Where the GUI thread's time goes when a scene arrives: each view's setScene (building its
    // curves) and its repaint, and the analysis panel, for the same Table 2 PID scenes. The
    // compute itself runs on the worker thread (and is timed here too, synchronously).
    void sceneDeliveryBreakdown() {
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(waitIdle(model));
        QTest::qWait(200);
        struct Part {
            QString name;
            std::vector<double> setScene, repaint;
        };
        std::vector<Part> parts;
        for (View* v : window.views())
            if (window.isViewShown(v->viewName())) parts.push_back({v->viewName(), {}, {}});
        std::vector<double> analysis, compute, trajectories;
        ScenePtr previous = model.scene();
        for (int i = 0; i < 15; ++i) {
            ComputeRequest request = model.currentRequest();
            request.parameters.Ki = (i % 2) ? 100.0 : 99.0;
            request.generation = 100000 + i;
            QElapsedTimer clock;
            clock.start();
            ComputeRequest withoutMap = request;
            withoutMap.wantMap = false;
            clock.restart();
            (void)computeScene(withoutMap, {}, previous.get());
            trajectories.push_back(double(clock.nsecsElapsed()) / 1e6);
            clock.restart();
            const ScenePtr scene = computeScene(request, {}, previous.get());
            compute.push_back(double(clock.nsecsElapsed()) / 1e6);
            previous = scene;
            for (Part& part : parts) {
                View* v = window.view(part.name);
                clock.restart();
                v->setScene(scene);
                part.setScene.push_back(double(clock.nsecsElapsed()) / 1e6);
                clock.restart();
                v->repaint();
                part.repaint.push_back(double(clock.nsecsElapsed()) / 1e6);
            }
            clock.restart();
            window.analysisPanel()->setScene(scene);
            window.analysisPanel()->repaint();
            analysis.push_back(double(clock.nsecsElapsed()) / 1e6);
        }
        QString text;
        double total = 0.0;
        for (const Part& part : parts) {
            text += QStringLiteral("%1 %2 + %3 ms; ")
                        .arg(part.name)
                        .arg(median(part.setScene), 0, 'f', 1)
                        .arg(median(part.repaint), 0, 'f', 1);
            total += median(part.setScene) + median(part.repaint);
        }
        qInfo("median per scene, setScene + repaint: %s analysis panel %.1f ms; views and panel %.1f ms "
              "in all; compute (map included) %.1f ms, of which the trajectories and linear analysis "
              "%.1f ms",
              qPrintable(text), median(analysis), total + median(analysis), median(compute),
              median(trajectories));
    }

    void changeToRedrawWithoutMap() {
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.dock(QStringLiteral("iteration-map"))->hide();
        QVERIFY(!model.mapWanted());
        QVERIFY(waitIdle(model));
        std::vector<double> total;
        int flip = 0;
        for (int i = 0; i < 21; ++i) {
            QTest::qWait(30);
            QElapsedTimer clock;
            clock.start();
            model.setValue(QStringLiteral("Ki"), (flip++ % 2) ? 100.0 : 99.0);
            QVERIFY(waitIdle(model));
            QCoreApplication::processEvents();
            for (View* v : window.views())
                if (window.isViewShown(v->viewName())) v->repaint();
            total.push_back(double(clock.nsecsElapsed()) / 1e6);
        }
        qInfo("median change->redraw without the map view %.1f ms over %zu runs", median(total), total.size());
    }

    void eventLoopLatencyDuringMap_data() {
        QTest::addColumn<bool>("withWindow");
        QTest::newRow("window") << true;    // the scene's delivery repaints every visible view
        QTest::newRow("model only") << false;  // what the worker thread alone costs the GUI thread
    }

    void eventLoopLatencyDuringMap() {
        QFETCH(bool, withWindow);
        ExplorerModel model;
        std::unique_ptr<MainWindow> window;
        if (withWindow) {
            window = std::make_unique<MainWindow>(&model);
            window->show();
            QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        } else {
            model.setMapWanted(true);
        }
        QVERIFY(waitIdle(model));
        model.setMapPoints(200);
        QVERIFY(waitIdle(model));

        std::vector<double> computing, drawing, mapMs;
        for (int run = 0; run < 5; ++run) {
            QTest::qWait(150);  // the previous scene painted: this run measures its change only
            QElapsedTimer clock;
            qint64 last = 0;
            double worstComputing = 0.0, worstDrawing = 0.0;
            bool arrived = false;
            const QMetaObject::Connection arrival =
                connect(&model, &ExplorerModel::sceneChanged, this, [&](const ScenePtr& s) {
                    if (s->generation == model.requestedGeneration() && s->map &&
                        int(s->map->points.size()) == 200)
                        arrived = true;
                });
            QTimer tick;
            tick.setTimerType(Qt::PreciseTimer);
            tick.setInterval(5);
            QObject::connect(&tick, &QTimer::timeout, [&] {
                const qint64 now = clock.nsecsElapsed();
                const double late = double(now - last) / 1e6 - 5.0;
                // Until the scene is there, the GUI thread only waits for the worker; a tick that
                // comes after the delivery measures the redraw of the views instead.
                double& worst = arrived ? worstDrawing : worstComputing;
                worst = std::max(worst, late);
                last = now;
            });
            clock.start();
            tick.start();
            model.setValue(QStringLiteral("Ki"), 90.0 + run);  // a new map of 200 points
            QVERIFY(waitIdle(model, 300000));
            QTest::qWait(100);  // the paints of the new scene
            tick.stop();
            disconnect(arrival);
            QVERIFY(arrived);
            QVERIFY(model.scene()->map);
            QCOMPARE(int(model.scene()->map->points.size()), 200);
            computing.push_back(worstComputing);
            drawing.push_back(worstDrawing);
            mapMs.push_back(model.lastComputeMilliseconds());
        }
        qInfo("median max lateness of a 5 ms timer while the worker computes a 200-point map (%s): %.1f ms; "
              "after the scene arrives (the views redrawn): %.1f ms (scene computed in %.0f ms, median of "
              "%zu runs, %d map thread(s))",
              withWindow ? "window shown" : "model only", median(computing), median(drawing),
              median(mapMs), computing.size(), model.mapThreads());
    }
};

QTEST_MAIN(BenchRedraw)
#include "bench_redraw.moc"
