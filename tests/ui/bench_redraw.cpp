// Benchmarks of the explorer's responsiveness (not part of ctest; run bin/bench_redraw under
// xvfb-run -s "-screen 0 1920x1080x24", or offscreen):
//
//  - changeToRedraw: from a parameter change (K_i) until every visible view of the default window
//    has painted the new scene on its canvas and the window is flushed, for the Table 2 PID scene
//    with its 20 s orbit (the iteration map included: the map view is visible by default). Each
//    run alternates K_i so that nothing is reused. Breakdown: compute, hand-over, each canvas, and
//    the timeline (the scene out of the worker, given to the views, the last canvas paint begun).
//  - changeToRedrawWithoutMap: the same with the iteration-map view's dock closed.
//  - dragFramesPerSecond: a slider dragged at 60 Hz for two seconds; scenes painted by every
//    visible view per second.
//  - sceneDeliveryBreakdown: the GUI thread's share per visible view (setScene, repaint) and the
//    analysis panel, beside the compute.
//  - playbackTick: one playback tick with all views visible.
//  - eventLoopLatencyDuringMap: a 5 ms QTimer on the GUI thread while the worker computes a
//    200-point iteration map; reports the largest lateness of a tick while the map is computed,
//    and separately once the scene has arrived (the GUI thread then redraws the views).
//
// Each prints the median over its runs ("median ..." lines).
#include "ui/window/analysis_panel.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/frame/plot_view.h"

#include <qwt_plot.h>

#include <QCursor>
#include <QDockWidget>
#include <QGridLayout>
#include <QElapsedTimer>
#include <QTimer>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <map>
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

// Which scene generation each watched plot last painted on its canvas.
class PaintWatch : public QObject {
public:
    explicit PaintWatch(std::vector<PlotView*> views) : views_(std::move(views)) {
        for (PlotView* v : views_) canvases_.push_back(v->plot()->canvas());
        reset();
    }
    // When (on the run's clock, ns) the last watched canvas paint event of this run arrived, and
    // when the window's paint-and-flush in which every view had painted `generation` ended (the
    // pixels on the screen; 0 before). The window's UpdateRequest is handled here, by the window
    // itself, so that its end can be seen.
    qint64 lastPaintAt() const { return lastPaintNs_; }
    qint64 firstPaintAt() const { return firstPaintNs_; }
    qint64 flushedAt() const { return flushedNs_; }
    // `done` (may be null) is quit once the flush has been seen.
    void startRun(const QElapsedTimer* clock, QWidget* window, unsigned long generation,
                  QEventLoop* done = nullptr) {
        runClock_ = clock;
        done_ = done;
        window_ = window;
        generation_ = generation;
        lastPaintNs_ = firstPaintNs_ = flushedNs_ = 0;
    }
    void reset() {
        painted_.assign(views_.size(), 0);
        frames_ = 0;
        lastFrame_ = 0;
    }
    bool allPainted(unsigned long generation) const {
        return std::all_of(painted_.begin(), painted_.end(), [generation](unsigned long g) { return g >= generation; });
    }
    // Generations that every view painted, counted as they complete.
    int framesAllPainted() const { return frames_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::UpdateRequest && window_ && !inUpdate_ &&
            (watched == window_ || watched == window_->windowHandle())) {
            inUpdate_ = true;
            watched->event(event);  // paints the dirty widgets and flushes the window
            inUpdate_ = false;
            if (runClock_ && !flushedNs_ && allPainted(generation_)) {
                flushedNs_ = runClock_->nsecsElapsed();
                if (done_) done_->quit();
            }
            return true;
        }
        if (event->type() != QEvent::Paint) return false;
        for (std::size_t i = 0; i < canvases_.size(); ++i)
            if (watched == canvases_[i] && views_[i]->scene()) {
                if (runClock_ && views_[i]->scene()->generation > painted_[i]) {
                    lastPaintNs_ = runClock_->nsecsElapsed();
                    if (!firstPaintNs_) firstPaintNs_ = lastPaintNs_;
                }
                painted_[i] = views_[i]->scene()->generation;
                const unsigned long all = *std::min_element(painted_.begin(), painted_.end());
                if (all > lastFrame_) {
                    lastFrame_ = all;
                    ++frames_;
                }
            }
        return false;
    }

private:
    std::vector<PlotView*> views_;
    std::vector<QObject*> canvases_;
    std::vector<unsigned long> painted_;
    int frames_ = 0;
    unsigned long lastFrame_ = 0;
    const QElapsedTimer* runClock_ = nullptr;
    QWidget* window_ = nullptr;
    QEventLoop* done_ = nullptr;
    unsigned long generation_ = 0;
    bool inUpdate_ = false;
    qint64 lastPaintNs_ = 0, firstPaintNs_ = 0, flushedNs_ = 0;
};

// One change of K_i measured on `clock` (started here): returns once every plot `watch` watches
// has painted the new scene and the window's flush to the screen is done. The event loop sleeps
// between events, as the explorer's own does (a loop polling processEvents would take a core from
// the worker, the layers' pool and the X server).
bool changeAndWait(ExplorerModel& model, QWidget& window, PaintWatch& watch, QElapsedTimer& clock,
                   double Ki) {
    watch.reset();
    clock.start();
    model.setValue(QStringLiteral("Ki"), Ki);
    const unsigned long generation = model.requestedGeneration();
    QEventLoop loop;
    watch.startRun(&clock, &window, generation, &loop);
    QTimer::singleShot(10000, &loop, &QEventLoop::quit);
    loop.exec();
    QCoreApplication::processEvents();
    return watch.allPainted(generation) && watch.flushedAt();
}

std::vector<PlotView*> shownPlots(MainWindow& window) {
    std::vector<PlotView*> visible;
    for (View* v : window.views())
        if (window.isViewShown(v->viewName()))
            if (auto* p = qobject_cast<PlotView*>(v)) visible.push_back(p);
    return visible;
}

}  // namespace

class BenchRedraw : public QObject {
    Q_OBJECT

private slots:
    void changeToRedraw() {
        ExplorerModel model;
        QElapsedTimer clock;
        double deliveredAt = 0.0;
        // Connected before the window's own connection: runs first, when the scene arrives.
        connect(&model, &ExplorerModel::sceneChanged, this,
                [&] { deliveredAt = double(clock.nsecsElapsed()) / 1e6; });
        std::atomic<qint64> emittedAt{0};
        connect(&model.worker(), &ComputeWorker::sceneReady, this,
                [&] { emittedAt = clock.nsecsElapsed(); }, Qt::DirectConnection);
        MainWindow window(&model);
        double handedAt = 0.0;
        connect(&window, &MainWindow::sceneShown, this,
                [&] { handedAt = double(clock.nsecsElapsed()) / 1e6; });
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // A slider is dragged with the pointer on the parameter panel, not over a plot (whose
        // coordinate tracker would repaint with every canvas).
        QCursor::setPos(window.mapToGlobal(QPoint(20, window.height() - 20)));
        QVERIFY(waitIdle(model));
        QTest::qWait(200);

        std::vector<PlotView*> visible;
        for (View* v : window.views())
            if (window.isViewShown(v->viewName())) {
                auto* p = qobject_cast<PlotView*>(v);
                QVERIFY2(p, "the default layout shows plots only");
                visible.push_back(p);
            }
        PaintWatch watch(visible);
        qApp->installEventFilter(&watch);

        std::vector<double> total, idle, compute, handOver, handling, emitted, handed, firstPaintSeen, lastPaintSeen;
        std::vector<std::vector<double>> paint(visible.size());
        int flip = 0;
        for (int run = 0; run < 21; ++run) {
            // Nothing of the previous change left to paint: each run measures its own change.
            QTest::qWait(40);
            QVERIFY2(changeAndWait(model, window, watch, clock, (flip++ % 2) ? 100.0 : 99.0),
                     "every visible view painted the new scene and the window's flush was seen");
            // The loop returns when the GUI thread has nothing left of this pass of the event
            // loop: the analysis panel's rebuild (after the views' paint) included.
            idle.push_back(double(clock.nsecsElapsed()) / 1e6);
            total.push_back(double(watch.flushedAt()) / 1e6);
            emitted.push_back(double(emittedAt.load()) / 1e6);
            handed.push_back(handedAt);
            lastPaintSeen.push_back(double(watch.lastPaintAt()) / 1e6);
            firstPaintSeen.push_back(double(watch.firstPaintAt()) / 1e6);
            compute.push_back(model.lastComputeMilliseconds());
            handOver.push_back(deliveredAt - double(emittedAt.load()) / 1e6);
            handling.push_back(handedAt - deliveredAt);
            for (std::size_t i = 0; i < visible.size(); ++i)
                paint[i].push_back(visible[i]->lastCanvasPaintMilliseconds());
        }
        qApp->removeEventFilter(&watch);
        QString paints;
        for (std::size_t i = 0; i < visible.size(); ++i)
            paints += QStringLiteral("%1 %2; ").arg(visible[i]->viewName()).arg(median(paint[i]), 0, 'f', 1);
        std::vector<double> sorted = total;
        std::sort(sorted.begin(), sorted.end());
        qInfo("median change->redraw %.1f ms (runs %.1f-%.1f ms; until the window's paint and flush in which "
              "every visible view painted the new scene has ended) over %zu runs, %zu views visible; breakdown (medians): the worker's "
              "compute %.1f ms, hand-over of the last scene to the GUI thread %.1f ms, handing it to the views "
              "(their setScene and pictures) and the panel %.1f ms, canvas paint per view: %s",
              median(total), sorted.front(), sorted.back(), total.size(), visible.size(), median(compute),
              median(handOver), median(handling), qPrintable(paints));
        qInfo("timeline (medians, from the change): the scene leaves the worker at %.1f ms, the views have "
              "rendered their pictures at %.1f ms, the first canvas paint starts at %.1f ms, the last at %.1f ms, on screen at %.1f ms; the GUI thread idle "
              "again (the analysis panel updated) at %.1f ms",
              median(emitted), median(handed), median(firstPaintSeen), median(lastPaintSeen), median(total),
              median(idle));
    }

    // A slider dragged for two seconds: a new K_i every 16 ms (a 60 Hz pointer), the event loop
    // running between the steps as in the window. Counts the frames of the drag: how many scenes
    // every visible view painted (each a newer generation), per second; and the lag of the last one.
    void dragFramesPerSecond() {
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCursor::setPos(window.mapToGlobal(QPoint(20, window.height() - 20)));
        QVERIFY(waitIdle(model));
        QTest::qWait(200);
        const std::vector<PlotView*> visible = shownPlots(window);
        PaintWatch watch(visible);
        qApp->installEventFilter(&watch);
        std::vector<double> fps;
        for (int run = 0; run < 3; ++run) {
            watch.reset();
            const unsigned long startedBefore = model.worker().startedCount();
            QElapsedTimer clock;
            clock.start();
            int steps = 0;
            // A pointer's 60 Hz steps from a precise timer; the event loop sleeps between events.
            QEventLoop loop;
            QTimer pointer;
            pointer.setTimerType(Qt::PreciseTimer);
            pointer.setInterval(16);
            connect(&pointer, &QTimer::timeout, &loop, [&] {
                if (clock.elapsed() >= 2000) {
                    loop.quit();
                    return;
                }
                model.setValue(QStringLiteral("Ki"), 80.0 + 0.25 * (steps % 80));
                ++steps;
            });
            model.setValue(QStringLiteral("Ki"), 80.0);
            ++steps;
            pointer.start();
            loop.exec();
            const double seconds = double(clock.nsecsElapsed()) / 1e9;
            const int frames = watch.framesAllPainted();
            QVERIFY(waitIdle(model));
            fps.push_back(frames / seconds);
            qInfo("drag run %d: %d steps, %d requests computed, %d frames painted by all %zu views in %.2f s",
                  run, steps, int(model.worker().startedCount() - startedBefore), frames, visible.size(), seconds);
        }
        qApp->removeEventFilter(&watch);
        qInfo("median frames per second while a slider is dragged (60 Hz steps): %.1f", median(fps));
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
            (void)window.analysisPanel()->html();  // lays the document out now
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

    // changeToRedraw with the iteration-map view's dock closed (no map is computed).
    void changeToRedrawWithoutMap() {
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.dock(QStringLiteral("iteration-map"))->hide();
        QVERIFY(!model.mapWanted());
        QCursor::setPos(window.mapToGlobal(QPoint(20, window.height() - 20)));
        QVERIFY(waitIdle(model));
        QTest::qWait(200);
        PaintWatch watch(shownPlots(window));
        qApp->installEventFilter(&watch);
        std::vector<double> total;
        QElapsedTimer clock;
        int flip = 0;
        for (int i = 0; i < 21; ++i) {
            QTest::qWait(40);
            QVERIFY2(changeAndWait(model, window, watch, clock, (flip++ % 2) ? 100.0 : 99.0),
                     "every visible view painted the new scene and the window's flush was seen");
            total.push_back(double(watch.flushedAt()) / 1e6);
        }
        qApp->removeEventFilter(&watch);
        std::sort(total.begin(), total.end());
        qInfo("median change->redraw without the map view %.1f ms (runs %.1f-%.1f ms) over %zu runs",
              median(total), total.front(), total.back(), total.size());
    }

    // One playback tick with every view visible: all views in a grid of a 1920 x 1080 window (four
    // columns), the Table 2 PID scene, the playhead moved by one frame (1/30 s of the orbit) on
    // every view at once, then the event loop until the paints and the flush are done. Prints the
    // median per tick and each view's tick alone.
    void playbackTick() {
        ExplorerModel model;
        model.setMapWanted(true);
        QVERIFY(waitIdle(model));
        const ScenePtr scene = model.scene();
        QWidget window;
        auto* grid = new QGridLayout(&window);
        grid->setContentsMargins(0, 0, 0, 0);
        grid->setSpacing(2);
        std::vector<View*> views;
        for (const QString& name : viewNames()) {
            View* v = createView(name, &window);
            grid->addWidget(v, int(views.size()) / 4, int(views.size()) % 4);
            views.push_back(v);
        }
        window.resize(1920, 1080);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        for (View* v : views) v->setScene(scene);
        QTest::qWait(200);

        const double t0 = scene->main->t.front();
        auto tick = [&](const std::vector<View*>& moved, int k) {
            QElapsedTimer clock;
            clock.start();
            for (View* v : moved) v->setPlayhead(t0 + k / 30.0);
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();  // the paints and the flush to the screen
            return double(clock.nsecsElapsed()) / 1e6;
        };
        std::vector<double> ticks;
        for (int k = 0; k < 120; ++k) ticks.push_back(tick(views, k));
        // Each view's share: its playhead alone moved.
        QString each;
        for (View* v : views) {
            std::vector<double> own;
            for (int k = 0; k < 40; ++k) own.push_back(tick({v}, 120 + k));
            each += QStringLiteral("%1 %2; ").arg(v->viewName()).arg(median(own), 0, 'f', 2);
        }
        qInfo("median playback tick, all %zu views visible at 1920x1080: %.2f ms over %zu ticks "
              "(one view's tick alone: %s)",
              views.size(), median(ticks), ticks.size(), qPrintable(each));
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
