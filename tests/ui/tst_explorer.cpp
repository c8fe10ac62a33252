// The explorer's model, worker, panels and window, under QT_QPA_PLATFORM=offscreen.
#include "ui/window/analysis_panel.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/window/export_dialog.h"
#include "ui/window/main_window.h"
#include "ui/window/parameter_panel.h"
#include "ui/style/style.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/frame/plot_view.h"
#include "ui/render/polyline_raster.h"

#include "core/presets.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <qwt_series_data.h>

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QGuiApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPointer>
#include <QSet>
#include <QStatusBar>
#include <QToolBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cmath>

using namespace stickslip;
using namespace stickslip::ui;

Q_DECLARE_METATYPE(stickslip::State)

namespace {

constexpr int computeTimeoutMs = 30000;

// Waits until the model has delivered the complete result of its newest request.
bool waitIdle(ExplorerModel& m, int timeoutMs = computeTimeoutMs) {
    QElapsedTimer clock;
    clock.start();
    // A change may wait in the merging event: let it go out first.
    QCoreApplication::processEvents();
    while ((m.busy() || !m.scene() || m.scene()->generation != m.requestedGeneration()) &&
           clock.elapsed() < timeoutMs)
        QTest::qWait(5);
    return !m.busy() && m.scene() && m.scene()->generation == m.requestedGeneration();
}

// A fingerprint of every curve a plot view draws (sample count and sums).
double curveSignature(View* view) {
    auto* pv = qobject_cast<PlotView*>(view);
    if (!pv) return std::nan("");
    double sum = 0.0;
    for (QwtPlotItem* item : pv->plot()->itemList(QwtPlotItem::Rtti_PlotCurve)) {
        auto* curve = static_cast<QwtPlotCurve*>(item);
        const size_t n = curve->dataSize();
        sum += double(n);
        for (size_t i = 0; i < n; i += 7) {
            const QPointF p = curve->sample(i);
            sum += p.x() * 1.7 + p.y() * 0.3;
        }
    }
    return sum;
}

bool sameState(const State& a, const State& b) { return (a - b).norm() == 0.0; }

}  // namespace

class TstExplorer : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        qRegisterMetaType<stickslip::ui::ScenePtr>("stickslip::ui::ScenePtr");
        qRegisterMetaType<stickslip::State>("stickslip::State");
    }

    void modelStartsWithTable2() {
        ExplorerModel m;
        QSignalSpy spy(&m, &ExplorerModel::sceneChanged);
        QVERIFY(waitIdle(m));
        QVERIFY(spy.count() >= 1);
        QCOMPARE(m.presetName(), QStringLiteral("table2"));
        const ScenePtr s = m.scene();
        QVERIFY(s->main->size() > 1000);
        QCOMPARE(s->parameters.Ki, 100.0);
        QCOMPARE(s->linear.eigenvalues.size(), std::size_t(3));
        QVERIFY(!m.stopReasonText().isEmpty());
        QVERIFY(!s->map);  // no view asked for it
    }

    void burstOfChangesIsOneRequest() {
        ExplorerModel m;
        QVERIFY(waitIdle(m));
        const unsigned long before = m.requestedGeneration();
        for (int i = 0; i < 20; ++i) QVERIFY(m.setValue(QStringLiteral("Ki"), 50.0 + i));
        QVERIFY(waitIdle(m));
        QCOMPARE(m.requestedGeneration(), before + 1);
        QCOMPARE(m.scene()->parameters.Ki, 69.0);
    }

    void sliderChangesParameterAndCurve() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        View* view = createView(QStringLiteral("phase-xv"));
        QVERIFY(view);
        connect(&m, &ExplorerModel::sceneChanged, view, &View::setScene);
        QVERIFY(waitIdle(m));
        const ScenePtr before = m.scene();
        const double signatureBefore = curveSignature(view);
        QVERIFY(std::isfinite(signatureBefore));

        QSlider* slider = panel.slider(QStringLiteral("Ki"));
        QVERIFY(slider);
        QDoubleSpinBox* spin = panel.spinBox(QStringLiteral("Ki"));
        slider->setValue(slider->value() - 200);  // K_i from 100 to about 40 (0..300 in 1000 steps)
        QCOMPARE(m.parameters().Ki, spin->value());
        QVERIFY(std::abs(m.parameters().Ki - 40.0) < 0.5);

        QSignalSpy spy(&m, &ExplorerModel::sceneChanged);
        QVERIFY(spy.wait(computeTimeoutMs));
        QVERIFY(waitIdle(m));
        const ScenePtr after = m.scene();
        QVERIFY(after->generation > before->generation);
        QCOMPARE(after->parameters.Ki, spin->value());
        QVERIFY(after->main->x != before->main->x);
        QVERIFY(curveSignature(view) != signatureBefore);

        // The keyboard moves the real slider too.
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_PageUp);
        QVERIFY(m.parameters().Ki > 40.0);
        delete view;
    }

    void spinBoxDrivesSliderAndModel() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        QVERIFY(waitIdle(m));
        QDoubleSpinBox* spin = panel.spinBox(QStringLiteral("alpha"));
        QSlider* slider = panel.slider(QStringLiteral("alpha"));
        const int position = slider->value();
        spin->setValue(1e-5);  // logarithmic slider: two decades down from 1e-3
        QCOMPARE(m.parameters().alpha, 1e-5);
        QVERIFY(slider->value() < position);
        // 1e-6..1e-1 is five decades over 1000 steps: 1e-5 is at 200.
        QCOMPARE(slider->value(), 200);
        slider->setValue(800);  // 1e-2
        QVERIFY(std::abs(m.parameters().alpha - 1e-2) < 1e-12);
        QVERIFY(std::abs(spin->value() - 1e-2) < 1e-12);
    }

    void programmaticChangesDoNotEcho() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        QVERIFY(waitIdle(m));
        const unsigned long before = m.requestedGeneration();
        QVERIFY(m.applyPreset(QStringLiteral("table4-b2")));
        QCOMPARE(panel.spinBox(QStringLiteral("b"))->value(), 2.0);
        // A programmatic setter shows in the panel too, without a second request.
        QVERIFY(m.setValue(QStringLiteral("Kd"), 12.5));
        QCOMPARE(panel.spinBox(QStringLiteral("Kd"))->value(), 12.5);
        QCOMPARE(panel.slider(QStringLiteral("Kd"))->value(), 125);
        QVERIFY(m.setValue(QStringLiteral("Kd"), 10.0));
        QVERIFY(waitIdle(m));
        // One request for the preset; the panel's updates were not sent back as changes.
        QCOMPARE(m.requestedGeneration(), before + 1);
        QVERIFY(m.scene()->paperCase);
        QCOMPARE(QString::fromStdString(m.scene()->paperCase->id), QStringLiteral("table4-b2"));
        // Changing a parameter leaves the paper case behind.
        QVERIFY(m.setValue(QStringLiteral("b"), 1.5));
        QVERIFY(waitIdle(m));
        QVERIFY(!m.scene()->paperCase);
        QVERIFY(m.presetModified());
    }

    void rejectedValueKeepsLastGoodScene() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        QVERIFY(waitIdle(m));
        const ScenePtr good = m.scene();
        QSignalSpy rejected(&m, &ExplorerModel::rejected);

        panel.spinBox(QStringLiteral("Fk"))->setValue(6.0);  // above F_s = 4
        QCOMPARE(rejected.count(), 1);
        QCOMPARE(rejected.first().at(0).toString(), QStringLiteral("Fk"));
        QCOMPARE(m.parameters().Fk, 2.0);
        QLabel* error = panel.errorLabel(QStringLiteral("Fk"));
        QVERIFY(error);
        QVERIFY(!error->isHidden());
        QVERIFY(error->text().contains(QStringLiteral("Fk")));
        // The control keeps the user's value; the scene stays the last good one.
        QCOMPARE(panel.spinBox(QStringLiteral("Fk"))->value(), 6.0);
        QTest::qWait(200);
        QCOMPARE(m.scene(), good);
        QCOMPARE(m.scene()->generation, good->generation);

        // Raising F_s makes the combination valid: both values apply, the message goes.
        panel.spinBox(QStringLiteral("Fs"))->setValue(8.0);
        QVERIFY(error->isHidden());
        QCOMPARE(m.parameters().Fk, 6.0);
        QCOMPARE(m.parameters().Fs, 8.0);
        QVERIFY(waitIdle(m));
        QVERIFY(m.scene()->generation > good->generation);

        // Direct setters refuse too.
        QVERIFY(!m.setValue(QStringLiteral("m"), -1.0));
        QVERIFY(!m.setValue(QStringLiteral("tEnd"), 0.0));
        QCOMPARE(m.parameters().m, 1.0);
    }

    void controlsThatDoNotApplyAreDisabled() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        QVERIFY(waitIdle(m));
        auto select = [](QComboBox* combo, int data) {
            combo->setCurrentIndex(combo->findData(data));
        };
        auto itemEnabled = [](QComboBox* combo, Integrator i) {
            auto* model = qobject_cast<QStandardItemModel*>(combo->model());
            return model->item(combo->findData(int(i)))->isEnabled();
        };
        // Table 2: stiction, PID, Karnopp band.
        QVERIFY(panel.spinBox(QStringLiteral("Fk"))->isEnabled());
        QVERIFY(!panel.spinBox(QStringLiteral("v0"))->isEnabled());
        QVERIFY(panel.spinBox(QStringLiteral("alpha"))->isEnabled());

        select(panel.lawCombo(), int(SlipLaw::Coulomb));
        QCOMPARE(m.parameters().law, SlipLaw::Coulomb);
        QVERIFY(!panel.spinBox(QStringLiteral("Fk"))->isEnabled());
        QVERIFY(!panel.slider(QStringLiteral("Fk"))->isEnabled());

        select(panel.lawCombo(), int(SlipLaw::Exponential));
        QVERIFY(panel.spinBox(QStringLiteral("v0"))->isEnabled());
        QVERIFY(!itemEnabled(panel.integratorCombo(), Integrator::Exact));

        select(panel.controlCombo(), int(Control::PD));
        QCOMPARE(m.parameters().control, Control::PD);
        QVERIFY(!panel.spinBox(QStringLiteral("Ki"))->isEnabled());
        QVERIFY(!panel.spinBox(QStringLiteral("y0"))->isEnabled());

        select(panel.formulationCombo(), int(Formulation::Ideal));
        QCOMPARE(m.parameters().formulation, Formulation::Ideal);
        QVERIFY(!panel.spinBox(QStringLiteral("alpha"))->isEnabled());
        QVERIFY(!itemEnabled(panel.integratorCombo(), Integrator::RK4));

        // Choosing RK4, then the ideal formulation falls back to automatic instead of failing.
        select(panel.formulationCombo(), int(Formulation::KarnoppBand));
        select(panel.integratorCombo(), int(Integrator::RK4));
        QCOMPARE(m.simulation().integrator, Integrator::RK4);
        select(panel.formulationCombo(), int(Formulation::Ideal));
        QCOMPARE(m.simulation().integrator, Integrator::Automatic);
        QCOMPARE(m.parameters().formulation, Formulation::Ideal);

        // The step combo sets the step.
        QComboBox* step = panel.stepCombo();
        step->setCurrentIndex(step->findData(5e-4));
        QCOMPARE(m.simulation().step, 5e-4);
        QVERIFY(waitIdle(m));
    }

    void staleWorkIsCancelled() {
        ExplorerModel m;
        QVERIFY(waitIdle(m));
        // A heavy scene, so that a request is still running when the next one arrives.
        QVERIFY(m.setValue(QStringLiteral("step"), 1e-5));  // 2 million RK4 steps
        QVERIFY(m.setValue(QStringLiteral("tEnd"), 20.0));
        QVERIFY(waitIdle(m, 120000));
        const unsigned long startedBefore = m.worker().startedCount();
        const unsigned long deliveredBefore = m.worker().deliveredCount();
        const unsigned long cancelledBefore = m.worker().cancelledCount();
        const unsigned long generationBefore = m.requestedGeneration();

        // Each delivered scene with the newest request at the time it arrived.
        std::vector<std::pair<ScenePtr, unsigned long>> delivered;
        connect(&m, &ExplorerModel::sceneChanged, this, [&delivered, &m](const ScenePtr& s) {
            delivered.emplace_back(s, m.requestedGeneration());
        });
        for (int i = 0; i < 20; ++i) {
            QVERIFY(m.setValue(QStringLiteral("Ki"), 60.0 + i));
            QTest::qWait(1);  // let the merging event go out: 20 separate requests
        }
        const unsigned long requests = m.requestedGeneration() - generationBefore;
        QVERIFY(requests >= 10);
        QVERIFY(waitIdle(m, 120000));

        // Nothing stale reaches the views: every scene delivered is newer than the one before it
        // (a partial delivery may precede its complete scene), none newer than the newest request
        // then, and the last one is the last request.
        QVERIFY(!delivered.empty());
        for (std::size_t i = 0; i < delivered.size(); ++i) {
            QVERIFY(delivered[i].first->generation <= delivered[i].second);
            if (i > 0) QVERIFY(delivered[i].first->generation >= delivered[i - 1].first->generation);
        }
        QCOMPARE(delivered.back().first->generation, m.requestedGeneration());
        QCOMPARE(delivered.back().first->parameters.Ki, 79.0);
        QCOMPARE(m.scene()->parameters.Ki, 79.0);
        // Work in flight was cancelled (it ran longer than ComputeWorker::keepInFlightMs), and
        // fewer scenes were computed than requested.
        QVERIFY(m.worker().cancelledCount() > cancelledBefore);
        QVERIFY(m.worker().startedCount() - startedBefore <= 20);
        // Normally only the newest runs to the end (2 million steps rarely finish between two
        // requests); a starved GUI thread (valgrind runs one thread at a time) may let a few more.
        QVERIFY(m.worker().deliveredCount() - deliveredBefore < requests);
    }

    void mapOnlyWhenWanted() {
        ExplorerModel m;
        QVERIFY(waitIdle(m));
        QVERIFY(!m.scene()->map);
        m.setMapWanted(true);
        QVERIFY(waitIdle(m));
        QVERIFY(m.scene()->map);
        QCOMPARE(int(m.scene()->map->points.size()), 36);
        QVERIFY(!m.scene()->map->fixedPoints.empty());
        // A click reuses the map (same parameters) and adds one trajectory.
        const ScenePtr before = m.scene();  // keeps the map alive for the comparison
        m.launch(State(0.0, 0.1, 0.0));
        QVERIFY(waitIdle(m));
        QCOMPARE(m.scene()->launched.size(), std::size_t(1));
        QCOMPARE(m.scene()->map->fit.a0, before->map->fit.a0);
        QVERIFY(m.scene()->main == before->main);  // the main orbit is reused as well
        // PD has no map: nothing is computed, nothing fails.
        QVERIFY(m.setControl(Control::PD));
        QVERIFY(waitIdle(m));
        QVERIFY(!m.scene()->map);
    }

    // A change that needs a new map that is not there when the trajectories are (here: they do
    // not wait for it) delivers the trajectories first (with the previous map, marked by its parameters),
    // then the complete scene; both of the newest request.
    void trajectoriesBeforeMap() {
        ExplorerModel m;
        m.worker().setMapWait(-1);
        m.setMapWanted(true);
        QVERIFY(waitIdle(m));
        QVERIFY(m.sceneComplete());
        struct Delivery {
            ScenePtr scene;
            bool complete;
        };
        std::vector<Delivery> deliveries;
        connect(&m, &ExplorerModel::sceneChanged, this,
                [&](const ScenePtr& s) { deliveries.push_back({s, m.sceneComplete()}); });
        QVERIFY(m.setValue(QStringLiteral("Ki"), 80.0));
        QVERIFY(waitIdle(m));
        QCOMPARE(deliveries.size(), std::size_t(2));
        const Delivery& first = deliveries[0];
        const Delivery& second = deliveries[1];
        QVERIFY(!first.complete);
        QVERIFY(second.complete);
        QCOMPARE(first.scene->generation, second.scene->generation);
        QCOMPARE(first.scene->parameters.Ki, 80.0);
        QVERIFY(first.scene->main->x == second.scene->main->x);
        QVERIFY(first.scene->map);  // the previous one
        QCOMPARE(first.scene->map->parameters.Ki, 100.0);
        QCOMPARE(second.scene->map->parameters.Ki, 80.0);
        QVERIFY(m.sceneComplete());

        // Only the initial state changes: the map is reused, one complete delivery.
        deliveries.clear();
        QVERIFY(m.setInitialState(State(0.0, 0.3, 0.0)));
        QVERIFY(waitIdle(m));
        QCOMPARE(deliveries.size(), std::size_t(1));
        QVERIFY(deliveries[0].complete);
        QCOMPARE(deliveries[0].scene->map->parameters.Ki, 80.0);
    }

    // A map that takes a fraction of the trajectories' time (8 points) is computed beside them
    // and goes out with them: one delivery, complete, that the views draw once.
    void quickMapComesWithTheOrbits() {
        ExplorerModel m;
        m.setMapPoints(8);
        m.setMapWanted(true);
        // The map done while the trajectories wait for it (ComputeWorker::waitForMapMs): here a
        // wait no loaded machine exceeds, so that the one delivery does not depend on the load.
        m.worker().setMapWait(60000);
        QVERIFY(waitIdle(m));
        std::vector<bool> complete;
        connect(&m, &ExplorerModel::sceneChanged, this, [&] { complete.push_back(m.sceneComplete()); });
        QVERIFY(m.setValue(QStringLiteral("Ki"), 80.0));
        QVERIFY(waitIdle(m));
        QCOMPARE(complete.size(), std::size_t(1));
        QVERIFY2(complete[0], "the one delivery is the complete scene");
        QCOMPARE(m.scene()->map->parameters.Ki, 80.0);
        QCOMPARE(int(m.scene()->map->points.size()), 8);
    }

    // The trajectories and the map of a request start on the worker's side thread as soon as it
    // is submitted. Requests that follow each other quickly each get the map and the orbit of
    // their own parameters, and a worker destroyed with work queued returns (its side thread
    // finishes what it has, cancelled).
    void sideWorkBelongsToItsRequest() {
        ExplorerModel m;
        m.setMapWanted(true);
        QVERIFY(waitIdle(m));
        const ComputeRequest base = m.currentRequest();
        {
            ComputeWorker worker;
            std::vector<ScenePtr> complete;
            connect(&worker, &ComputeWorker::sceneReady, this,
                    [&](const ScenePtr& s, bool done, double) { if (done) complete.push_back(s); });
            for (int i = 0; i < 4; ++i) {
                ComputeRequest r = base;
                r.reuse.reset();
                r.parameters.Ki = 80.0 + 5 * i;
                r.generation = 1000 + i;
                worker.submit(r);
            }
            QElapsedTimer guard;  // only against a hang
            guard.start();
            const auto lastShown = [&] { return !complete.empty() && complete.back()->generation == 1003; };
            while (!lastShown() && guard.elapsed() < computeTimeoutMs)
                QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
            QVERIFY2(lastShown(), "expected the last request's scene");
            for (const ScenePtr& s : complete) {
                const double Ki = 80.0 + 5 * double(s->generation - 1000);
                QCOMPARE(s->parameters.Ki, Ki);
                QVERIFY2(s->map && s->map->parameters.Ki == Ki,
                         "expected the map of the scene's own request");
                QVERIFY2(s->main && s->main->size() > 1, "expected the scene's own orbit");
                QCOMPARE(s->cycleStatus, CycleStatus::Ready);
            }
            // Work queued at destruction: the destructor waits for it, cancelled.
            ComputeRequest slow = base;
            slow.reuse.reset();
            slow.simulation.step = 1e-5;
            slow.parameters.Ki = 99.0;
            slow.generation = 2000;
            worker.submit(slow);
            slow.generation = 2001;
            slow.parameters.Ki = 98.0;
            worker.submit(slow);
        }
    }

    void computeNowIsSynchronous() {
        ExplorerModel m;
        m.setMapWanted(true);
        const ScenePtr s = m.computeNow();
        QVERIFY(s);
        QCOMPARE(m.scene(), s);
        QVERIFY(s->map);
        QVERIFY(!m.busy());
    }

    void sessionRoundTrip() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("session.json"));
        ExplorerModel a;
        QVERIFY(a.applyPreset(QStringLiteral("table5-b1-v0.10")));
        QVERIFY(a.setValue(QStringLiteral("Kp"), 12.5));
        QVERIFY(a.setValue(QStringLiteral("tEnd"), 30.0));
        QVERIFY(a.setIntegrator(Integrator::DormandPrince));
        QVERIFY(a.setInitialState(State(0.01, -0.3, 0.2)));
        QVERIFY(a.setCobwebStart(0.25));
        a.launch(State(0.0, 0.1, 0.0));
        a.launch(State(-0.02, 0.4, -0.1));
        QString error;
        QVERIFY2(a.saveSession(file, &error), qPrintable(error));

        ExplorerModel b;
        QVERIFY(waitIdle(b));
        QSignalSpy stateSpy(&b, &ExplorerModel::stateChanged);
        QVERIFY2(b.loadSession(file, &error), qPrintable(error));
        QCOMPARE(stateSpy.count(), 1);
        QVERIFY(sameParameters(a.parameters(), b.parameters()));
        QVERIFY(sameSimulation(a.simulation(), b.simulation()));
        QVERIFY(sameState(a.initialState(), b.initialState()));
        QCOMPARE(b.launchedStarts().size(), std::size_t(2));
        QVERIFY(sameState(b.launchedStarts()[1], State(-0.02, 0.4, -0.1)));
        QCOMPARE(b.cobwebStart(), 0.25);
        QCOMPARE(b.presetName(), QStringLiteral("table5-b1-v0.10"));
        QVERIFY(b.presetModified());
        QVERIFY(waitIdle(b));
        QCOMPARE(b.scene()->launched.size(), std::size_t(2));
        QCOMPARE(b.scene()->parameters.Kp, 12.5);
    }

    void badSessionRejected_data() {
        QTest::addColumn<QByteArray>("content");
        QTest::newRow("not json") << QByteArray("this is not a session {");
        QTest::newRow("array") << QByteArray("[1, 2, 3]");
        QTest::newRow("wrong format") << QByteArray(R"({"format": "something else", "version": 1})");
        QTest::newRow("wrong version")
            << QByteArray(R"({"format": "stickslip-explorer session", "version": 99, "parameters": {}})");
        QTest::newRow("Fk above Fs") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {"Fs": 4, "Fk": 9}})");
        QTest::newRow("unknown law") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {"law": "magic"}})");
        QTest::newRow("number as text") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {"m": "heavy"}})");
        QTest::newRow("unknown key") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {"mass": 2}})");
        QTest::newRow("bad launched") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {}, "launched": [[1, 2]]})");
        QTest::newRow("bad step") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {}, "simulation": {"step": -1}})");
        QTest::newRow("exact for exponential") << QByteArray(
            R"({"format": "stickslip-explorer session", "version": 1, "parameters": {"law": "exponential"}, "simulation": {"integrator": "exact"}})");
        QTest::newRow("missing file") << QByteArray();
    }

    void badSessionRejected() {
        QFETCH(QByteArray, content);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("bad.json"));
        if (!content.isNull()) {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(content);
        }
        ExplorerModel m;
        QVERIFY(m.setValue(QStringLiteral("Kd"), 12.0));
        m.launch(State(0.0, 0.15, 0.0));
        QVERIFY(waitIdle(m));
        const ScenePtr before = m.scene();
        const Parameters p = m.parameters();

        QString error;
        QVERIFY(!m.loadSession(file, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!error.contains(QLatin1Char('\n')));
        QVERIFY(sameParameters(p, m.parameters()));
        QCOMPARE(m.launchedStarts().size(), std::size_t(1));
        QTest::qWait(50);
        QCOMPARE(m.scene(), before);
    }

    void analysisPanelShowsTheNumbers() {
        ExplorerModel m;
        m.setMapWanted(true);
        AnalysisPanel panel;
        panel.setScene(m.computeNow());
        const QString text = panel.text();
        QVERIFY2(text.contains(QStringLiteral("eigenvalues")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("marginal")));          // K_d K_p = m K_i at Table 2
        QVERIFY(text.contains(QStringLiteral("[\u22120.4, 0.4] m")));  // x_L, x_H = ∓F_s/K_p
        QVERIFY(text.contains(QStringLiteral("[\u22120.04, 0.04]")));  // y_L, y_H = ∓F_s/K_i
        QVERIFY(text.contains(QStringLiteral("end time")));
        QVERIFY(text.contains(QStringLiteral("stable limit cycle")));
        QCOMPARE(formatEigenvalue({-1.5, 2.0}), QStringLiteral("\u22121.5 + 2i"));
    }

    // Scenes coming faster than AnalysisPanel::minRebuildIntervalMs (a drag) are laid out at most
    // once per interval, the newest at its end; one asked for (text()) is laid out at once.
    void analysisPanelFollowsADragAtItsOwnPace() {
        ExplorerModel m;
        auto sceneWith = [&m](double ki) {
            ComputeRequest r = m.currentRequest();
            r.parameters.Ki = ki;
            r.wantOrigin = false;
            return computeScene(r);
        };
        const ScenePtr a = sceneWith(90.0), b = sceneWith(91.0), c = sceneWith(92.0), d = sceneWith(93.0);
        AnalysisPanel panel;
        QElapsedTimer clock;
        clock.start();
        panel.setScene(a);
        QTRY_COMPARE(panel.rebuildCount(), 1);  // the first scene at once (a posted event)
        panel.setScene(b);
        panel.setScene(c);
        QCoreApplication::processEvents();
        if (clock.elapsed() < AnalysisPanel::minRebuildIntervalMs)  // else the interval is over already
            QCOMPARE(panel.rebuildCount(), 1);
        QTRY_COMPARE(panel.rebuildCount(), 2);  // at the end of the interval: c, never b
        QCOMPARE(panel.scene(), c);
        QVERIFY2(panel.html().contains(QStringLiteral("92")), "the panel shows the newest scene (K_i = 92)");
        QCOMPARE(panel.rebuildCount(), 2);
        panel.setScene(d);
        const QString text = panel.text();  // asked for: laid out now
        QCOMPARE(panel.rebuildCount(), 3);
        QVERIFY2(text.contains(QStringLiteral("93")), qPrintable(text));
    }

    // An RK4 step too large for the band is a warning beside the stop line; a step beyond RK4's
    // stability limit is refused where it is typed, naming the largest usable step.
    void stepWarningAndRefusalReachTheWindow() {
        ExplorerModel m;
        QVERIFY(m.setValue(QStringLiteral("alpha"), 1e-5));
        AnalysisPanel panel;
        panel.setScene(m.computeNow());
        QVERIFY(!m.scene()->main->warnings.empty());
        const QString text = panel.text();
        QVERIFY2(text.contains(QStringLiteral("warning:")) &&
                     text.contains(QStringLiteral("too large to resolve the Karnopp band")),
                 qPrintable(text));
        ParameterPanel params(&m);
        QSignalSpy rejected(&m, &ExplorerModel::rejected);
        QVERIFY(m.setValue(QStringLiteral("Kd"), 100.0));
        QVERIFY(m.setValue(QStringLiteral("step"), 2e-2));  // fast mode -K_d/m = -100 /s: limit 2.8e-2 s
        params.spinBox(QStringLiteral("m"))->setValue(0.1);  // the fast mode -K_d/m = -1000 /s
        QCOMPARE(rejected.count(), 1);
        QVERIFY2(rejected.first().at(1).toString().contains(QStringLiteral("largest usable step")),
                 qPrintable(rejected.first().at(1).toString()));
        QCOMPARE(m.parameters().m, 1.0);
    }

    // K_i = 0 under PID: the map view and the analysis panel give the reason instead of waiting
    // for a map that never comes, and asking for the map again asks the worker for nothing.
    void integralGainZeroGivesTheReason() {
        ExplorerModel m;
        m.setMapWanted(true);
        QVERIFY(m.setValue(QStringLiteral("Ki"), 0.0));
        QVERIFY(waitIdle(m));
        const ScenePtr s = m.scene();
        QCOMPARE(s->parameters.control, Control::PID);
        QCOMPARE(s->mapStatus, MapStatus::Unavailable);
        QVERIFY(!s->mapReason.empty());
        // Negative check, no sleep: toggling the wish for a map requests no computation.
        const unsigned long generation = m.requestedGeneration();
        m.setMapWanted(false);
        m.setMapWanted(true);
        QCoreApplication::processEvents();
        QCOMPARE(m.requestedGeneration(), generation);

        AnalysisPanel panel;
        panel.setScene(s);
        const QString text = panel.text();
        QVERIFY2(!text.contains(QStringLiteral("Show the iteration-map view")), qPrintable(text));
        QVERIFY2(text.contains(QString::fromStdString(s->mapReason)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("K_i = 0")), qPrintable(text));  // no sticking band

        MainWindow w(&m);
        View* map = w.view(QStringLiteral("iteration-map"));
        View* plane = w.view(QStringLiteral("sticking-plane"));
        map->setScene(s);
        plane->setScene(s);
        const QString message = qobject_cast<PlotView*>(map)->messageText();
        QVERIFY2(!message.contains(QStringLiteral("computing")), qPrintable(message));
        // At a size where the whole title fits (a small dock shows the view's short title).
        std::unique_ptr<View> large(createView(QStringLiteral("sticking-plane")));
        large->resize(1400, 900);
        large->show();
        QVERIFY(QTest::qWaitForWindowExposed(large.get()));
        large->setScene(s);
        const QString title = qobject_cast<PlotView*>(large.get())->plot()->title().text();
        QVERIFY2(title.contains(QStringLiteral("PID")) && !title.contains(QStringLiteral("PD:")),
                 qPrintable(title));
    }

    // A dark desktop theme: the dock title bars and the analysis panel take the application's
    // palette, so their text stays readable (contrast against their own background).
    void darkPaletteKeepsTitleBarsReadable() {
        const QPalette original = QApplication::palette();
        QPalette dark;
        dark.setColor(QPalette::Window, QColor(0x2B, 0x2B, 0x2B));
        dark.setColor(QPalette::WindowText, QColor(0xE6, 0xE6, 0xE6));
        dark.setColor(QPalette::Base, QColor(0x1E, 0x1E, 0x1E));
        dark.setColor(QPalette::Text, QColor(0xE6, 0xE6, 0xE6));
        dark.setColor(QPalette::Button, QColor(0x35, 0x35, 0x35));
        dark.setColor(QPalette::ButtonText, QColor(0xE6, 0xE6, 0xE6));
        dark.setColor(QPalette::Highlight, QColor(0x2A, 0x82, 0xDA));
        dark.setColor(QPalette::HighlightedText, Qt::white);
        QApplication::setPalette(dark);
        {
            ExplorerModel m;
            MainWindow w(&m);
            w.resize(1280, 720);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto contrast = [](const QColor& a, const QColor& b) { return style::contrast(a, b); };
            const QList<QDockWidget*> docks = w.findChildren<QDockWidget*>();
            QVERIFY(!docks.isEmpty());
            for (QDockWidget* d : docks) {
                QWidget* bar = d->titleBarWidget();
                QVERIFY(bar);
                auto* title = bar->findChild<QLabel*>(QStringLiteral("title"));
                QVERIFY(title);
                const QColor bg = bar->palette().color(QPalette::Window);
                const QColor fg = title->palette().color(QPalette::WindowText);
                QVERIFY2(bg.lightness() < 128,
                         qPrintable(QStringLiteral("%1: title bar %2 is light in a dark theme")
                                        .arg(d->objectName(), bg.name())));
                QVERIFY2(contrast(bg, fg) >= 4.5,
                         qPrintable(QStringLiteral("%1: text %2 on %3, contrast %4, expected at least 4.5")
                                        .arg(d->objectName(), fg.name(), bg.name())
                                        .arg(contrast(bg, fg))));
            }
            // The current view's tint too.
            w.setCurrentView(w.view(QStringLiteral("iteration-map")));
            QWidget* bar = w.dock(QStringLiteral("iteration-map"))->titleBarWidget();
            const QColor bg = bar->palette().color(QPalette::Window);
            const QColor fg = bar->findChild<QLabel*>(QStringLiteral("title"))->palette().color(QPalette::WindowText);
            QVERIFY2(contrast(bg, fg) >= 4.5, qPrintable(QStringLiteral("current: %1 on %2").arg(fg.name(), bg.name())));
            // The analysis panel's text on its background.
            auto* text = w.analysisPanel()->findChild<QWidget*>(QStringLiteral("analysis_text"));
            QVERIFY(text);
            QVERIFY(contrast(text->palette().color(QPalette::Base), text->palette().color(QPalette::Text)) >= 4.5);
            // The toolbar's colour key: its text colour is the palette's.
            auto* key = w.findChild<QLabel*>(QStringLiteral("modeLegend"));
            QVERIFY(key);
            QVERIFY(contrast(key->palette().color(QPalette::Window), key->palette().color(QPalette::WindowText)) >= 4.5);
        }
        QApplication::setPalette(original);
    }

    void windowHasEveryViewInADock() {
        ExplorerModel m;
        MainWindow w(&m);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.views().size(), viewNames().size());
        for (const QString& name : viewNames()) {
            QVERIFY2(w.view(name), qPrintable(name));
            QVERIFY(w.dock(name));
            QCOMPARE(w.dock(name)->widget(), w.view(name));
        }
        QVERIFY(w.width() <= 1920 && w.height() <= 1080);
        QVERIFY(waitIdle(m));
        // The iteration-map view is visible by default, so the scene carries the map.
        QVERIFY(m.mapWanted());
        QVERIFY(m.scene()->map);

        // Show one view alone and back.
        w.maximiseView(QStringLiteral("iteration-map"));
        QCOMPARE(w.maximisedView(), QStringLiteral("iteration-map"));
        QVERIFY(w.dock(QStringLiteral("phase-xv"))->isHidden());
        QVERIFY(!w.dock(QStringLiteral("iteration-map"))->isHidden());
        QVERIFY(!w.dock(QStringLiteral("parameters"))->isHidden());
        w.maximiseView(QString());
        QVERIFY(w.maximisedView().isEmpty());
        QVERIFY(!w.dock(QStringLiteral("phase-xv"))->isHidden());

        // Hiding the map view stops computing the map.
        w.dock(QStringLiteral("iteration-map"))->hide();
        QVERIFY(!m.mapWanted());
    }

    // ~MainWindow must not let the docks' visibilityChanged (sent while they are hidden during
    // destruction) reach members already freed: a shown window, in each layout, deleted while
    // the model lives on (run under valgrind or ASan to see a regression).
    void windowDestroyedWhileShown() {
        ExplorerModel m;
        for (int layout = 0; layout < 3; ++layout) {
            auto* w = new MainWindow(&m);
            w->show();
            QVERIFY(QTest::qWaitForWindowExposed(w));
            if (layout == 1) w->maximiseView(QStringLiteral("iteration-map"));
            if (layout == 2) w->setPresentationLayout(true);
            QVERIFY(waitIdle(m));
            QPointer<QDockWidget> dock = w->dock(QStringLiteral("phase-xv"));
            QPointer<View> view = w->view(QStringLiteral("phase-xv"));
            delete w;
            QVERIFY(!dock);
            QVERIFY(!view);
            // The model is no longer connected to the window: changes compute without it.
            QVERIFY(m.setValue(QStringLiteral("Ki"), 90.0 + layout));
            QVERIFY(waitIdle(m));
        }
    }

    void presentationLayoutShowsPhasePlaneAndMapLarge() {
        ExplorerModel m;
        MainWindow w(&m);
        w.resize(1600, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitIdle(m));
        QAction* toggle = w.action(QStringLiteral("action_presentation"));
        QVERIFY(toggle);
        QVERIFY(toggle->isCheckable());
        QCOMPARE(toggle->shortcut(), QKeySequence(Qt::Key_F5));
        toggle->trigger();
        QVERIFY(w.presentationLayout());
        QVERIFY(toggle->isChecked());
        for (const QString& name : viewNames()) {
            const bool wanted = name == QLatin1String("phase-xv") || name == QLatin1String("iteration-map");
            QCOMPARE(w.dock(name)->isHidden(), !wanted);
        }
        QVERIFY(w.dock(QStringLiteral("analysis"))->isHidden());
        QVERIFY(!w.dock(QStringLiteral("parameters"))->isHidden());
        QVERIFY(m.mapWanted());
        // The two views share most of the width.
        QTRY_VERIFY(w.dock(QStringLiteral("phase-xv"))->width() > w.width() / 3);
        QTRY_VERIFY(w.dock(QStringLiteral("iteration-map"))->width() > w.width() / 3);
        QTRY_VERIFY(w.dock(QStringLiteral("phase-xv"))->height() > w.height() * 2 / 3);
        QVERIFY(w.isViewShown(QStringLiteral("phase-xv")));
        QVERIFY(w.isViewShown(QStringLiteral("iteration-map")));

        // Again: the layout from before.
        toggle->trigger();
        QVERIFY(!w.presentationLayout());
        QVERIFY(!toggle->isChecked());
        QVERIFY(!w.dock(QStringLiteral("analysis"))->isHidden());
        QVERIFY(!w.dock(QStringLiteral("time"))->isHidden());
        QTRY_VERIFY(w.isViewShown(QStringLiteral("time")));

        // Showing a view alone from the presentation layout and back; reset leaves both.
        w.setPresentationLayout(true);
        w.maximiseView(QStringLiteral("phase-xv"));
        QVERIFY(w.dock(QStringLiteral("iteration-map"))->isHidden());
        w.maximiseView(QString());
        QVERIFY(!w.dock(QStringLiteral("iteration-map"))->isHidden());
        QVERIFY(w.dock(QStringLiteral("time"))->isHidden());
        w.restoreDefaultLayout();
        QVERIFY(!w.presentationLayout());
        QVERIFY(!toggle->isChecked());
        QVERIFY(!w.dock(QStringLiteral("time"))->isHidden());
    }

    void defaultLayoutGivesPhasePlaneAndMapMostRoom() {
        ExplorerModel m;
        MainWindow w(&m);
        w.resize(1920, 1080);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitIdle(m));
        QDockWidget* xv = w.dock(QStringLiteral("phase-xv"));
        QDockWidget* map = w.dock(QStringLiteral("iteration-map"));
        QDockWidget* analysis = w.dock(QStringLiteral("analysis"));
        QDockWidget* time = w.dock(QStringLiteral("time"));
        QTRY_VERIFY(xv->width() > analysis->width());
        QVERIFY(map->width() > analysis->width());
        QVERIFY(xv->height() > time->height());
        for (const QString& name : viewNames()) {
            if (name == QLatin1String("phase-xv") || name == QLatin1String("iteration-map")) continue;
            QDockWidget* d = w.dock(name);
            if (!w.isViewShown(name)) continue;  // behind another tab
            QVERIFY2(d->width() * d->height() <= xv->width() * xv->height(), qPrintable(name));
        }
        // The parameter panel is never narrower than its controls.
        QVERIFY(w.dock(QStringLiteral("parameters"))->width() >=
                w.parameterPanel()->minimumSizeHint().width());
    }

    void mainActionsHaveShortcutsAndTooltips() {
        ExplorerModel m;
        MainWindow w(&m);
        const QStringList names{QStringLiteral("action_save"),        QStringLiteral("action_load"),
                                QStringLiteral("action_export"),      QStringLiteral("action_copy"),
                                QStringLiteral("action_quit"),        QStringLiteral("action_resetZoom"),
                                QStringLiteral("action_clearLaunched"), QStringLiteral("action_resetPreset"),
                                QStringLiteral("action_maximise"),    QStringLiteral("action_presentation"),
                                QStringLiteral("action_resetLayout"), QStringLiteral("action_fullScreen"),
                                QStringLiteral("action_help"),        QStringLiteral("action_nextPreset"),
                                QStringLiteral("action_previousPreset")};
        QSet<QString> keys;
        for (const QString& name : names) {
            QAction* a = w.action(name);
            QVERIFY2(a, qPrintable(name));
            QVERIFY2(!a->shortcut().isEmpty(), qPrintable(name));
            const QString key = a->shortcut().toString(QKeySequence::NativeText);
            QVERIFY2(!keys.contains(key), qPrintable(name + QStringLiteral(": ") + key));
            keys.insert(key);
            // The tooltip says what it does and names the key.
            QVERIFY2(a->toolTip().contains(key), qPrintable(a->toolTip()));
            QVERIFY2(a->toolTip().size() > key.size() + 8, qPrintable(a->toolTip()));
            QVERIFY(!a->statusTip().isEmpty());
        }
        QCOMPARE(w.action(QStringLiteral("action_help"))->shortcut(), QKeySequence(Qt::Key_F1));
        // Help ▸ What to try.
        QMenu* help = nullptr;
        for (QAction* a : w.menuBar()->actions())
            if (a->menu() && a->text().remove(QLatin1Char('&')) == QLatin1String("Help")) help = a->menu();
        QVERIFY(help);
        QVERIFY(help->actions().contains(w.action(QStringLiteral("action_help"))));
        QVERIFY(w.action(QStringLiteral("action_help"))->text().contains(QStringLiteral("What to try")));
        // The colour key is in the toolbar, not in the menu bar.
        QVERIFY(!w.menuBar()->cornerWidget(Qt::TopRightCorner));
        auto* legend = w.findChild<QLabel*>(QStringLiteral("modeLegend"));
        QVERIFY(legend);
        QVERIFY(qobject_cast<QToolBar*>(legend->parentWidget()));
    }

    void presetsStepAndStatusBarShowsMessages() {
        ExplorerModel m;
        MainWindow w(&m);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(m.presetName(), QStringLiteral("table2"));
        w.action(QStringLiteral("action_nextPreset"))->trigger();
        QCOMPARE(m.presetName(), QString::fromStdString(presets()[1].name));
        QVERIFY(w.action(QStringLiteral("preset_") + m.presetName())->isChecked());
        w.action(QStringLiteral("action_previousPreset"))->trigger();
        w.action(QStringLiteral("action_previousPreset"))->trigger();
        QCOMPARE(m.presetName(), QString::fromStdString(presets().back().name));
        QVERIFY(w.statusBar()->currentMessage().contains(m.presetName()));
        // A temporary message is not squeezed out by the stop reason: it covers it.
        auto* stop = w.findChild<QLabel*>(QStringLiteral("status_stop"));
        QVERIFY(stop);
        w.statusBar()->showMessage(QStringLiteral("hello"));
        QVERIFY(stop->isHidden());
        w.statusBar()->clearMessage();
        QVERIFY(!stop->isHidden());
        // fig4-pd starts at x(0) = 3 m: the panel shows it, not its slider's end.
        QVERIFY(m.applyPreset(QStringLiteral("fig4-pd")));
        QCOMPARE(w.parameterPanel()->spinBox(QStringLiteral("x0"))->value(), 3.0);
        QVERIFY(waitIdle(m));
    }

    // The trajectories-first delivery redraws the views without the map at once; the map view
    // is redrawn once, when the new map is there.
    void windowDrawsTrajectoriesFirst() {
        ExplorerModel m;
        m.worker().setMapWait(-1);  // the trajectories go first (a quick map usually comes with them)
        MainWindow w(&m);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitIdle(m));
        View* xv = w.view(QStringLiteral("phase-xv"));
        View* map = w.view(QStringLiteral("iteration-map"));
        const double xvBefore = curveSignature(xv), mapBefore = curveSignature(map);
        struct Shown {
            bool complete;
            double xv, map;
        };
        std::vector<Shown> shown;
        connect(&w, &MainWindow::sceneShown, this, [&] {
            shown.push_back({m.sceneComplete(), curveSignature(xv), curveSignature(map)});
        });
        QVERIFY(m.setValue(QStringLiteral("Ki"), 70.0));
        QVERIFY(waitIdle(m));
        QCOMPARE(shown.size(), std::size_t(2));
        QVERIFY(!shown[0].complete);
        QVERIFY(shown[0].xv != xvBefore);   // the new orbit at once
        QCOMPARE(shown[0].map, mapBefore);  // the map view waits
        QVERIFY(shown[1].complete);
        QCOMPARE(shown[1].xv, shown[0].xv);
        QVERIFY(shown[1].map != mapBefore);
        QCOMPARE(w.analysisPanel()->scene(), m.scene());
    }

    void clickInPhasePlaneLaunches() {
        ExplorerModel m;
        MainWindow w(&m);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitIdle(m));
        auto* view = qobject_cast<PlotView*>(w.view(QStringLiteral("phase-xv")));
        QVERIFY(view);
        QSignalSpy launched(&m, &ExplorerModel::launchedCountChanged);
        QWidget* canvas = view->plot()->canvas();
        const QPoint at = canvas->rect().center() + QPoint(canvas->width() / 5, canvas->height() / 6);
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, at);
        QTRY_COMPARE(m.launchedStarts().size(), std::size_t(1));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, at - QPoint(canvas->width() / 3, 0));
        QTRY_COMPARE(m.launchedStarts().size(), std::size_t(2));
        QVERIFY(launched.count() >= 2);
        QVERIFY(waitIdle(m));
        QCOMPARE(m.scene()->launched.size(), std::size_t(2));
        // The clicked x lies right of the centre of the picture, the second one left of the first.
        QVERIFY(m.launchedStarts()[1][1] < m.launchedStarts()[0][1]);

        w.action(QStringLiteral("action_clearLaunched"))->trigger();
        QVERIFY(m.launchedStarts().empty());
        QVERIFY(waitIdle(m));
        QVERIFY(m.scene()->launched.empty());
    }

    void windowExportsAndLoadsSessions() {
        QTemporaryDir dir;
        ExplorerModel m;
        MainWindow w(&m);
        QVERIFY(waitIdle(m));
        QString error;
        const QString png = dir.filePath(QStringLiteral("xv.png"));
        QVERIFY2(w.exportViewTo(QStringLiteral("phase-xv"), png, QSize(640, 400), 96, &error),
                 qPrintable(error));
        QCOMPARE(QImage(png).size(), QSize(640, 400));
        QVERIFY(!w.exportViewTo(QStringLiteral("no-such-view"), png, QSize(640, 400), 96, &error));

        const QString session = dir.filePath(QStringLiteral("s.json"));
        QVERIFY(m.setValue(QStringLiteral("Ki"), 80.0));
        QVERIFY(w.saveSessionTo(session, &error));
        QVERIFY(m.setValue(QStringLiteral("Ki"), 30.0));
        QVERIFY(w.loadSessionFrom(session, &error));
        QCOMPARE(m.parameters().Ki, 80.0);
        QCOMPARE(w.parameterPanel()->spinBox(QStringLiteral("Ki"))->value(), 80.0);
        QVERIFY(!w.loadSessionFrom(dir.filePath(QStringLiteral("missing.json")), &error));
        QCOMPARE(m.parameters().Ki, 80.0);
    }

    void viewMenuAndClipboard() {
        ExplorerModel m;
        MainWindow w(&m);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitIdle(m));
        QVERIFY(m.mapWanted());
        // The View menu's toggle hides the map view; the map is no longer computed.
        QAction* toggle = w.dock(QStringLiteral("iteration-map"))->toggleViewAction();
        toggle->trigger();
        QVERIFY(w.dock(QStringLiteral("iteration-map"))->isHidden());
        QVERIFY(!m.mapWanted());
        toggle->trigger();
        QVERIFY(m.mapWanted());

        w.copyViewToClipboard(QStringLiteral("phase-xv"));
        const QImage copied = QGuiApplication::clipboard()->image();
        QVERIFY(!copied.isNull());
        QVERIFY(copied.width() >= 1200);
    }

    void exportDialogRefusesUnsupportedFiles() {
        ExportDialog dialog(viewNames(), viewNames(), QStringLiteral("time"));
        QCOMPARE(dialog.viewName(), QStringLiteral("time"));
        dialog.setFileName(QStringLiteral("/tmp/figure.gif"));
        dialog.accept();
        QCOMPARE(dialog.result(), int(QDialog::Rejected));
        dialog.setFileName(QStringLiteral("/tmp/figure.svg"));
        dialog.setSizePx(QSize(1024, 768));
        dialog.setDpi(200);
        dialog.accept();
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QCOMPARE(dialog.sizePx(), QSize(1024, 768));
        QCOMPARE(dialog.dpi(), 200);
    }

    // Every label of the export dialog with a mnemonic ("&File") has the field it names as its
    // buddy: Alt+letter goes there and the "&" is never shown as text.
    void exportDialogMnemonicsReachTheirFields() {
        ExportDialog dialog(viewNames(), viewNames(), QStringLiteral("time"));
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QApplication::setActiveWindow(&dialog);
        QStringList mnemonics;
        for (QLabel* label : dialog.findChildren<QLabel*>()) {
            if (!label->text().contains(QLatin1Char('&'))) continue;
            mnemonics << label->text();
            QVERIFY2(label->buddy(), qPrintable(label->text() + QStringLiteral(" has no buddy: its & shows as text")));
        }
        for (const char* text : {"&File", "&Size"})
            QVERIFY2(mnemonics.contains(QLatin1String(text)), text);
        auto* file = dialog.findChild<QLineEdit*>(QStringLiteral("export_file"));
        auto* width = dialog.findChild<QSpinBox*>(QStringLiteral("export_width"));
        QVERIFY(file && width);
        dialog.findChild<QComboBox*>(QStringLiteral("export_view"))->setFocus();
        QTest::keyClick(&dialog, Qt::Key_F, Qt::AltModifier);
        QVERIFY2(file->hasFocus(), "Alt+F should move to the file field");
        QTest::keyClick(&dialog, Qt::Key_S, Qt::AltModifier);
        QVERIFY2(width->hasFocus(), "Alt+S should move to the width");
    }

    void presetComboAppliesPreset() {
        ExplorerModel m;
        MainWindow w(&m);
        QComboBox* combo = w.presetCombo();
        const int i = combo->findData(QStringLiteral("fig4-pd"));
        QVERIFY(i >= 0);
        combo->setCurrentIndex(i);
        emit combo->activated(i);
        QCOMPARE(m.presetName(), QStringLiteral("fig4-pd"));
        QCOMPARE(m.parameters().control, Control::PD);
        QVERIFY(!w.parameterPanel()->spinBox(QStringLiteral("Ki"))->isEnabled());
        QVERIFY(waitIdle(m));
        QCOMPARE(m.scene()->parameters.control, Control::PD);
        QVERIFY(w.windowTitle().contains(QStringLiteral("fig4-pd")));
    }
    // A slider drag: one new K_i per pass of the event loop, driven by a zero-interval timer (no
    // sleeps). Every request goes out while earlier ones are still computed (the GUI thread never
    // waits for the worker), the scenes reach the window in the order of their requests (the
    // drag's intermediate scenes may show: tst_drag), the last one shows the last value in every
    // visible view, and the orbits painted ahead on the thread pool are the ones the views blit.
    void dragFollowsTheNewestScene() {
        const bool defaultAhead = LayerAhead::enabled();
        LayerAhead::setEnabled(true);  // whatever the machine's default, the path under test
        ExplorerModel model;
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(waitIdle(model));
        const unsigned long before = model.requestedGeneration();
        const unsigned long adoptedBefore = LayerAhead::adoptedCount();

        struct Shown {
            unsigned long generation;
        };
        std::vector<Shown> shown;
        connect(&window, &MainWindow::sceneShown, this, [&](const ScenePtr& s) {
            shown.push_back({s->generation});
        });
        constexpr int steps = 30;
        int step = 0;
        QTimer drag;
        drag.setInterval(0);
        connect(&drag, &QTimer::timeout, this, [&] {
            if (step < steps) {
                QVERIFY(model.setValue(QStringLiteral("Ki"), 70.0 + step));
                ++step;
            }
        });
        drag.start();
        QElapsedTimer guard;  // only against a hang; nothing is asserted about time
        guard.start();
        // Until the last step's request has gone out (its merged submit is a posted event) and its
        // scene is the model's.
        while ((step < steps || model.requestedGeneration() - before < (unsigned long)steps || model.busy() ||
                model.scene()->generation != model.requestedGeneration()) &&
               guard.elapsed() < computeTimeoutMs)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        drag.stop();
        QCoreApplication::processEvents();  // the paints of the last scene

        QCOMPARE(step, steps);
        // One request per step: each went out in its own pass, none waited for a scene.
        QCOMPARE(model.requestedGeneration() - before, (unsigned long)steps);
        QVERIFY2(!shown.empty(), "expected the window to show at least the last scene");
        for (std::size_t i = 1; i < shown.size(); ++i)
            QVERIFY2(shown[i].generation >= shown[i - 1].generation,
                     qPrintable(QStringLiteral("scene %1 shown after scene %2")
                                    .arg(shown[i].generation)
                                    .arg(shown[i - 1].generation)));
        QCOMPARE(shown.back().generation, model.requestedGeneration());
        QCOMPARE(model.scene()->parameters.Ki, 70.0 + steps - 1);
        for (View* v : window.views()) {
            if (!window.isViewShown(v->viewName())) continue;
            if (auto* pv = qobject_cast<PlotView*>(v)) {
                QVERIFY2(pv->scene() && pv->scene()->generation == model.requestedGeneration(),
                         qPrintable(v->viewName() + QStringLiteral(" does not show the newest scene")));
            }
        }
        QVERIFY2(LayerAhead::adoptedCount() > adoptedBefore,
                 "expected the views to blit orbit layers painted ahead");

        // Painted ahead or in the paint: the same pixels.
        auto* plane = qobject_cast<PlotView*>(window.view(QStringLiteral("phase-xv")));
        QVERIFY(plane);
        const ScenePtr last = model.scene();
        const unsigned long adopted = LayerAhead::adoptedCount();
        plane->setScene(last);
        const QImage ahead = plane->grab().toImage();
        QVERIFY2(LayerAhead::adoptedCount() > adopted, "expected the grab to blit the layer painted ahead");
        // The picture rendered before the paint (MainWindow::showScene's prepaint): the paint
        // only copies it.
        plane->setScene(last);
        plane->prepaint();
        const int renders = plane->canvasRenders();
        const QImage prepainted = plane->grab().toImage();
        QCOMPARE(plane->canvasRenders(), renders);
        LayerAhead::setEnabled(false);
        plane->setScene(last);
        const QImage inPaint = plane->grab().toImage();
        LayerAhead::setEnabled(defaultAhead);
        QVERIFY(!ahead.isNull());
        QVERIFY2(ahead == inPaint, "expected the same image painted ahead and in the paint");
        QVERIFY2(prepainted == inPaint, "expected the same image rendered before the paint and in it");
    }
};

QTEST_MAIN(TstExplorer)
#include "tst_explorer.moc"
