// The parameter table in the explorer (panel, session), undo and redo, and the settings, under
// QT_QPA_PLATFORM=offscreen. Settings go to a file of the test's own: never the user's.
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"
#include "ui/window/parameter_panel.h"
#include "ui/persist/settings.h"
#include "ui/model/undo.h"

#include "core/parameter_table.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QJsonObject>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

constexpr int computeTimeoutMs = 30000;

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

bool waitIdle(ExplorerModel& m, int timeoutMs = computeTimeoutMs) {
    QElapsedTimer clock;
    clock.start();
    QCoreApplication::processEvents();
    while ((m.busy() || !m.scene() || m.scene()->generation != m.requestedGeneration()) &&
           clock.elapsed() < timeoutMs)
        QTest::qWait(5);
    return !m.busy() && m.scene() && m.scene()->generation == m.requestedGeneration();
}

// Drags a slider as a hand does: pressed, moved through `positions`, released.
void drag(QSlider* slider, std::initializer_list<int> positions) {
    slider->setSliderDown(true);  // emits sliderPressed
    for (int p : positions) slider->setValue(p);
    slider->setSliderDown(false);  // emits sliderReleased
}

QMenu* menu(QMainWindow& w, const QString& title) {
    for (QAction* a : w.menuBar()->actions())
        if (a->menu() && a->text().remove(QLatin1Char('&')) == title) return a->menu();
    return nullptr;
}

// Every row at a value other than its default that core still accepts, and choices other than
// Table 2's: what a session must carry through.
void nonDefaults(Parameters* p, SimulationOptions* o) {
    for (const ParameterRow& row : parameterRows()) {
        const double d = row.defaultValue();
        row.set(*p, *o, d != 0.0 ? d * 1.25 : row.min + 0.1 * (row.max - row.min));
    }
    p->law = SlipLaw::Exponential;
    p->formulation = Formulation::Ideal;
    p->control = Control::PD;
    o->integrator = Integrator::DormandPrince;
}

}  // namespace

class TstTableUndoSettings : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<stickslip::ui::ScenePtr>("stickslip::ui::ScenePtr");
        QVERIFY(dir_.isValid());
    }

    // One slider and spin box per number row (the step: a combo box), one combo box per choice
    // row; ranges, units and tooltips from the table.
    void panelIsBuiltFromTheTable() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        int numberRows = 0;
        for (const ParameterRow& row : parameterRows()) {
            const QString key = qs(row.key);
            if (row.key == "step") {
                QComboBox* step = panel.stepCombo();
                QVERIFY(step);
                QVERIFY(step->count() >= 3);
                for (int i = 0; i < step->count(); ++i) {
                    const double h = step->itemData(i).toDouble();
                    QVERIFY2(h >= row.min * 0.999 && h <= row.max * 1.001,
                             qPrintable(QStringLiteral("step %1 outside the row's range").arg(h)));
                }
                QCOMPARE(step->toolTip(), qs(row.tooltip));
                continue;
            }
            ++numberRows;
            QSlider* slider = panel.slider(key);
            QDoubleSpinBox* spin = panel.spinBox(key);
            QVERIFY2(slider && spin, qPrintable(QStringLiteral("expected a slider and a spin box for ") + key));
            QCOMPARE(spin->minimum(), row.min);
            QCOMPARE(spin->maximum(), row.max);
            QCOMPARE(spin->suffix(), QStringLiteral(" ") + qs(row.unit));
            QCOMPARE(slider->toolTip(), qs(row.tooltip));
            QCOMPARE(spin->toolTip(), qs(row.tooltip));
            QCOMPARE(spin->value(), row.defaultValue());
        }
        for (const ChoiceRow& row : choiceRows()) {
            QComboBox* combo = panel.combo(qs(row.key));
            QVERIFY2(combo, row.key.data());
            QCOMPARE(combo->count(), int(row.choices.size()));
            for (int i = 0; i < combo->count(); ++i) {
                const Choice& c = row.choices[std::size_t(i)];
                QCOMPARE(combo->itemData(i).toInt(), c.value);
                // "Automatic" may say what it resolves to: "Automatic (RK4)".
                QVERIFY2(combo->itemText(i).startsWith(qs(c.title)), qPrintable(combo->itemText(i)));
            }
            QCOMPARE(combo->toolTip(), qs(row.tooltip));
        }
        // No slider beyond the table's rows and the four of the initial state and the cobweb.
        QCOMPARE(panel.findChildren<QSlider*>().size(), numberRows + 4);
    }

    // Greyed out exactly where the row does not act, over every law, control and formulation.
    void panelGreysOutWhatDoesNotApply() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
            for (Control control : {Control::PID, Control::PD})
                for (Formulation f : {Formulation::KarnoppBand, Formulation::Ideal}) {
                    Parameters p = m.parameters();
                    p.law = law;
                    p.control = control;
                    p.formulation = f;
                    QVERIFY(m.setParameters(p));
                    for (const ParameterRow& row : parameterRows()) {
                        if (row.key == "step") continue;
                        QSlider* slider = panel.slider(qs(row.key));
                        QVERIFY2(slider->isEnabled() == row.applies(p),
                                 qPrintable(QStringLiteral("%1 under %2/%3/%4: expected %5")
                                                .arg(qs(row.key), qs(name(law)), qs(name(control)),
                                                     qs(name(f)),
                                                     row.applies(p) ? QStringLiteral("enabled")
                                                                    : QStringLiteral("disabled"))));
                    }
                }
    }

    // Every row goes out and comes back; the structs compare equal field by field.
    void sessionRoundTripThroughTheTable() {
        ExplorerModel a;
        Parameters p = a.parameters();
        SimulationOptions o = a.simulation();
        nonDefaults(&p, &o);
        QVERIFY2(!validate(p, o), "expected the non-default values to be valid");
        QVERIFY(a.setAll(p, o, State(0.1, 0.3, -0.2)));
        const QJsonObject json = a.toJson();
        const QJsonObject pj = json.value(QStringLiteral("parameters")).toObject();
        const QJsonObject sj = json.value(QStringLiteral("simulation")).toObject();
        for (const ParameterRow& row : parameterRows())
            QVERIFY2((row.simulation ? sj : pj).contains(qs(row.key)),
                     qPrintable(QStringLiteral("expected %1 in the session").arg(qs(row.key))));
        for (const ChoiceRow& row : choiceRows())
            QVERIFY2((row.ofSimulation ? sj : pj).contains(qs(row.key)), row.key.data());

        const QString file = dir_.filePath(QStringLiteral("roundtrip.json"));
        QString error;
        QVERIFY2(a.saveSession(file, &error), qPrintable(error));
        ExplorerModel b;
        QVERIFY2(b.loadSession(file, &error), qPrintable(error));
        QVERIFY2(b.parameters() == p, "expected every parameter back from the session");
        QVERIFY2(b.simulation() == o, "expected every simulation option back from the session");
        QVERIFY(b.initialState() == State(0.1, 0.3, -0.2));

        // A key that is no row of the table is refused, naming it.
        QJsonObject bad = json;
        QJsonObject badParameters = pj;
        badParameters.insert(QStringLiteral("mass"), 2.0);
        bad.insert(QStringLiteral("parameters"), badParameters);
        QVERIFY(!b.fromJson(bad, &error));
        QVERIFY2(error.contains(QStringLiteral("mass")), qPrintable(error));
        // A simulation row in the parameters object is refused too.
        badParameters = pj;
        badParameters.insert(QStringLiteral("tEnd"), 5.0);
        bad.insert(QStringLiteral("parameters"), badParameters);
        QVERIFY(!b.fromJson(bad, &error));
        QVERIFY2(b.parameters() == p, "expected a refused session to leave the model unchanged");
    }

    // A drag is one step; undo puts the model and then the scene back; redo repeats it.
    void undoOfASliderDragIsOneStep() {
        ExplorerModel m;
        ParameterPanel panel(&m);
        UndoController undo(&m);
        connect(&panel, &ParameterPanel::editStarted, &undo, &UndoController::beginGesture);
        connect(&panel, &ParameterPanel::editFinished, &undo, &UndoController::endGesture);
        QVERIFY(waitIdle(m));
        const Parameters before = m.parameters();
        QCOMPARE(m.scene()->parameters, before);

        QSlider* ki = panel.slider(QStringLiteral("Ki"));
        const int start = ki->value();
        drag(ki, {start - 50, start - 100, start - 150, start - 200});
        QVERIFY(waitIdle(m));
        const Parameters after = m.parameters();
        QVERIFY(after.Ki < before.Ki - 50.0);
        QCOMPARE(undo.stack()->count(), 1);
        QVERIFY2(undo.stack()->undoText().startsWith(QStringLiteral("K_i = ")),
                 qPrintable(undo.stack()->undoText()));

        undo.stack()->undo();
        QCOMPARE(m.parameters(), before);
        QCOMPARE(panel.spinBox(QStringLiteral("Ki"))->value(), before.Ki);
        QVERIFY(waitIdle(m));
        QVERIFY2(m.scene()->parameters == before, "expected the scene of the parameters before the drag");
        QCOMPARE(undo.stack()->count(), 1);  // redo still possible

        undo.stack()->redo();
        QCOMPARE(m.parameters(), after);
        QVERIFY(waitIdle(m));
        QVERIFY2(m.scene()->parameters == after, "expected the scene of the dragged parameters");

        // Two drags, two steps; a click of the arrow keys without a drag, one more.
        drag(panel.slider(QStringLiteral("Kp")), {100, 120, 140});
        QCOMPARE(undo.stack()->count(), 2);
        panel.slider(QStringLiteral("Kd"))->triggerAction(QAbstractSlider::SliderSingleStepAdd);
        QCOMPARE(undo.stack()->count(), 3);
        // A drag back to where it started leaves no step.
        QSlider* kd = panel.slider(QStringLiteral("Kd"));
        const int at = kd->value();
        drag(kd, {at + 30, at});
        QCOMPARE(undo.stack()->count(), 3);
    }

    // Presets and sessions are steps; undoing a preset brings back the launched trajectories it
    // cleared. Undo itself makes no step.
    void presetAndSessionAreSteps() {
        ExplorerModel m;
        UndoController undo(&m);
        QVERIFY(m.setValue(QStringLiteral("Kp"), 12.0));
        m.launch(State(0.0, 0.5, 0.0));
        const ModelSnapshot beforePreset = m.snapshot();
        QVERIFY(m.applyPreset(QStringLiteral("table4-b2")));
        QVERIFY(m.launchedStarts().empty());
        QCOMPARE(undo.stack()->count(), 2);
        QVERIFY2(undo.stack()->undoText().contains(QStringLiteral("table4-b2")),
                 qPrintable(undo.stack()->undoText()));
        undo.stack()->undo();
        QVERIFY2(m.snapshot() == beforePreset, "expected the state before the preset, launched included");
        QCOMPARE(m.presetName(), beforePreset.preset);
        QCOMPARE(undo.stack()->count(), 2);
        undo.stack()->redo();
        QCOMPARE(m.presetName(), QStringLiteral("table4-b2"));

        const QString file = dir_.filePath(QStringLiteral("undo-session.json"));
        ExplorerModel other;
        QVERIFY(other.setValue(QStringLiteral("Kd"), 3.0));
        QVERIFY(other.saveSession(file, nullptr));
        QVERIFY(m.loadSession(file, nullptr));
        QCOMPARE(undo.stack()->count(), 3);
        QCOMPARE(m.parameters().Kd, 3.0);
        undo.stack()->undo();
        QCOMPARE(m.presetName(), QStringLiteral("table4-b2"));
        QVERIFY(m.parameters() == findPreset("table4-b2")->parameters);
    }

    // The window: Edit ▸ Undo / Redo with Ctrl+Z / Ctrl+Shift+Z, wired to the panel's drags.
    void windowEditMenu() {
        ExplorerModel m;
        MainWindow w(&m);
        QAction* undo = w.action(QStringLiteral("action_undo"));
        QAction* redo = w.action(QStringLiteral("action_redo"));
        QVERIFY(undo && redo);
        QCOMPARE(undo->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Z));
        QCOMPARE(redo->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
        QMenu* edit = menu(w, QStringLiteral("Edit"));
        QVERIFY(edit);
        QVERIFY(edit->actions().contains(undo) && edit->actions().contains(redo));
        QVERIFY(!undo->isEnabled());

        const double ki = m.parameters().Ki;
        QSlider* slider = w.parameterPanel()->slider(QStringLiteral("Ki"));
        drag(slider, {slider->value() + 40, slider->value() + 80});
        QVERIFY(m.parameters().Ki > ki);
        QVERIFY(undo->isEnabled());
        QCOMPARE(w.undoController()->stack()->count(), 1);
        undo->trigger();
        QCOMPARE(m.parameters().Ki, ki);
        redo->trigger();
        QVERIFY(m.parameters().Ki > ki);
    }

    // A settings file that cannot be written is reported by sync(), not taken for written.
    void unwritableSettingsAreReported() {
        QTemporaryDir dir;
        ExplorerSettings good(dir.filePath(QStringLiteral("settings.ini")));
        good.setLastDirectory(dir.path());
        QVERIFY(good.sync());
        ExplorerSettings bad(QStringLiteral("/proc/stickslip-no-such-folder/settings.ini"));
        bad.setLastDirectory(dir.path());
        QVERIFY2(!bad.sync(), "a settings file under /proc was reported as written");
    }

    // In a lecture: the wheel over the panel scrolls it and changes no control it passes (8
    // notches over the step combo set h from 0.001 to 0.02 s); a focused control takes the wheel.
    void wheelOverThePanelChangesNothing() {
        ExplorerModel m;
        MainWindow w(&m);
        w.resize(1280, 720);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const Parameters before = m.parameters();
        const SimulationOptions sim = m.simulation();
        ParameterPanel* panel = w.parameterPanel();
        QList<QWidget*> controls;
        for (QWidget* c : panel->findChildren<QWidget*>())
            if (qobject_cast<QSlider*>(c) || qobject_cast<QDoubleSpinBox*>(c) || qobject_cast<QComboBox*>(c))
                controls << c;
        QVERIFY(controls.size() > 5);
        for (QWidget* c : std::as_const(controls)) {
            if (!c->isVisible() || !c->isEnabled()) continue;
            for (int notch = 0; notch < 8; ++notch) {
                const QPointF at(c->width() / 2.0, c->height() / 2.0);
                QWheelEvent wheel(at, c->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                                  Qt::NoScrollPhase, false);
                QApplication::sendEvent(c, &wheel);
            }
        }
        QVERIFY2(sameParameters(m.parameters(), before), "a wheel over an unfocused control changed a parameter");
        QCOMPARE(m.simulation().step, sim.step);
        QCOMPARE(w.undoController()->stack()->count(), 0);
        // A focused slider takes the wheel.
        QSlider* kp = panel->slider(QStringLiteral("Kp"));
        kp->setFocus();
        QTRY_VERIFY(kp->hasFocus());
        const QPointF at(kp->width() / 2.0, kp->height() / 2.0);
        QWheelEvent wheel(at, kp->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(kp, &wheel);
        QVERIFY2(m.parameters().Kp != before.Kp, "the focused slider ignored the wheel");
    }

    // Ctrl+Z in a focused spin box after typing a value and Enter undoes that change (the spin
    // box's own line edit took the key before).
    void undoFromAFocusedSpinBox() {
        ExplorerModel m;
        MainWindow w(&m);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QApplication::setActiveWindow(&w);
        const double kp = m.parameters().Kp;
        QDoubleSpinBox* spin = w.parameterPanel()->spinBox(QStringLiteral("Kp"));
        QVERIFY(spin);
        spin->setFocus();
        QTRY_VERIFY(spin->hasFocus());
        spin->selectAll();
        QTest::keyClicks(spin, QStringLiteral("12.5"));
        QTest::keyClick(spin, Qt::Key_Return);
        QTRY_COMPARE(m.parameters().Kp, 12.5);
        QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
        QTRY_COMPARE(m.parameters().Kp, kp);
        QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_COMPARE(m.parameters().Kp, 12.5);
    }

    // Geometry, dock layout, last directory and recent sessions survive a restart.
    void settingsWrittenAndReadBack() {
        const QString ini = dir_.filePath(QStringLiteral("settings.ini"));
        const QString session = dir_.filePath(QStringLiteral("recent.json"));
        QSize size(1100, 700);
        {
            ExplorerSettings settings(ini);
            ExplorerModel m;
            MainWindow w(&m);
            w.useSettings(&settings);
            w.resize(size);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QTest::qWait(50);
            size = w.size();  // what the platform made of it
            w.dock(QStringLiteral("time"))->hide();
            QString error;
            QVERIFY2(w.saveSessionTo(session, &error), qPrintable(error));
            QVERIFY(w.close());
        }
        {
            ExplorerSettings settings(ini);
            QCOMPARE(settings.recentSessions(), QStringList{QFileInfo(session).absoluteFilePath()});
            QCOMPARE(settings.lastDirectory(), QFileInfo(session).absolutePath());
            QVERIFY(!settings.geometry().isEmpty());
            QVERIFY(!settings.dockState().isEmpty());

            ExplorerModel m;
            MainWindow w(&m);
            w.useSettings(&settings);
            QCOMPARE(w.size(), size);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QTRY_VERIFY2(w.dock(QStringLiteral("time"))->isHidden(),
                         "expected the dock hidden last time to stay hidden");
            QVERIFY(!w.dock(QStringLiteral("phase-xv"))->isHidden());

            // File ▸ Recent sessions lists it and loads it.
            QMenu* recent = w.recentSessionsMenu();
            QVERIFY(recent);
            emit recent->aboutToShow();
            QAction* first = recent->findChild<QAction*>(QStringLiteral("recent_1"));
            QVERIFY(first);
            QCOMPARE(first->data().toString(), QFileInfo(session).absoluteFilePath());
            QVERIFY(m.setValue(QStringLiteral("Kp"), 33.0));
            first->trigger();
            QTRY_COMPARE(m.parameters().Kp, Parameters{}.Kp);

            // View ▸ Reset layout shows every view again.
            w.action(QStringLiteral("action_resetLayout"))->trigger();
            QVERIFY(!w.dock(QStringLiteral("time"))->isHidden());
            w.close();
        }
        // The list keeps the newest first, each file once, at most maxRecentSessions.
        ExplorerSettings settings(ini);
        for (int i = 0; i < ExplorerSettings::maxRecentSessions + 3; ++i)
            settings.addRecentSession(dir_.filePath(QStringLiteral("s%1.json").arg(i)));
        settings.addRecentSession(dir_.filePath(QStringLiteral("s4.json")));
        const QStringList list = settings.recentSessions();
        QCOMPARE(list.size(), ExplorerSettings::maxRecentSessions);
        QCOMPARE(list.first(), dir_.filePath(QStringLiteral("s4.json")));
        QCOMPARE(list.count(dir_.filePath(QStringLiteral("s4.json"))), 1);
        QVERIFY(!list.contains(dir_.filePath(QStringLiteral("s0.json"))));
    }

    // A window without settings remembers nothing and writes nothing.
    void windowWithoutSettingsWritesNothing() {
        ExplorerModel m;
        MainWindow w(&m);
        QVERIFY(!w.settings());
        emit w.recentSessionsMenu()->aboutToShow();
        QCOMPARE(w.recentSessionsMenu()->actions().size(), 1);
        QVERIFY(!w.recentSessionsMenu()->actions().first()->isEnabled());
    }

private:
    QTemporaryDir dir_;
};

QTEST_MAIN(TstTableUndoSettings)
#include "tst_table_undo_settings.moc"
