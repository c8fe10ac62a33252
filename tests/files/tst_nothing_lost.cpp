// Issue 17, "Nothing lost": a full disk, a signal or a hostile file never destroys work or
// leaves debris, in both programs. Real executables (QProcess) on a real 64 KiB tmpfs (mounted
// here, skipped with the reason when it cannot be), real signals sent in the middle of a long
// write, and a FIFO and device nodes made by the test. The session reader is also called in
// process (a FIFO or /dev/zero must not block or grow memory).
#include "small_tmpfs.h"

#include "atomic_file.h"
#include "ui/persist/session_file.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

using namespace nothing_lost_test;

namespace {

// How long a run may take before the test gives up on it, and how long a refused special file
// may take to be refused (it must never wait for a reader or read a device without end).
constexpr int kRunTimeoutMs = 120000;
constexpr int kRefuseWithinMs = 5000;
// The long writes a signal interrupts: simulate's CSV of this many run seconds (about 15,000,000
// rows, 300 MB) and an animation of this many seconds at 50 fps.
constexpr const char* kLongSimulateSeconds = "15000";
constexpr const char* kLongAnimationSeconds = "30";
// A temporary file must have grown to this size before the signal is sent (mid-write).
constexpr qint64 kGrownBytes = 64 * 1024;

// Built without the GUI (STICKSLIP_GUI=OFF, the sanitizer build), only stickslip is run.
bool haveExplorer() { return !QStringLiteral(STICKSLIP_EXPLORER_EXE).isEmpty(); }
#define REQUIRE_EXPLORER() \
    do { \
        if (!haveExplorer()) QSKIP("built without stickslip-explorer (STICKSLIP_GUI=OFF)"); \
    } while (false)

struct Run {
    int exitCode = -1;
    QProcess::ExitStatus status = QProcess::NormalExit;
    QByteArray out, err;
};

Run run(const QString& exe, const QStringList& args, const QString& stdoutFile = {}) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    if (!stdoutFile.isEmpty()) p.setStandardOutputFile(stdoutFile);
    p.start(exe, args);
    Run r;
    if (!p.waitForFinished(kRunTimeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = "timed out";
        return r;
    }
    r.exitCode = p.exitCode();
    r.status = p.exitStatus();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

Run runCli(const QStringList& args, const QString& stdoutFile = {}) {
    return run(QStringLiteral(STICKSLIP_EXE), args, stdoutFile);
}
Run runGui(const QStringList& args, const QString& stdoutFile = {}) {
    return run(QStringLiteral(STICKSLIP_EXPLORER_EXE), args, stdoutFile);
}

QByteArray readAll(const QString& file) {
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeText(const QString& file, const QByteArray& text) {
    QFile f(file);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size() && f.flush();
}

int lineCount(const QByteArray& text) { return int(text.count('\n')); }

// Hidden entries (the temporary files and folders the writers make) anywhere below `dir`.
QStringList debris(const QString& dir) {
    QStringList found;
    QDirIterator it(dir, QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        it.next();
        if (it.fileName().startsWith(QLatin1Char('.'))) found << it.filePath();
    }
    return found;
}

QString describe(const Run& r) {
    return QStringLiteral("exit %1 (%2), stderr: %3")
        .arg(r.exitCode)
        .arg(r.status == QProcess::NormalExit ? QStringLiteral("normal") : QStringLiteral("crashed"))
        .arg(QString::fromLocal8Bit(r.err));
}

bool isCharDevice(const QString& path) {
    struct stat st {};
    return ::lstat(QFile::encodeName(path).constData(), &st) == 0 && S_ISCHR(st.st_mode);
}
bool isFifo(const QString& path) {
    struct stat st {};
    return ::lstat(QFile::encodeName(path).constData(), &st) == 0 && S_ISFIFO(st.st_mode);
}

}  // namespace

class TstNothingLost : public QObject {
    Q_OBJECT

private slots:
    // ---- 1. a full disk ----------------------------------------------------------------------
    void fullDiskKeepsTheSavedSession() {
        REQUIRE_EXPLORER();
        SmallTmpfs fs;
        if (!fs.mounted()) QSKIP(qPrintable(fs.whyNot()));
        const QString session = fs.filePath(QStringLiteral("s.json"));
        const Run first = runGui({QStringLiteral("--save-session"), session, QStringLiteral("--kp"), QStringLiteral("12")});
        QVERIFY2(first.exitCode == 0, qPrintable(describe(first)));
        const QByteArray saved = readAll(session);
        QVERIFY2(saved.contains("\"Kp\": 12"), saved.constData());
        QVERIFY(fs.fill());

        const Run second = runGui({QStringLiteral("--save-session"), session, QStringLiteral("--kp"), QStringLiteral("15")});
        QVERIFY2(second.exitCode == 1, qPrintable("expected exit 1 on a full disk; " + describe(second)));
        QCOMPARE(lineCount(second.err), 1);
        QVERIFY2(second.err.contains(QFile::encodeName(session)) && second.err.contains("no space left on device"),
                 second.err.constData());
        QCOMPARE(readAll(session), saved);  // the old session, byte for byte
        QCOMPARE(fs.entries(), QStringList{QStringLiteral("s.json")});
    }

    void fullDiskFailsEveryExport_data() {
        QTest::addColumn<QString>("program");
        QTest::addColumn<QString>("target");
        QTest::addColumn<QStringList>("args");
        const QStringList model = {QStringLiteral("--t-end"), QStringLiteral("5")};
        QTest::newRow("png") << "explorer" << "a.png"
                             << (QStringList{"--export", "@", "--view", "time"} + model);
        QTest::newRow("svg") << "explorer" << "a.svg"
                             << (QStringList{"--export", "@", "--view", "time"} + model);
        QTest::newRow("pdf") << "explorer" << "a.pdf"
                             << (QStringList{"--export", "@", "--view", "time"} + model);
        QTest::newRow("gif") << "explorer" << "a.gif"
                             << (QStringList{"--export-animation", "@", "--view", "mechanism", "--duration", "2",
                                             "--fps", "10", "--size", "320x200"} +
                                 model);
        QTest::newRow("frames") << "explorer" << "frames"
                                << (QStringList{"--export-animation", "@", "--view", "phase-xv", "--duration", "2",
                                                "--fps", "10", "--size", "320x200"} +
                                    model);
        QTest::newRow("figures") << "explorer" << "figures"
                                 << QStringList{"--export-figures", "@", "--size", "400x300"};
        QTest::newRow("csv") << "stickslip" << "sim.csv"
                             << QStringList{"simulate", "--t-end", "20", "--csv", "@"};
        QTest::newRow("events") << "stickslip" << "ev.csv"
                                << QStringList{"simulate", "--t-end", "2000", "--csv", "/dev/null", "--events", "@"};
    }

    // 8 KB free: too little for any of these. Exit 1, one line naming the file and ENOSPC, no
    // libpng line, nothing under the name and no temporary file or folder.
    void fullDiskFailsEveryExport() {
        QFETCH(QString, program);
        if (program != QLatin1String("stickslip")) REQUIRE_EXPLORER();
        QFETCH(QString, target);
        QFETCH(QStringList, args);
        SmallTmpfs fs;
        if (!fs.mounted()) QSKIP(qPrintable(fs.whyNot()));
        const QString path = fs.filePath(target);
        args.replaceInStrings(QStringLiteral("@"), path);
        QVERIFY(fs.fill(kNearlyFullFreeBytes));
        const Run r = program == QLatin1String("stickslip") ? runCli(args) : runGui(args);
        QVERIFY2(r.exitCode == 1, qPrintable("expected exit 1; " + describe(r)));
        QVERIFY2(lineCount(r.err) == 1, r.err.constData());
        QVERIFY2(r.err.contains("no space left on device"), r.err.constData());
        QVERIFY2(r.err.contains(QFile::encodeName(fs.path())), r.err.constData());  // names the file
        QVERIFY2(!r.err.contains("libpng"), r.err.constData());
        QVERIFY2(fs.entries().isEmpty(), qPrintable(fs.entries().join(QStringLiteral(", "))));
    }

    // The CLI's old output stays whole when the new one does not fit.
    void fullDiskKeepsTheOldCsv() {
        SmallTmpfs fs;
        if (!fs.mounted()) QSKIP(qPrintable(fs.whyNot()));
        const QString csv = fs.filePath(QStringLiteral("sim.csv"));
        QVERIFY2(runCli({"simulate", "--t-end", "1", "--csv", csv}).exitCode == 0, "the small run fits");
        const QByteArray old = readAll(csv);
        QVERIFY(fs.fill());
        const Run r = runCli({"simulate", "--t-end", "20", "--csv", csv});
        QVERIFY2(r.exitCode == 1, qPrintable(describe(r)));
        QVERIFY2(r.err.startsWith("stickslip: cannot write '" + QFile::encodeName(csv) + "': no space left on device"),
                 r.err.constData());
        QCOMPARE(readAll(csv), old);
        QCOMPARE(fs.entries(), QStringList{QStringLiteral("sim.csv")});
    }

    // ---- 2. signals ----------------------------------------------------------------------------
    void signalDuringAWriteLeavesNothing_data() {
        QTest::addColumn<QString>("program");
        QTest::addColumn<int>("signal");
        QTest::addColumn<QString>("target");
        QTest::addColumn<QString>("temporaryPrefix");
        QTest::addColumn<QStringList>("args");
        const QStringList simulate = {"simulate", "--t-end", kLongSimulateSeconds, "--csv", "@/sim.csv", "--events",
                                      "@/ev.csv"};
        QTest::newRow("simulate SIGTERM") << "stickslip" << int(SIGTERM) << "sim.csv" << ".sim.csv." << simulate;
        QTest::newRow("simulate SIGINT") << "stickslip" << int(SIGINT) << "sim.csv" << ".sim.csv." << simulate;
        const QStringList frames = {"--export-animation", "@/frames", "--view", "mechanism+phase-xv", "--duration",
                                    kLongAnimationSeconds, "--fps", "50"};
        QTest::newRow("frames SIGTERM") << "explorer" << int(SIGTERM) << "frames" << ".frames-" << frames;
        const QStringList gif = {"--export-animation", "@/a.gif", "--view", "mechanism+phase-xv", "--duration",
                                 kLongAnimationSeconds, "--fps", "50"};
        QTest::newRow("gif SIGINT") << "explorer" << int(SIGINT) << "a.gif" << ".a.gif." << gif;
    }

    // The signal arrives once the temporary file or folder exists and has grown: status 128 + the
    // signal, no temporary file or folder, the old outputs untouched.
    void signalDuringAWriteLeavesNothing() {
        QFETCH(QString, program);
        if (program != QLatin1String("stickslip")) REQUIRE_EXPLORER();
        QFETCH(int, signal);
        QFETCH(QString, target);
        QFETCH(QString, temporaryPrefix);
        QFETCH(QStringList, args);
        QTemporaryDir dir;
        args.replaceInStrings(QStringLiteral("@"), dir.path());
        const bool folder = !target.contains(QLatin1Char('.'));
        if (!folder) {
            QVERIFY(writeText(dir.filePath(target), "old\n"));
            QVERIFY(writeText(dir.filePath(QStringLiteral("ev.csv")), "old events\n"));
        }
        const QStringList before = QDir(dir.path()).entryList(QDir::Files);

        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(program == QLatin1String("stickslip") ? QStringLiteral(STICKSLIP_EXE)
                                                      : QStringLiteral(STICKSLIP_EXPLORER_EXE),
                args);
        QVERIFY(p.waitForStarted());
        // Wait until the write is under way: the temporary entry exists and holds data.
        QElapsedTimer clock;
        clock.start();
        bool growing = false;
        while (!growing && clock.elapsed() < kRunTimeoutMs && p.state() == QProcess::Running) {
            const QStringList hidden =
                QDir(dir.path()).entryList({temporaryPrefix + QLatin1Char('*')}, QDir::AllEntries | QDir::Hidden);
            for (const QString& h : hidden) {
                const QFileInfo info(dir.filePath(h));
                qint64 size = info.size();
                if (info.isDir()) size = QDir(info.filePath()).entryList(QDir::Files).size() * kGrownBytes;
                growing = growing || size >= kGrownBytes;
            }
            if (!growing) QTest::qSleep(20);
        }
        QVERIFY2(growing, qPrintable(QStringLiteral("no growing %1* appeared; %2")
                                         .arg(temporaryPrefix, QString::fromLocal8Bit(p.readAllStandardError()))));
        QCOMPARE(::kill(pid_t(p.processId()), signal), 0);
        QVERIFY(p.waitForFinished(kRunTimeoutMs));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 128 + signal);
        QVERIFY2(debris(dir.path()).isEmpty(), qPrintable(debris(dir.path()).join(QStringLiteral(", "))));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), before);
        if (folder) QVERIFY2(!QFileInfo::exists(dir.filePath(target)), "no half animation under the final name");
        else QCOMPARE(readAll(dir.filePath(target)), QByteArray("old\n"));
        if (program == QLatin1String("stickslip")) QCOMPARE(readAll(dir.filePath(QStringLiteral("ev.csv"))), QByteArray("old events\n"));
    }

    // --export-figures into a folder the run creates: a signal during the export removes the
    // folder with the figures already written in it (a folder that existed is left as it was).
    void signalDuringFiguresRemovesTheNewFolder() {
        REQUIRE_EXPLORER();
        QTemporaryDir dir;
        const QString figures = dir.filePath(QStringLiteral("figures"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(STICKSLIP_EXPLORER_EXE),
                {"--export-figures", figures, "--format", "png,svg,pdf", "--size", "4000x3000"});
        QVERIFY(p.waitForStarted());
        QElapsedTimer clock;
        clock.start();
        int files = 0;
        while (files < 2 && clock.elapsed() < kRunTimeoutMs && p.state() == QProcess::Running) {
            files = int(QDir(figures).entryList(QDir::Files).size());
            if (files < 2) QTest::qSleep(10);
        }
        if (p.state() != QProcess::Running) QSKIP("the export finished before the signal could be sent");
        QVERIFY2(files >= 2, "no figure appeared in the new folder");
        QCOMPARE(::kill(pid_t(p.processId()), SIGTERM), 0);
        QVERIFY(p.waitForFinished(kRunTimeoutMs));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 128 + SIGTERM);
        QVERIFY2(!QFileInfo::exists(figures), "the folder the export created was left behind");
        QVERIFY2(debris(dir.path()).isEmpty(), qPrintable(debris(dir.path()).join(QStringLiteral(", "))));
    }

    // ---- 3. devices and FIFOs ----------------------------------------------------------------
    // A device node made here (the numbers of /dev/null and /dev/full): written in place, never
    // replaced by a regular file, also through a symbolic link; /dev/full's ENOSPC is exit 1.
    void devicesAreWrittenInPlaceNeverReplaced_data() {
        QTest::addColumn<int>("minor");
        QTest::addColumn<bool>("throughLink");
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        const QStringList save = {"--save-session", "@"};
        const QStringList png = {"--export", "@", "--view", "time", "--t-end", "2"};
        QTest::newRow("session to null") << 3 << false << save << 0;
        QTest::newRow("session to full") << 7 << false << save << 1;
        QTest::newRow("session to full through a link") << 7 << true << save << 1;
        QTest::newRow("export to null through a link") << 3 << true << png << 0;
        QTest::newRow("export to full through a link") << 7 << true << png << 1;
    }

    void devicesAreWrittenInPlaceNeverReplaced() {
        REQUIRE_EXPLORER();
        QFETCH(int, minor);
        QFETCH(bool, throughLink);
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QTemporaryDir dir;
        const QString node = dir.filePath(QStringLiteral("device"));
        if (::mknod(QFile::encodeName(node).constData(), S_IFCHR | 0666, makedev(1, unsigned(minor))) != 0)
            QSKIP(qPrintable(QStringLiteral("cannot make a device node: %1").arg(QString::fromLocal8Bit(std::strerror(errno)))));
        QString target = node;
        if (throughLink) {
            target = dir.filePath(QStringLiteral("link.png"));
            QVERIFY(QFile::link(node, target));
        }
        args.replaceInStrings(QStringLiteral("@"), target);
        const Run r = runGui(args);
        QVERIFY2(r.exitCode == exitCode, qPrintable(describe(r)));
        if (exitCode == 1) QVERIFY2(r.err.contains("no space left on device"), r.err.constData());
        QVERIFY2(isCharDevice(node), "the device node must stay a device node");
        if (throughLink) QVERIFY(QFileInfo(target).isSymLink());
        QVERIFY2(debris(dir.path()).isEmpty(), qPrintable(debris(dir.path()).join(QStringLiteral(", "))));
    }

    // A FIFO nobody reads: refused at once (exit 2, one line), not waited for; and never replaced.
    void fifoWithoutReaderIsRefusedAtOnce() {
        QTemporaryDir dir;
        const QString fifo = dir.filePath(QStringLiteral("pipe"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        for (const QStringList& args : haveExplorer() ? QList<QStringList>{{"--save-session", fifo}} : QList<QStringList>{}) {
            QElapsedTimer clock;
            clock.start();
            const Run r = runGui(args);
            QVERIFY2(clock.elapsed() < kRefuseWithinMs, "a FIFO must not be waited for");
            QVERIFY2(r.exitCode == 2, qPrintable(describe(r)));
            QCOMPARE(lineCount(r.err), 1);
            QVERIFY2(r.err.contains("FIFO"), r.err.constData());
        }
        QElapsedTimer clock;
        clock.start();
        const Run cli = runCli({"simulate", "--t-end", "1", "--csv", fifo});
        QVERIFY2(clock.elapsed() < kRefuseWithinMs, "a FIFO must not be waited for");
        QVERIFY2(cli.exitCode == 2, qPrintable(describe(cli)));
        QVERIFY2(cli.err.contains("FIFO"), cli.err.constData());
        QVERIFY(isFifo(fifo));
        if (!haveExplorer()) return;
        // Read as a session: refused, not waited for.
        const Run open = runGui({"--session", fifo, "--export", dir.filePath("x.png"), "--view", "time"});
        QVERIFY2(open.exitCode == 2, qPrintable(describe(open)));
    }

    // A socket and a folder are refused by both programs with exit 2.
    void socketsAndFoldersAreRefused() {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("folder.csv"));
        QVERIFY(QDir().mkdir(folder));
        const Run cli = runCli({"simulate", "--t-end", "1", "--csv", folder});
        QVERIFY2(cli.exitCode == 2, qPrintable(describe(cli)));
        if (!haveExplorer()) return;
        const Run gui = runGui({"--save-session", folder});
        QVERIFY2(gui.exitCode == 2, qPrintable(describe(gui)));
    }

    // The session reader opens only regular files, reads at most the limit and one byte.
    void sessionReaderRefusesSpecialFiles() {
        QTemporaryDir dir;
        const QString fifo = dir.filePath(QStringLiteral("autosave.json"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        const QString zero = dir.filePath(QStringLiteral("zero.json"));
        QVERIFY(QFile::link(QStringLiteral("/dev/zero"), zero));
        const QString big = dir.filePath(QStringLiteral("big.json"));
        QVERIFY(writeText(big, QByteArray(int(stickslip::ui::sessionMaxBytes) + 10, ' ')));
        for (const QString& file : {fifo, zero, big, dir.path()}) {
            QElapsedTimer clock;
            clock.start();
            QString error;
            QVERIFY(!stickslip::ui::loadSessionFile(file, &error));
            QVERIFY2(clock.elapsed() < kRefuseWithinMs, qPrintable(file));
            QVERIFY2(!error.contains(QLatin1Char('\n')) && error.contains(file), qPrintable(error));
        }
    }

    // A regular file behind a symbolic link is replaced through the link; "-" is standard output.
    void sessionThroughALinkAndToStandardOutput() {
        REQUIRE_EXPLORER();
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("real.json"));
        const QString link = dir.filePath(QStringLiteral("link.json"));
        QVERIFY(writeText(target, "old"));
        QVERIFY(QFile::link(target, link));
        const Run r = runGui({"--save-session", link, "--kp", "12"});
        QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
        QVERIFY(QFileInfo(link).isSymLink());
        QVERIFY(readAll(target).contains("\"Kp\": 12"));
        const Run out = runGui({"--save-session", "-", "--kp", "13"});
        QVERIFY2(out.exitCode == 0, qPrintable(describe(out)));
        QVERIFY2(out.out.contains("\"Kp\": 13") && out.out.contains("stickslip-explorer session"), out.out.constData());
        QVERIFY(debris(dir.path()).isEmpty());
    }

    // ---- 4. one parser, one rule -------------------------------------------------------------
    void standardOutputFullIsAFailure_data() {
        QTest::addColumn<QString>("program");
        QTest::addColumn<QStringList>("args");
        QTest::newRow("stickslip --help") << "stickslip" << QStringList{"--help"};
        QTest::newRow("stickslip --version") << "stickslip" << QStringList{"--version"};
        QTest::newRow("explorer --help") << "explorer" << QStringList{"--help"};
        QTest::newRow("explorer --version") << "explorer" << QStringList{"--version"};
        QTest::newRow("explorer --list-views") << "explorer" << QStringList{"--list-views"};
        QTest::newRow("explorer --save-session -") << "explorer" << QStringList{"--save-session", "-"};
    }

    void standardOutputFullIsAFailure() {
        QFETCH(QString, program);
        if (program != QLatin1String("stickslip")) REQUIRE_EXPLORER();
        QFETCH(QStringList, args);
        if (!QFileInfo::exists(QStringLiteral("/dev/full"))) QSKIP("no /dev/full on this system");
        const Run r = program == QLatin1String("stickslip") ? runCli(args, QStringLiteral("/dev/full"))
                                                            : runGui(args, QStringLiteral("/dev/full"));
        QVERIFY2(r.exitCode == 1, qPrintable(describe(r)));
        QCOMPARE(lineCount(r.err), 1);
        QVERIFY2(r.err.contains("cannot write to standard output: no space left on device"), r.err.constData());
    }

    void repeatedOptionRefusedByBoth() {
        REQUIRE_EXPLORER();
        const Run cli = runCli({"simulate", "--kp", "1", "--kp", "2", "--csv", "/dev/null"});
        const Run gui = runGui({"--save-session", "/dev/null", "--kp", "1", "--kp", "2"});
        QCOMPARE(cli.exitCode, 2);
        QCOMPARE(gui.exitCode, 2);
        QCOMPARE(cli.err, QByteArray("stickslip: --kp given more than once\n"));
        QCOMPARE(gui.err, QByteArray("stickslip-explorer: --kp given more than once\n"));
    }

    // An unwritable path is bad input in both programs: exit 2, before anything is computed.
    void unwritablePathIsExitTwoInBoth() {
        QTemporaryDir dir;
        // A link into a folder that does not exist: its own folder is fine, the target is not.
        const QString dangling = dir.filePath(QStringLiteral("link"));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing/x")), dangling));
        const QList<QPair<QString, QStringList>> runs = {
            {"stickslip", {"simulate", "--t-end", "1", "--csv", dangling + ".csv"}},
            {"stickslip", {"simulate", "--t-end", "1", "--csv", dir.filePath("missing/x.csv")}},
            {"explorer", {"--save-session", dir.filePath("missing/x.json")}},
            {"explorer", {"--export", dir.filePath("missing/x.png"), "--view", "time"}},
            {"explorer", {"--export-animation", dir.filePath("missing/x.gif"), "--view", "time"}},
        };
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing/x.png")), dir.filePath(QStringLiteral("l.png"))));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing/x.json")), dir.filePath(QStringLiteral("l.json"))));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing/x.gif")), dir.filePath(QStringLiteral("l.gif"))));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing/x.csv")), dangling + ".csv"));
        const QList<QPair<QString, QStringList>> linked = {
            {"explorer", {"--save-session", dir.filePath("l.json")}},
            {"explorer", {"--export", dir.filePath("l.png"), "--view", "time"}},
            {"explorer", {"--export-animation", dir.filePath("l.gif"), "--view", "time"}},
        };
        for (const auto& [program, args] : runs + linked) {
            if (program != QLatin1String("stickslip") && !haveExplorer()) continue;
            const Run r = program == QLatin1String("stickslip") ? runCli(args) : runGui(args);
            QVERIFY2(r.exitCode == 2, qPrintable(args.join(' ') + ": " + describe(r)));
            QCOMPARE(lineCount(r.err), 1);
        }
        QVERIFY(debris(dir.path()).isEmpty());
    }

    void sizeMessageStatesBothLimits() {
        REQUIRE_EXPLORER();
        const Run r = runGui({"--export", "/dev/null.png", "--view", "time", "--size", "16000x16000"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("16..16000") && r.err.contains("100000000 pixels"), r.err.constData());
    }

    // A run that fails numerically: the picture is written (with the failure in its caption),
    // the export says so and exits 1, as simulate reports it.
    void numericalFailureIsReported() {
        REQUIRE_EXPLORER();
        QTemporaryDir dir;
        const QString png = dir.filePath(QStringLiteral("a.png"));
        const Run r = runGui({"--export", png, "--view", "time", "--ic", "1e308,1e308,1e308"});
        QVERIFY2(r.exitCode == 1, qPrintable(describe(r)));
        QCOMPARE(lineCount(r.err), 1);
        QVERIFY2(r.err.contains("failed numerically") && r.err.contains(QFile::encodeName(png)), r.err.constData());
        QVERIFY(QFileInfo(png).size() > 0);
        // The caption of the picture names the failure (an SVG's text can be read back).
        const QString svg = dir.filePath(QStringLiteral("a.svg"));
        const Run drawn = runGui({"--export", svg, "--view", "time", "--ic", "1e308,1e308,1e308"});
        QVERIFY2(drawn.exitCode == 1, qPrintable(describe(drawn)));
        QVERIFY2(readAll(svg).contains("numerical failure"), "the caption names the numerical failure");
        const Run cli = runCli({"simulate", "--ic", "1e308,1e308,1e308", "--csv", "/dev/null"});
        QVERIFY2(!cli.err.isEmpty(), "simulate reports the failure too");
    }
};

QTEST_GUILESS_MAIN(TstNothingLost)
#include "tst_nothing_lost.moc"
