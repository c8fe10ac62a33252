// Benchmarks of the explorer's responsiveness (not part of ctest; run bin/bench_redraw under
// QT_QPA_PLATFORM=offscreen or a real display):
//
//  - changeToRedraw: from a parameter change (K_i) to every visible view of the default window
//    redrawn, for the Table 2 PID scene with its 20 s orbit (the iteration map included, since the
//    map view is visible by default). Each iteration alternates K_i so that nothing is reused.
//  - eventLoopLatencyDuringMap: a 5 ms QTimer on the GUI thread while the worker computes a
//    200-point iteration map; reports the largest lateness of a tick.
//
// Besides QBENCHMARK's mean, each prints the median over its runs ("median ..." lines).
#include "ui/explorermodel.h"
#include "ui/mainwindow.h"
#include "ui/view.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>
#include <QtTest>

#include <algorithm>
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

private slots:
    void changeToRedraw() {
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(waitIdle(model));
        QTest::qWait(200);

        std::vector<double> total, compute, redraw;
        int flip = 0;
        auto once = [&] {
            QElapsedTimer clock;
            clock.start();
            model.setValue(QStringLiteral("Ki"), (flip++ % 2) ? 100.0 : 99.0);
            QVERIFY(waitIdle(model));
            const double computed = double(clock.nsecsElapsed()) / 1e6;
            // The views got the scene in sceneChanged (setScene + replot); paint what is visible.
            for (View* v : window.views())
                if (window.isViewShown(v->viewName())) v->repaint();
            const double done = double(clock.nsecsElapsed()) / 1e6;
            total.push_back(done);
            compute.push_back(computed);
            redraw.push_back(done - computed);
        };
        QBENCHMARK { once(); }
        for (int i = 0; i < 15; ++i) once();
        const QList<View*> views = window.views();
        const auto visible = std::count_if(views.begin(), views.end(), [&window](View* v) {
            return window.isViewShown(v->viewName());
        });
        qInfo("median change->redraw %.1f ms (until the model is idle, paint events included: %.1f ms; "
              "forced repaint of the visible views after that: %.1f ms; the worker's own compute: %.1f ms) "
              "over %zu runs; visible views: %lld",
              median(total), median(compute), median(redraw), model.lastComputeMilliseconds(), total.size(),
              qlonglong(visible));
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
            QElapsedTimer clock;
            clock.start();
            model.setValue(QStringLiteral("Ki"), (flip++ % 2) ? 100.0 : 99.0);
            QVERIFY(waitIdle(model));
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

        std::vector<double> lateness, mapMs;
        for (int run = 0; run < 5; ++run) {
            QElapsedTimer clock;
            qint64 last = 0;
            double worst = 0.0;
            QTimer tick;
            tick.setTimerType(Qt::PreciseTimer);
            tick.setInterval(5);
            QObject::connect(&tick, &QTimer::timeout, [&] {
                const qint64 now = clock.nsecsElapsed();
                worst = std::max(worst, double(now - last) / 1e6 - 5.0);
                last = now;
            });
            model.setValue(QStringLiteral("Ki"), 90.0 + run);  // a new map of 200 points
            clock.start();
            tick.start();
            QElapsedTimer total;
            total.start();
            QVERIFY(waitIdle(model, 300000));
            tick.stop();
            QVERIFY(model.scene()->map);
            QCOMPARE(int(model.scene()->map->points.size()), 200);
            lateness.push_back(worst);
            mapMs.push_back(model.lastComputeMilliseconds());
        }
        qInfo("median max lateness of a 5 ms timer during a 200-point map (%s): %.1f ms (scene computed "
              "in %.0f ms, median of %zu runs, %d map thread(s))",
              withWindow ? "window shown" : "model only", median(lateness), median(mapMs), lateness.size(),
              model.mapThreads());
    }
};

QTEST_MAIN(BenchRedraw)
#include "bench_redraw.moc"
