// The classroom: the lessons' presets load and their answers stay hidden until revealed; damaged
// session files of several kinds are refused with the current session kept. Presentation mode in
// the window: text and pens at least 1.6x, the panel reduced to a lesson's controls with large
// hit targets, all back on Esc. Sessions that survive: the autosave appears after a change, is
// offered back after a crash, is gone after a clean close; closing with unsaved changes asks, and
// Cancel keeps the window open; a damaged autosave is ignored with a message. The window's
// questions are answered by the test (MainWindow::setAsker), so no dialog blocks.
#include "tests/ui/classroom_tolerances.h"

#include "ui/model/autosave.h"
#include "ui/model/explorer_model.h"
#include "ui/window/lessons.h"
#include "ui/window/main_window.h"
#include "ui/model/playback_clock.h"
#include "ui/scene/reveal.h"
#include "ui/window/parameter_panel.h"
#include "ui/persist/settings.h"
#include "ui/style/style.h"
#include "ui/views/frame/plot_view.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include "core/presets.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSlider>
#include <QToolBar>
#include <QApplication>
#include <QFile>
#include <QJsonDocument>
#include <QKeyEvent>
#include <QLabel>
#include <QPen>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

#include <memory>

using namespace stickslip;
using namespace stickslip::ui;
using T = stickslip::ui::testing::UiTolerances;

namespace {
// The pixel size of a font on the screen.
int pixels(const QFont& f) { return QFontInfo(f).pixelSize(); }

QwtPlotCurve* curveTitled(QwtPlot* plot, const QString& part) {
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text().contains(part)) return static_cast<QwtPlotCurve*>(item);
    return nullptr;
}

// What a view's text and pens measure: tick labels, axis title, title, legend curve pen.
struct Sizes {
    int tick = 0, axisTitle = 0, title = 0;
    double pen = 0;
};
Sizes sizesOf(View* v) {
    Sizes s;
    auto* pv = qobject_cast<PlotView*>(v);
    if (!pv) return s;
    QwtPlot* plot = pv->plot();
    s.tick = pixels(plot->axisWidget(QwtAxis::XBottom)->font());
    s.axisTitle = pixels(plot->axisTitle(QwtAxis::XBottom).font());
    s.title = pixels(plot->title().font());
    if (QwtPlotCurve* c = curveTitled(plot, QStringLiteral("E<sub>PD"))) s.pen = c->pen().widthF();
    return s;
}

// The window's questions answered by the test; every question asked is kept.
struct Answers {
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    QStringList asked;
    MainWindow::Asker asker() {
        return [this](const QString&, const QString& text, QMessageBox::StandardButtons) {
            asked << text;
            return answer;
        };
    }
};
}  // namespace

class TstClassroom : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void lessonsLoad_data() {
        QTest::addColumn<int>("index");
        for (int i = 0; i < int(lessons().size()); ++i) QTest::newRow(qPrintable(lessons()[std::size_t(i)].title)) << i;
    }
    // Every lesson's preset exists and its values are accepted; the model then holds them.
    void lessonsLoad() {
        QFETCH(int, index);
        const Lesson& lesson = lessons()[std::size_t(index)];
        QVERIFY(!lesson.question.isEmpty() && !lesson.change.isEmpty() && !lesson.reveal.isEmpty());
        ExplorerModel model;
        model.setValue(QStringLiteral("Kp"), 7.0);  // something the lesson must replace
        QString error;
        QVERIFY2(applyLesson(model, lesson, &error), qPrintable(error));
        QCOMPARE(model.presetName(), lesson.preset);
        const Preset* preset = findPreset(lesson.preset.toStdString());
        QVERIFY(preset);
        const bool setsKp = std::any_of(lesson.values.begin(), lesson.values.end(),
                                        [](const auto& kv) { return kv.first == QStringLiteral("Kp"); });
        if (!setsKp) QCOMPARE(model.parameters().Kp, preset->parameters.Kp);
        QCOMPARE(model.parameters().formulation, lesson.formulation.value_or(preset->parameters.formulation));
        QCOMPARE(model.parameters().law, lesson.law.value_or(preset->parameters.law));
        QCOMPARE(model.parameters().control, lesson.control.value_or(preset->parameters.control));
        for (const auto& [key, value] : lesson.values) QCOMPARE(model.value(key), value);
        // The lesson's starting point computes.
        QVERIFY(model.computeNow());
    }
    void sevenLessons() { QCOMPARE(int(lessons().size()), 7); }

    // Predict, then reveal: the answer is not on screen until Reveal (or R), and is hidden again
    // for the next lesson.
    void revealHidesAndShows() {
        ExplorerModel model;
        LessonsDialog dialog(&model);
        auto* answer = dialog.findChild<QLabel*>(QStringLiteral("lessonAnswer"));
        auto* reveal = dialog.findChild<QPushButton*>(QStringLiteral("lessonReveal"));
        QVERIFY(answer && reveal);
        const QString secret = lessons()[0].reveal.left(30).toHtmlEscaped();
        QVERIFY(!dialog.revealed());
        QVERIFY2(!answer->text().contains(secret), "the answer must be hidden before Reveal");
        reveal->click();
        QVERIFY(dialog.revealed());
        QVERIFY2(answer->text().contains(secret), "Reveal must show the answer");
        QKeyEvent r(QEvent::KeyPress, Qt::Key_R, Qt::NoModifier, QStringLiteral("r"));
        QApplication::sendEvent(&dialog, &r);
        QVERIFY2(!dialog.revealed() && !answer->text().contains(secret), "R again hides it");
        dialog.setRevealed(true);
        dialog.selectLesson(3);
        QVERIFY2(!dialog.revealed(), "a new lesson starts with its answer hidden");
        QVERIFY(!answer->text().contains(lessons()[3].reveal.left(30).toHtmlEscaped()));
        QVERIFY(dialog.startLesson());
        QCOMPARE(model.presetName(), lessons()[3].preset);
    }

    // Presentation mode hides the orbit and the map's fixed point until revealed (R), and shows
    // them again when it is left (Esc).
    void presentationModeRevealHidesAndShows() {
        ExplorerModel model;
        QVERIFY(model.applyPreset(QStringLiteral("table4-b2")));
        model.setMapWanted(true);
        QVERIFY(model.computeNow());
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto sceneOf = [&window](const char* name) {
            auto* v = qobject_cast<PlotView*>(window.view(QLatin1String(name)));
            return v ? v->scene() : ScenePtr();
        };
        QVERIFY(sceneOf("phase-xv") && !isConcealed(*sceneOf("phase-xv")));
        QVERIFY(window.revealed());

        window.setPresentationMode(true);
        QVERIFY(window.presentationMode() && window.presentationLayout());
        QVERIFY(!window.revealed());
        for (const char* name : {"phase-xv", "iteration-map"}) {
            const ScenePtr s = sceneOf(name);
            QVERIFY2(s && isConcealed(*s), qPrintable(QStringLiteral("%1 should hide the answer").arg(QLatin1String(name))));
        }
        QVERIFY2(sceneOf("iteration-map")->map && !sceneOf("iteration-map")->map->points.empty(),
                 "the map's points stay: the class predicts from them");
        QAction* reveal = window.action(QStringLiteral("action_reveal"));
        QVERIFY(reveal && reveal->isEnabled());
        QCOMPARE(reveal->shortcut(), QKeySequence(Qt::Key_R));
        reveal->trigger();
        QVERIFY(window.revealed());
        QVERIFY(sceneOf("phase-xv") == model.scene());
        QVERIFY(sceneOf("iteration-map")->map && !sceneOf("iteration-map")->map->fixedPoints.empty());
        reveal->trigger();
        QVERIFY2(isConcealed(*sceneOf("phase-xv")), "R again hides the answer");

        // Space plays and pauses the clock, Left and Right step it.
        QAction* play = window.action(QStringLiteral("action_presentationPlay"));
        QVERIFY(play && play->isEnabled());
        QCOMPARE(play->shortcut(), QKeySequence(Qt::Key_Space));
        const bool wasPlaying = model.playback()->playing();
        play->trigger();
        QVERIFY2(model.playback()->playing() != wasPlaying, "Space should start or stop the playback");
        play->trigger();
        QCOMPARE(model.playback()->playing(), wasPlaying);
        QCOMPARE(window.action(QStringLiteral("action_presentationForward"))->shortcut(), QKeySequence(Qt::Key_Right));
        QCOMPARE(window.action(QStringLiteral("action_presentationBack"))->shortcut(), QKeySequence(Qt::Key_Left));

        QAction* leave = window.action(QStringLiteral("action_leavePresentation"));
        QVERIFY(leave && leave->isEnabled());
        QCOMPARE(leave->shortcut(), QKeySequence(Qt::Key_Escape));
        leave->trigger();
        QVERIFY(!window.presentationMode() && !window.presentationLayout());
        QVERIFY(window.revealed() && !isConcealed(*sceneOf("phase-xv")));
        QVERIFY(!reveal->isEnabled());
        QVERIFY(!play->isEnabled());
    }

    // In the window's presentation mode text and pens are at least 1.6x their normal size at the
    // same window size, the panel shows only a lesson's controls, each at least 44 px high, the
    // lesson's buttons too; Esc brings everything back.
    void presentationModeScalesAndReduces() {
        ExplorerModel model;
        QVERIFY(model.computeNow());
        MainWindow window(&model);
        window.resize(1600, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const Sizes normal = sizesOf(window.view(QStringLiteral("phase-xv")));
        QVERIFY(normal.tick > 0 && normal.pen > 0);
        ParameterPanel* panel = window.parameterPanel();
        QVERIFY(panel->spinBox(QStringLiteral("m"))->isVisibleTo(panel));
        const int panelText = pixels(panel->spinBox(QStringLiteral("Kp"))->font());

        window.setPresentationMode(true);
        const Sizes big = sizesOf(window.view(QStringLiteral("phase-xv")));
        auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
        const std::pair<const char*, double> measured[] = {
            {"tick labels", ratio(big.tick, normal.tick)},
            {"axis title", ratio(big.axisTitle, normal.axisTitle)},
            {"equilibrium pen", ratio(big.pen, normal.pen)}};
        for (const auto& [what, r] : measured)
            QVERIFY2(r >= T::minPresentationScale,
                     qPrintable(QStringLiteral("%1: %2x the normal size, expected >= %3x")
                                    .arg(QLatin1String(what))
                                    .arg(r)
                                    .arg(T::minPresentationScale)));
        // The lesson's controls stay, large; the others are hidden.
        for (const QString& key : {QStringLiteral("Kp"), QStringLiteral("Ki"), QStringLiteral("Kd")}) {
            QDoubleSpinBox* spin = panel->spinBox(key);
            QVERIFY2(spin->isVisibleTo(panel), qPrintable(key + QStringLiteral(" stays in presentation mode")));
            QVERIFY2(spin->minimumHeight() >= T::minHitTarget && panel->slider(key)->minimumHeight() >= T::minHitTarget,
                     qPrintable(key + QStringLiteral(": expected controls at least 44 px high")));
        }
        QVERIFY(panel->lawCombo()->isVisibleTo(panel));
        QVERIFY(panel->lawCombo()->minimumHeight() >= T::minHitTarget);
        QVERIFY2(pixels(panel->spinBox(QStringLiteral("Kp"))->font()) > panelText, "the panel's text is larger");
        for (const QString& key : {QStringLiteral("m"), QStringLiteral("Fs"), QStringLiteral("alpha"), QStringLiteral("x0"),
                                   QStringLiteral("cobweb")})
            QVERIFY2(!panel->spinBox(key)->isVisibleTo(panel), qPrintable(key + QStringLiteral(" is hidden")));
        QVERIFY2(!panel->integratorCombo()->isVisibleTo(panel), "the integrator is hidden");
        auto* bar = window.findChild<QToolBar*>(QStringLiteral("toolbar_presentation"));
        QVERIFY(bar && bar->isVisible());
        int buttons = 0;
        for (QAction* a : bar->actions())
            if (QWidget* w = bar->widgetForAction(a)) {
                ++buttons;
                QVERIFY2(w->width() >= T::minHitTarget && w->height() >= T::minHitTarget,
                         qPrintable(QStringLiteral("%1: %2 x %3 px, expected >= 44").arg(a->text()).arg(w->width()).arg(w->height())));
            }
        QCOMPARE(buttons, 5);  // step back, play, step forward, reveal, leave
        // The painted views take the scale too (their text is sized at paint time).
        QCOMPARE(style::textScale(), style::presentationScale);

        // Esc: back to normal.
        QApplication::setActiveWindow(&window);
        QTest::keyClick(&window, Qt::Key_Escape);
        QVERIFY2(!window.presentationMode(), "Esc leaves presentation mode");
        const Sizes back = sizesOf(window.view(QStringLiteral("phase-xv")));
        QCOMPARE(back.tick, normal.tick);
        QCOMPARE(back.pen, normal.pen);
        QCOMPARE(style::textScale(), 1.0);
        QVERIFY(panel->spinBox(QStringLiteral("m"))->isVisibleTo(panel));
        QVERIFY(panel->integratorCombo()->isVisibleTo(panel));
        QVERIFY(panel->spinBox(QStringLiteral("Kp"))->minimumHeight() < T::minHitTarget);
        QCOMPARE(pixels(panel->spinBox(QStringLiteral("Kp"))->font()), panelText);
        QVERIFY(!bar->isVisible());
    }

    // The autosave appears a few seconds after a change, is offered back after a crash (a new
    // window with the file left behind), and is gone after a clean close.
    void autosaveSurvivesACrash() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave.json"));
        QFile::remove(file);
        ExplorerModel model;
        auto window = std::make_unique<MainWindow>(&model);
        window->useAutosave(file);
        QVERIFY(!window->hasUnsavedChanges());
        QVERIFY(model.setValue(QStringLiteral("Kp"), 7.5));
        QVERIFY(window->hasUnsavedChanges());
        QVERIFY2(!QFileInfo::exists(file), "not written at once: a burst of changes is one write");
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(file), Autosave::delayMs + 3000);
        // Back to the saved values: nothing unsaved, nothing to restore.
        QVERIFY(model.setValue(QStringLiteral("Kp"), ExplorerModel().value(QStringLiteral("Kp"))));
        QVERIFY(!window->hasUnsavedChanges());
        QVERIFY2(!QFileInfo::exists(file), "back at the baseline the autosave goes");
        QVERIFY(model.setValue(QStringLiteral("Kp"), 7.5));
        QVERIFY(window->autosave()->writeNow());
        // The crash: the window goes without closing.
        window.reset();
        QVERIFY(QFileInfo::exists(file));

        ExplorerModel fresh;
        QVERIFY(fresh.value(QStringLiteral("Kp")) != 7.5);
        MainWindow again(&fresh);
        again.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;  // Restore
        again.setAsker(answers.asker());
        QVERIFY(again.offerRestore());
        QCOMPARE(answers.asked.size(), 1);
        QVERIFY2(answers.asked.first().startsWith(QStringLiteral("Restore unsaved work from")), qPrintable(answers.asked.first()));
        QCOMPARE(fresh.value(QStringLiteral("Kp")), 7.5);
        QVERIFY2(again.hasUnsavedChanges(), "restored work is still unsaved");
        // A clean close (Discard the unsaved work): the autosave is gone.
        answers.answer = QMessageBox::Discard;
        again.show();
        QVERIFY(again.close());
        QVERIFY2(!QFileInfo::exists(file), "a clean exit removes the autosave");
    }

    // Discard at the restore question removes the file; Cancel at the close question keeps the
    // window open; Save writes the session and closes.
    void closingAsks() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave2.json"));
        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(file);
        Answers answers;
        window.setAsker(answers.asker());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // Nothing changed: closing asks nothing.
        QVERIFY(model.setValue(QStringLiteral("Ki"), 3.0));
        answers.answer = QMessageBox::Cancel;
        QVERIFY2(!window.close(), "Cancel keeps the window open");
        QVERIFY(window.isVisible());
        QCOMPARE(answers.asked.size(), 1);
        QVERIFY(answers.asked.first().contains(QStringLiteral("Save")));
        const QString saved = dir_.filePath(QStringLiteral("closing.json"));
        window.setSaveFileChooser([saved] { return saved; });
        answers.answer = QMessageBox::Save;
        QVERIFY(window.close());
        QVERIFY(QFileInfo::exists(saved));
        QCOMPARE(window.sessionFile(), saved);
        ExplorerModel check;
        QVERIFY(check.loadSession(saved, nullptr));
        QCOMPARE(check.value(QStringLiteral("Ki")), 3.0);

        // A window with no changes closes without a question.
        ExplorerModel quiet;
        MainWindow plain(&quiet);
        plain.useAutosave(dir_.filePath(QStringLiteral("data/autosave3.json")));
        Answers none;
        plain.setAsker(none.asker());
        plain.show();
        QVERIFY(plain.close());
        QVERIFY(none.asked.isEmpty());

        // Discard at the start: the autosave goes, the model is untouched.
        ExplorerModel other;
        other.setValue(QStringLiteral("Kd"), 4.0);
        QVERIFY(other.saveSession(file, nullptr));
        ExplorerModel start;
        MainWindow w(&start);
        w.useAutosave(file);
        Answers discard;
        discard.answer = QMessageBox::Discard;
        w.setAsker(discard.asker());
        QVERIFY(!w.offerRestore());
        QCOMPARE(discard.asked.size(), 1);
        QVERIFY(!QFileInfo::exists(file));
        QVERIFY(start.value(QStringLiteral("Kd")) != 4.0);
    }

    // Loading a session (File ▸ Load, Recent sessions) over unsaved work, restored or not, asks
    // first: Cancel keeps the work and its autosave; Discard loads; Save writes the work first.
    void loadingOverUnsavedWorkAsks() {
        const QString autosave = dir_.filePath(QStringLiteral("data/autosave-load.json"));
        const QString other = dir_.filePath(QStringLiteral("other-session.json"));
        ExplorerModel seed;
        QVERIFY(seed.setValue(QStringLiteral("Kp"), 12.0));
        QVERIFY(seed.saveSession(other, nullptr));

        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(autosave);
        Answers answers;
        window.setAsker(answers.asker());
        QVERIFY(model.setValue(QStringLiteral("Kp"), 7.5));
        QVERIFY(window.autosave()->writeNow());
        QVERIFY(window.hasUnsavedChanges());

        answers.answer = QMessageBox::Cancel;
        QString error;
        QVERIFY2(!window.loadSessionFrom(other, &error, true), "Cancel loads nothing");
        QCOMPARE(answers.asked.size(), 1);
        QVERIFY2(answers.asked.first().contains(QStringLiteral("before loading other-session.json")),
                 qPrintable(answers.asked.first()));
        QCOMPARE(model.value(QStringLiteral("Kp")), 7.5);
        QVERIFY2(QFileInfo::exists(autosave), "the unsaved work keeps its autosave");

        answers.answer = QMessageBox::Discard;
        QVERIFY(window.loadSessionFrom(other, &error, true));
        QCOMPARE(answers.asked.size(), 2);
        QCOMPARE(model.value(QStringLiteral("Kp")), 12.0);

        // Nothing unsaved: no question.
        QVERIFY(window.loadSessionFrom(other, &error, true));
        QCOMPARE(answers.asked.size(), 2);
        // Not interactive (the command line, the tests): no question either.
        QVERIFY(model.setValue(QStringLiteral("Kp"), 9.0));
        QVERIFY(window.loadSessionFrom(other, &error, false));
        QCOMPARE(answers.asked.size(), 2);
    }

    // A session the model was loaded from before the window existed (--session) is the
    // window's session file: Save on close writes back to it without asking for a name.
    void adoptedSessionSavedInPlace() {
        const QString file = dir_.filePath(QStringLiteral("adopted.json"));
        ExplorerModel seed;
        QVERIFY(seed.setValue(QStringLiteral("Kp"), 12.0));
        QVERIFY(seed.saveSession(file, nullptr));
        ExplorerModel model;
        QVERIFY(model.loadSession(file, nullptr));
        MainWindow window(&model);
        window.useAutosave(dir_.filePath(QStringLiteral("data/autosave-adopted.json")));
        window.adoptSessionFile(file);
        QCOMPARE(window.sessionFile(), file);
        QVERIFY2(!window.hasUnsavedChanges(), "the adopted session is the saved state");
        Answers answers;
        window.setAsker(answers.asker());
        bool chooserAsked = false;
        window.setSaveFileChooser([&chooserAsked] { chooserAsked = true; return QString(); });
        window.show();
        QVERIFY(model.setValue(QStringLiteral("Kp"), 14.0));
        answers.answer = QMessageBox::Save;
        QVERIFY(window.close());
        QVERIFY2(!chooserAsked, "Save asked for a file name although the session came from a file");
        ExplorerModel check;
        QVERIFY(check.loadSession(file, nullptr));
        QCOMPARE(check.value(QStringLiteral("Kp")), 14.0);
    }

    // An autosave older than the session saved last is not offered: that session is newer work.
    void olderAutosaveNotOffered() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave-old.json"));
        const QString session = dir_.filePath(QStringLiteral("newer-session.json"));
        ExplorerModel other;
        QVERIFY(other.saveSession(file, nullptr));
        QVERIFY(other.saveSession(session, nullptr));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.setFileTime(QDateTime::currentDateTime().addSecs(-3600), QFileDevice::FileModificationTime));
        }
        ExplorerSettings settings(dir_.filePath(QStringLiteral("older.ini")));
        settings.addRecentSession(session);
        ExplorerModel model;
        MainWindow window(&model);
        window.useSettings(&settings);
        window.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;
        window.setAsker(answers.asker());
        QVERIFY(!window.offerRestore());
        QVERIFY2(answers.asked.isEmpty(), "no question for an autosave older than the last saved session");
    }

    // A damaged autosave is ignored with a message naming the problem, never a crash.
    void damagedAutosaveIgnored() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave-damaged.json"));
        QDir().mkpath(QFileInfo(file).absolutePath());
        ExplorerModel other;
        const QByteArray good = QJsonDocument(other.toJson()).toJson();
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(good.left(good.size() / 3));  // cut short by the crash
        f.close();
        ExplorerModel model;
        const ModelSnapshot before = model.snapshot();
        MainWindow window(&model);
        window.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;
        window.setAsker(answers.asker());
        QVERIFY(!window.offerRestore());
        QCOMPARE(answers.asked.size(), 2);  // the question, then the message
        QVERIFY2(answers.asked.last().contains(QStringLiteral("truncated")), qPrintable(answers.asked.last()));
        QVERIFY(model.snapshot() == before);
        QVERIFY2(!QFileInfo::exists(file), "the damaged autosave is not offered again");
    }

    // The theme remembered in the settings.
    void themeRemembered() {
        ExplorerSettings settings(dir_.filePath(QStringLiteral("theme.ini")));
        QCOMPARE(settings.theme(), ThemeName::Light);
        settings.setTheme(ThemeName::Projector);
        settings.sync();
        ExplorerSettings again(dir_.filePath(QStringLiteral("theme.ini")));
        QCOMPARE(again.theme(), ThemeName::Projector);
    }

    void damagedSessionKeepsCurrent_data() {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("expected");
        ExplorerModel other;
        other.setValue(QStringLiteral("Kp"), 12.0);
        const QByteArray good = QJsonDocument(other.toJson()).toJson();
        QTest::newRow("empty") << QByteArray() << QStringLiteral("empty");
        QTest::newRow("truncated") << good.left(good.size() / 2) << QStringLiteral("truncated");
        QTest::newRow("binary") << QByteArray("\x89PNG\r\n\x1a\n\0\0", 10) << QStringLiteral("not valid JSON");
        QTest::newRow("foreign") << QByteArray("{\"name\": \"x\", \"version\": \"1.0\"}")
                                 << QStringLiteral("not a stickslip-explorer session");
        QByteArray newer = good;
        newer.replace("\"version\": 1", "\"version\": 2");
        QTest::newRow("newer version") << newer << QStringLiteral("newer");
        QByteArray array = "[1, 2, 3]";
        QTest::newRow("array") << array << QStringLiteral("JSON object");
        QByteArray badKey = good;
        badKey.replace("\"Kp\"", "\"Kq\"");
        QTest::newRow("unknown key") << badKey << QStringLiteral("Kq");
    }
    void damagedSessionKeepsCurrent() {
        QFETCH(QByteArray, content);
        QFETCH(QString, expected);
        const QString file = dir_.filePath(QStringLiteral("damaged.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(content);
        f.close();
        ExplorerModel model;
        QVERIFY(model.applyPreset(QStringLiteral("table4-b1")));
        QVERIFY(model.setValue(QStringLiteral("Kd"), 8.0));
        const ModelSnapshot before = model.snapshot();
        QString error;
        QVERIFY2(!model.loadSession(file, &error), "a damaged session must be refused");
        QVERIFY2(error.contains(expected), qPrintable(QStringLiteral("expected '%1' in: %2").arg(expected, error)));
        QVERIFY2(error.contains(file), qPrintable(QStringLiteral("the message should name the file: ") + error));
        QVERIFY2(model.snapshot() == before, "the current session must be kept");
    }

    // Saved and opened: the same parameters, options, initial state, launched states.
    void sessionRoundTrip() {
        ExplorerModel a;
        QVERIFY(a.applyPreset(QStringLiteral("table5-b1-v0.10")));
        QVERIFY(a.setValue(QStringLiteral("x0"), 0.25));
        a.launch(State(0.0, -0.3, 0.0));
        const QString file = dir_.filePath(QStringLiteral("round.json"));
        QString error;
        QVERIFY2(a.saveSession(file, &error), qPrintable(error));
        ExplorerModel b;
        QVERIFY2(b.loadSession(file, &error), qPrintable(error));
        QVERIFY2(b.snapshot() == a.snapshot(), "expected the same state back from the session");
    }
};

QTEST_MAIN(TstClassroom)
#include "tst_classroom.moc"
