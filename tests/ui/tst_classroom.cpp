// The classroom: the lessons' presets load and their answers stay hidden until revealed; damaged
// session files of several kinds are refused with the current session kept.
#include "ui/explorermodel.h"
#include "ui/lessons.h"
#include "ui/mainwindow.h"
#include "ui/playback.h"
#include "ui/reveal.h"
#include "ui/views/plotview.h"

#include "core/presets.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QJsonDocument>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

using namespace stickslip;
using namespace stickslip::ui;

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
        QCOMPARE(model.parameters().Kp, preset->parameters.Kp);
        QCOMPARE(model.parameters().law, lesson.law.value_or(preset->parameters.law));
        QCOMPARE(model.parameters().control, lesson.control.value_or(preset->parameters.control));
        for (const auto& [key, value] : lesson.values) QCOMPARE(model.value(key), value);
        // The lesson's starting point computes.
        QVERIFY(model.computeNow());
    }
    void sixLessons() { QCOMPARE(int(lessons().size()), 6); }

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
