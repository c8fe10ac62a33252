// Issue 17 in the window: a failed save the user asked for shows in the status bar and in a
// dialog, the old file untouched; a failed autosave keeps the previous autosave and warns once;
// Restore from an autosave that is a FIFO or a link to /dev/zero is refused with one line at once
// (no freeze, no memory growth); Cancel of an animation export leaves nothing behind. The full
// disk is a 64 KiB tmpfs mounted by the test (skipped with the reason when it cannot be).
#include "../files/small_tmpfs.h"

#include "ui/output/animation.h"
#include "ui/model/autosave.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using namespace stickslip::ui;
using namespace nothing_lost_test;

namespace {

// A refused autosave must be refused at once, never waited for.
constexpr int kRefuseWithinMs = 5000;
// How late a timed autosave may come on a busy machine.
constexpr int kTimerSlackMs = 4000;

struct Answers {
    QMessageBox::StandardButton answer = QMessageBox::Ok;
    QStringList titles, texts;
    MainWindow::Asker asker() {
        return [this](const QString& title, const QString& text, QMessageBox::StandardButtons buttons) {
            titles << title;
            texts << text;
            return buttons.testFlag(QMessageBox::Yes) ? answer : QMessageBox::Ok;
        };
    }
};

QByteArray readAll(const QString& file) {
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList hiddenEntries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).filter(QRegularExpression("^\\."));
}

}  // namespace

class TstWindowNothingLost : public QObject {
    Q_OBJECT

private slots:
    // File ▸ Save session on a full disk: status bar and dialog name the file and ENOSPC.
    void failedSaveShowsStatusAndDialog() {
        SmallTmpfs fs;
        if (!fs.mounted()) QSKIP(qPrintable(fs.whyNot()));
        const QString file = fs.filePath(QStringLiteral("s.json"));
        ExplorerModel model;
        model.setValue(QStringLiteral("Kp"), 12.0);
        MainWindow window(&model);
        Answers answers;
        window.setAsker(answers.asker());
        window.setSaveFileChooser([file] { return file; });
        window.action(QStringLiteral("action_save"))->trigger();
        QVERIFY2(answers.texts.isEmpty(), qPrintable(answers.texts.join(QLatin1Char('|'))));
        const QByteArray saved = readAll(file);
        QVERIFY(saved.contains("\"Kp\": 12"));

        QVERIFY(fs.fill());
        model.setValue(QStringLiteral("Kp"), 15.0);
        window.action(QStringLiteral("action_save"))->trigger();
        QCOMPARE(answers.titles, QStringList{QStringLiteral("Session not saved")});
        QVERIFY2(answers.texts.first().contains(QLatin1String("no space left on device")) &&
                     answers.texts.first().contains(file),
                 qPrintable(answers.texts.first()));
        const QString status = window.statusBar()->currentMessage();
        QVERIFY2(status.contains(QLatin1String("no space left on device")) && status.contains(file), qPrintable(status));
        QCOMPARE(readAll(file), saved);
        QCOMPARE(fs.entries(), QStringList{QStringLiteral("s.json")});
    }

    // Timed autosaves on a full disk: the previous autosave stays, the warning comes once.
    void failedAutosaveKeepsThePreviousAndWarnsOnce() {
        SmallTmpfs fs;
        if (!fs.mounted()) QSKIP(qPrintable(fs.whyNot()));
        const QString file = fs.filePath(QStringLiteral("autosave.json"));
        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(file);
        Answers answers;
        window.setAsker(answers.asker());
        model.setValue(QStringLiteral("Kp"), 7.5);
        QVERIFY(window.autosave()->writeNow());
        const QByteArray previous = readAll(file);
        QVERIFY(previous.contains("\"Kp\": 7.5"));
        QVERIFY(fs.fill());

        QSignalSpy failed(window.autosave(), &Autosave::failed);
        model.setValue(QStringLiteral("Kp"), 8.5);
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, Autosave::delayMs + kTimerSlackMs);
        // The next timed write fails too, silently.
        model.setValue(QStringLiteral("Kp"), 9.5);
        QTest::qWait(Autosave::delayMs + kTimerSlackMs / 4);
        QCOMPARE(failed.count(), 1);
        QCOMPARE(answers.titles, QStringList{QStringLiteral("Autosave failed")});
        QVERIFY2(answers.texts.first().contains(QLatin1String("no space left on device")), qPrintable(answers.texts.first()));
        QVERIFY(window.statusBar()->currentMessage().contains(QLatin1String("Autosave failed")));
        QCOMPARE(readAll(file), previous);
        QCOMPARE(fs.entries(), QStringList{QStringLiteral("autosave.json")});
    }

    // The autosave is a regular file or nothing: a FIFO or device at its name is not written.
    void autosaveRefusesSpecialFiles() {
        QTemporaryDir dir;
        const QString fifo = dir.filePath(QStringLiteral("autosave.json"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        ExplorerModel model;
        Autosave autosave(&model, fifo);
        model.setValue(QStringLiteral("Kp"), 7.5);
        QString error;
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!autosave.writeNow(&error));
        QVERIFY(clock.elapsed() < kRefuseWithinMs);
        QVERIFY2(error.contains(QLatin1String("FIFO")), qPrintable(error));
        struct stat st {};
        QVERIFY(::lstat(QFile::encodeName(fifo).constData(), &st) == 0 && S_ISFIFO(st.st_mode));
    }

    void restoreFromASpecialAutosaveIsRefused_data() {
        QTest::addColumn<QString>("kind");
        QTest::newRow("fifo") << "fifo";
        QTest::newRow("link to /dev/zero") << "zero";
    }

    void restoreFromASpecialAutosaveIsRefused() {
        QFETCH(QString, kind);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("autosave.json"));
        if (kind == QLatin1String("fifo")) QCOMPARE(::mkfifo(QFile::encodeName(file).constData(), 0600), 0);
        else QVERIFY(QFile::link(QStringLiteral("/dev/zero"), file));
        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;  // Restore
        window.setAsker(answers.asker());
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!window.offerRestore());
        QVERIFY2(clock.elapsed() < kRefuseWithinMs, "Restore must not wait on a FIFO or read a device");
        QCOMPARE(answers.texts.size(), 2);  // the question, then the one-line notice
        const QString notice = answers.texts.last();
        QVERIFY2(!notice.contains(QLatin1Char('\n')) && notice.contains(file) &&
                     notice.contains(QLatin1String("regular file")),
                 qPrintable(notice));
    }

    void cancelledAnimationLeavesNothing_data() {
        QTest::addColumn<QString>("target");
        QTest::newRow("gif") << "a.gif";
        QTest::newRow("frames") << "frames";
    }

    void cancelledAnimationLeavesNothing() {
        QFETCH(QString, target);
        QTemporaryDir dir;
        ExplorerModel model;
        model.computeNow();
        MainWindow window(&model);
        AnimationSettings s;
        s.fps = 10;
        s.duration = 3.0;
        s.size = QSize(320, 200);
        QString error;
        bool cancelled = false;
        const bool ok = window.exportAnimationTo(
            QStringLiteral("mechanism+phase-xv"), dir.filePath(target), s, &error,
            [](int done, int) { return done < 3; }, &cancelled);
        QVERIFY(!ok);
        QVERIFY2(cancelled, qPrintable(error));
        const QStringList left = QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
        QVERIFY2(left.isEmpty(), qPrintable(left.join(QStringLiteral(", "))));
        QVERIFY(hiddenEntries(dir.path()).isEmpty());
    }
};

QTEST_MAIN(TstWindowNothingLost)
#include "tst_window_nothing_lost.moc"
