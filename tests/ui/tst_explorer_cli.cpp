// The stickslip-explorer executable through QProcess: headless export, the lists, bad input, and
// the message without a display. The executable's path is the first argument (ctest passes
// $<TARGET_FILE:stickslip-explorer>).
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include "core/presets.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <string>
#include <thread>

#if defined(__linux__)
#include <cstddef>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>
#endif

namespace {

QString explorerPath;

struct Run {
    int exitCode = -1;
    QProcess::ExitStatus status = QProcess::CrashExit;
    QByteArray out, err;
};

Run run(const QStringList& args, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(explorerPath, args);
    Run r;
    if (!p.waitForStarted(10000)) return r;
    p.closeWriteChannel();
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.exitCode = p.exitCode();
    r.status = p.exitStatus();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

// A display number no X server of this machine uses (no socket, no lock file).
int unusedDisplayNumber() {
    for (int n = 99; n < 999; ++n)
        if (!QFileInfo::exists(QStringLiteral("/tmp/.X11-unix/X%1").arg(n)) &&
            !QFileInfo::exists(QStringLiteral("/tmp/.X%1-lock").arg(n)))
            return n;
    return 999;
}

QStringList lines(const QByteArray& text) {
    return QString::fromLocal8Bit(text).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

}  // namespace

class TstExplorerCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QVERIFY2(QFileInfo(explorerPath).isExecutable(),
                 qPrintable(QStringLiteral("not an executable: '%1'").arg(explorerPath)));
    }

    void listViews() {
        const Run r = run({QStringLiteral("--list-views")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(lines(r.out), stickslip::ui::viewNames());
        QVERIFY(r.err.isEmpty());
    }

    void listPresets() {
        const Run r = run({QStringLiteral("--list-presets")});
        QCOMPARE(r.exitCode, 0);
        QStringList expected;
        for (const stickslip::Preset& p : stickslip::presets()) expected << QString::fromStdString(p.name);
        QCOMPARE(lines(r.out), expected);
    }

    void exportPngOfRequestedSize_data() {
        QTest::addColumn<QString>("view");
        QTest::addColumn<QStringList>("extra");
        for (const QString& v : stickslip::ui::viewNames()) QTest::newRow(qPrintable(v)) << v << QStringList();
        QTest::newRow("iteration-map table4-b2")
            << QStringLiteral("iteration-map") << QStringList{QStringLiteral("--preset"), QStringLiteral("table4-b2")};
        QTest::newRow("phase-xv PD ideal")
            << QStringLiteral("phase-xv")
            << QStringList{QStringLiteral("--control"), QStringLiteral("pd"), QStringLiteral("--formulation"),
                           QStringLiteral("ideal"), QStringLiteral("--ic"), QStringLiteral("-0.1,0.5,0"),
                           QStringLiteral("--t-end"), QStringLiteral("8")};
    }

    void exportPngOfRequestedSize() {
        QFETCH(QString, view);
        QFETCH(QStringList, extra);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("out.png"));
        const Run r = run(QStringList{QStringLiteral("--export"), file, QStringLiteral("--view"), view,
                                      QStringLiteral("--size"), QStringLiteral("900x560")} + extra);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QImage image(file);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), QSize(900, 560));
        // Not a blank picture.
        const QRgb corner = image.pixel(0, 0);
        int differing = 0;
        for (int y = 0; y < image.height(); y += 8)
            for (int x = 0; x < image.width(); x += 8) differing += image.pixel(x, y) != corner;
        QVERIFY(differing > 100);
    }

    void exportSvgAndPdf() {
        QTemporaryDir dir;
        const QString svg = dir.filePath(QStringLiteral("map.svg"));
        Run r = run({QStringLiteral("--export"), svg, QStringLiteral("--view"), QStringLiteral("iteration-map"),
                     QStringLiteral("--preset"), QStringLiteral("table5-b0-v0.05"), QStringLiteral("--dpi"),
                     QStringLiteral("150")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QFile s(svg);
        QVERIFY(s.open(QIODevice::ReadOnly));
        const QByteArray svgText = s.readAll();
        QVERIFY(svgText.contains("<svg"));
        QVERIFY(svgText.contains("</svg>"));

        const QString pdf = dir.filePath(QStringLiteral("3d.PDF"));  // suffix case does not matter
        r = run({QStringLiteral("--export"), pdf, QStringLiteral("--view"), QStringLiteral("phase-3d"),
                 QStringLiteral("--size"), QStringLiteral("1200x900"), QStringLiteral("--model"),
                 QStringLiteral("exponential"), QStringLiteral("--v0"), QStringLiteral("0.05")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QFile p(pdf);
        QVERIFY(p.open(QIODevice::ReadOnly));
        const QByteArray pdfText = p.readAll();
        QVERIFY(pdfText.startsWith("%PDF-"));
        QVERIFY(pdfText.contains("%%EOF"));
    }

    void badInput_data() {
        QTest::addColumn<QStringList>("args");
        const QString out = QStringLiteral("@OUT@");
        auto exportTo = [&](const QString& file, const QStringList& more) {
            return QStringList{QStringLiteral("--export"), file} + more;
        };
        const QStringList view{QStringLiteral("--view"), QStringLiteral("phase-xv")};
        QTest::newRow("unknown option") << exportTo(out, view + QStringList{QStringLiteral("--frobnicate")});
        QTest::newRow("unknown view") << exportTo(out, {QStringLiteral("--view"), QStringLiteral("nope")});
        QTest::newRow("missing view") << exportTo(out, {});
        QTest::newRow("missing value") << QStringList{QStringLiteral("--export")};
        QTest::newRow("bad suffix") << exportTo(QStringLiteral("@DIR@/out.gif"), view);
        QTest::newRow("no suffix") << exportTo(QStringLiteral("@DIR@/out"), view);
        QTest::newRow("missing directory") << exportTo(QStringLiteral("@DIR@/no/such/dir/out.png"), view);
        QTest::newRow("bad size") << exportTo(out, view + QStringList{QStringLiteral("--size"), QStringLiteral("80x")});
        QTest::newRow("zero size") << exportTo(out, view + QStringList{QStringLiteral("--size"), QStringLiteral("0x100")});
        QTest::newRow("huge size") << exportTo(out, view + QStringList{QStringLiteral("--size"), QStringLiteral("99999x99999")});
        QTest::newRow("bad dpi") << exportTo(out, view + QStringList{QStringLiteral("--dpi"), QStringLiteral("ten")});
        QTest::newRow("dpi zero") << exportTo(out, view + QStringList{QStringLiteral("--dpi"), QStringLiteral("0")});
        QTest::newRow("unknown preset") << exportTo(out, view + QStringList{QStringLiteral("--preset"), QStringLiteral("table9")});
        QTest::newRow("unknown model") << exportTo(out, view + QStringList{QStringLiteral("--model"), QStringLiteral("sticky")});
        QTest::newRow("unknown control") << exportTo(out, view + QStringList{QStringLiteral("--control"), QStringLiteral("p")});
        QTest::newRow("unknown formulation") << exportTo(out, view + QStringList{QStringLiteral("--formulation"), QStringLiteral("band")});
        QTest::newRow("unknown integrator") << exportTo(out, view + QStringList{QStringLiteral("--integrator"), QStringLiteral("euler")});
        QTest::newRow("Fk above Fs") << exportTo(out, view + QStringList{QStringLiteral("--fk"), QStringLiteral("5")});
        QTest::newRow("negative mass") << exportTo(out, view + QStringList{QStringLiteral("--m"), QStringLiteral("-1")});
        QTest::newRow("number with junk") << exportTo(out, view + QStringList{QStringLiteral("--kp"), QStringLiteral("10x")});
        QTest::newRow("infinite gain") << exportTo(out, view + QStringList{QStringLiteral("--ki"), QStringLiteral("inf")});
        QTest::newRow("alpha zero") << exportTo(out, view + QStringList{QStringLiteral("--alpha"), QStringLiteral("0")});
        QTest::newRow("exact for exponential")
            << exportTo(out, view + QStringList{QStringLiteral("--model"), QStringLiteral("exponential"),
                                                QStringLiteral("--integrator"), QStringLiteral("exact")});
        QTest::newRow("rk4 for ideal")
            << exportTo(out, view + QStringList{QStringLiteral("--formulation"), QStringLiteral("ideal"),
                                                QStringLiteral("--integrator"), QStringLiteral("rk4")});
        QTest::newRow("negative step") << exportTo(out, view + QStringList{QStringLiteral("--step"), QStringLiteral("-0.001")});
        QTest::newRow("t-end zero") << exportTo(out, view + QStringList{QStringLiteral("--t-end"), QStringLiteral("0")});
        QTest::newRow("ic two numbers") << exportTo(out, view + QStringList{QStringLiteral("--ic"), QStringLiteral("0,0.2")});
        QTest::newRow("ic not numbers") << exportTo(out, view + QStringList{QStringLiteral("--ic"), QStringLiteral("a,b,c")});
        QTest::newRow("option twice") << exportTo(out, view + QStringList{QStringLiteral("--kp"), QStringLiteral("1"),
                                                                          QStringLiteral("--kp"), QStringLiteral("2")});
        QTest::newRow("positional argument") << exportTo(out, view + QStringList{QStringLiteral("extra")});
        QTest::newRow("size without export") << QStringList{QStringLiteral("--size"), QStringLiteral("800x600"),
                                                            QStringLiteral("--platform"), QStringLiteral("offscreen")};
        QTest::newRow("bad model in window mode") << QStringList{QStringLiteral("--model"), QStringLiteral("x")};
        // The paper's figures: a folder that cannot be made or written, an unknown format.
        const QString figures = QStringLiteral("--export-figures");
        QTest::newRow("figures into a device") << QStringList{figures, QStringLiteral("/dev/null")};
        QTest::newRow("figures below a device") << QStringList{figures, QStringLiteral("/dev/null/figures")};
        QTest::newRow("figures where no folder can be made")
            << QStringList{figures, QStringLiteral("/proc/stickslip-figures")};
        QTest::newRow("figures unknown format")
            << QStringList{figures, QStringLiteral("@DIR@/figs"), QStringLiteral("--format"), QStringLiteral("png,gif")};
        QTest::newRow("format without figures") << QStringList{QStringLiteral("--format"), QStringLiteral("png")};
        QTest::newRow("figures with export")
            << exportTo(out, view + QStringList{figures, QStringLiteral("@DIR@/figs")});
        // Sessions on the command line.
        QTest::newRow("session missing") << exportTo(out, view + QStringList{QStringLiteral("--session"),
                                                                             QStringLiteral("@DIR@/none.json")});
        QTest::newRow("session with model option")
            << exportTo(out, view + QStringList{QStringLiteral("--session"), QStringLiteral("@DIR@"),
                                                QStringLiteral("--kp"), QStringLiteral("3")});
        QTest::newRow("save-session into missing folder")
            << QStringList{QStringLiteral("--save-session"), QStringLiteral("@DIR@/no/such/s.json")};
        QTest::newRow("unknown theme") << exportTo(out, view + QStringList{QStringLiteral("--theme"), QStringLiteral("sepia")});
        QTest::newRow("unknown theme for figures")
            << QStringList{figures, QStringLiteral("@DIR@/figs"), QStringLiteral("--theme"), QStringLiteral("")};
        QTest::newRow("save-session with export")
            << exportTo(out, view + QStringList{QStringLiteral("--save-session"), QStringLiteral("@DIR@/s.json")});
    }

    // --theme for export: the dark export is dark, the light one light (the same view and size).
    void themeExport() {
        QTemporaryDir dir;
        auto mean = [](const QImage& image) {
            double sum = 0;
            for (int y = 0; y < image.height(); y += 3)
                for (int x = 0; x < image.width(); x += 3) sum += qGray(image.pixel(x, y)) / 255.0;
            return sum / ((image.height() + 2) / 3 * ((image.width() + 2) / 3));
        };
        double grey[2] = {};
        int i = 0;
        for (const char* theme : {"light", "dark"}) {
            const QString file = dir.filePath(QStringLiteral("%1.png").arg(QLatin1String(theme)));
            const Run r = run({QStringLiteral("--export"), file, QStringLiteral("--view"), QStringLiteral("phase-xv"),
                               QStringLiteral("--size"), QStringLiteral("800x600"), QStringLiteral("--theme"),
                               QLatin1String(theme)});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            const QImage image(file);
            QCOMPARE(image.size(), QSize(800, 600));
            grey[i++] = mean(image);
        }
        QVERIFY2(grey[0] > 0.7 && grey[1] < 0.25,
                 qPrintable(QStringLiteral("mean grey light %1, dark %2: expected above 0.7 and below 0.25")
                                .arg(grey[0])
                                .arg(grey[1])));
    }

    // --presentation applies to headless export: the same pixels, text and lines at projector size
    // (the title's ink at least 1.6 times as wide).
    void presentationExportHasLargerText() {
        QTemporaryDir dir;
        const QString normal = dir.filePath(QStringLiteral("normal.png"));
        const QString slide = dir.filePath(QStringLiteral("slide.png"));
        const QStringList common{QStringLiteral("--view"), QStringLiteral("friction-law"), QStringLiteral("--size"),
                                 QStringLiteral("1200x800")};
        Run r = run(QStringList{QStringLiteral("--export"), normal} + common);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = run(QStringList{QStringLiteral("--export"), slide, QStringLiteral("--presentation")} + common);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        // The title: the first band of rows with ink from the top, and its ink's width (the same
        // words at both sizes; a width of a few hundred pixels is not blurred by glyph rounding).
        auto titleWidth = [](const QImage& image) {
            int first = -1, left = image.width(), right = -1;
            for (int y = 0; y < image.height(); ++y) {
                bool ink = false;
                for (int x = 0; x < image.width(); ++x)
                    if (qGray(image.pixel(x, y)) < 128) {
                        ink = true;
                        left = std::min(left, x);
                        right = std::max(right, x);
                    }
                if (ink && first < 0) first = y;
                if (!ink && first >= 0) break;
            }
            return right - left + 1;
        };
        const QImage a(normal), b(slide);
        QCOMPARE(a.size(), b.size());
        const int wn = titleWidth(a), wp = titleWidth(b);
        QVERIFY2(wn > 100, "expected a title in the normal export");
        QVERIFY2(wp >= 1.6 * wn,
                 qPrintable(QStringLiteral("expected the presentation title at least 1.6x as wide: %1 px against %2 px")
                                .arg(wp).arg(wn)));
    }

    // --export-figures: every figure in every format, its caption and tables.md, into a folder
    // that does not exist yet.
    void exportFigures() {
        QTemporaryDir dir;
        const QString figures = dir.filePath(QStringLiteral("slides/figures"));
        const Run r = run({QStringLiteral("--export-figures"), figures, QStringLiteral("--format"),
                           QStringLiteral("png,svg,pdf"), QStringLiteral("--size"), QStringLiteral("640x480")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        const QStringList names{QStringLiteral("fig1-mechanism"), QStringLiteral("fig2-loop"),
                                QStringLiteral("fig3-friction-laws"), QStringLiteral("fig4-pd-portrait"),
                                QStringLiteral("fig5-sticking-band"), QStringLiteral("fig6-pid-trajectory"),
                                QStringLiteral("fig7-coulomb-maps"), QStringLiteral("fig8-stiction-maps"),
                                QStringLiteral("fig9-exponential-maps")};
        for (const QString& name : names) {
            const QString base = QDir(figures).filePath(name);
            QCOMPARE(QImage(base + QStringLiteral(".png")).size(), QSize(640, 480));
            for (const char* suffix : {".svg", ".pdf", ".txt"})
                QVERIFY2(QFileInfo(base + QLatin1String(suffix)).size() > 0,
                         qPrintable(base + QLatin1String(suffix) + QStringLiteral(" expected")));
        }
        QVERIFY(QFileInfo(QDir(figures).filePath(QStringLiteral("tables.md"))).size() > 0);
    }

    // A session written from model options and opened for an export gives the same picture as
    // the options themselves.
    void sessionRoundTripGivesTheSameExport() {
        QTemporaryDir dir;
        const QStringList model{QStringLiteral("--model"), QStringLiteral("exponential"), QStringLiteral("--kp"),
                                QStringLiteral("12"), QStringLiteral("--b"), QStringLiteral("0.5"),
                                QStringLiteral("--ic"), QStringLiteral("0.01,0.3,0")};
        const QString session = dir.filePath(QStringLiteral("s.json"));
        Run r = run(QStringList{QStringLiteral("--save-session"), session} + model);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.out.isEmpty() && r.err.isEmpty());
        QFile f(session);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY2(text.contains("\"version\"") && text.contains("\"Kp\": 12"), text.constData());

        const QStringList view{QStringLiteral("--view"), QStringLiteral("phase-xv"), QStringLiteral("--size"),
                               QStringLiteral("700x500")};
        const QString direct = dir.filePath(QStringLiteral("direct.png"));
        const QString viaSession = dir.filePath(QStringLiteral("session.png"));
        r = run(QStringList{QStringLiteral("--export"), direct} + view + model);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = run(QStringList{QStringLiteral("--export"), viaSession, QStringLiteral("--session"), session} + view);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QImage a(direct), b(viaSession);
        QVERIFY(!a.isNull());
        QVERIFY2(a == b, "expected the session's export to equal the export of the same options");
    }

    // Damaged sessions: one line naming what is wrong, exit status 2, no output written.
    void damagedSessionRefused_data() {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("expected");
        const QByteArray good = "{\"format\": \"stickslip-explorer session\", \"version\": 1, "
                                "\"parameters\": {\"Kp\": 12}}";
        QTest::newRow("empty") << QByteArray() << QStringLiteral("is empty");
        QTest::newRow("truncated") << good.left(good.size() - 12) << QStringLiteral("truncated");
        QTest::newRow("not JSON") << QByteArray("\x89PNG\r\n\x1a\n binary") << QStringLiteral("not valid JSON");
        QTest::newRow("foreign JSON") << QByteArray("{\"name\": \"package\", \"version\": \"1.0\"}")
                                      << QStringLiteral("not a stickslip-explorer session");
        QByteArray newer = good;
        newer.replace("\"version\": 1", "\"version\": 7");
        QTest::newRow("newer version") << newer << QStringLiteral("newer");
        QByteArray noVersion = good;
        noVersion.replace("\"version\": 1, ", "");
        QTest::newRow("no version") << noVersion << QStringLiteral("version");
        QByteArray badValue = good;
        badValue.replace("12", "\"twelve\"");
        QTest::newRow("bad value") << badValue << QStringLiteral("Kp");
        QByteArray invalid = good;
        invalid.replace("\"Kp\": 12", "\"Fk\": 9");
        QTest::newRow("invalid parameters") << invalid << QStringLiteral("Fk");
    }
    void damagedSessionRefused() {
        QFETCH(QByteArray, content);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("damaged.json"));
        QFile f(session);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(content);
        f.close();
        const QString out = dir.filePath(QStringLiteral("out.png"));
        const Run r = run({QStringLiteral("--export"), out, QStringLiteral("--view"), QStringLiteral("phase-xv"),
                           QStringLiteral("--session"), session});
        QCOMPARE(r.exitCode, 2);
        const QStringList err = lines(r.err);
        QVERIFY2(err.size() == 1, r.err.constData());
        QVERIFY2(err.first().contains(expected), qPrintable(QStringLiteral("expected '%1' in: %2").arg(expected, err.first())));
        QVERIFY(r.out.isEmpty());
        QVERIFY2(!QFileInfo::exists(out), "a refused session must not leave an export behind");
    }

    void badInput() {
        QFETCH(QStringList, args);
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.png"));
        for (QString& a : args) {
            a.replace(QStringLiteral("@OUT@"), out);
            a.replace(QStringLiteral("@DIR@"), dir.path());
        }
        const Run r = run(args);
        QCOMPARE(r.status, QProcess::NormalExit);
        QCOMPARE(r.exitCode, 2);
        const QStringList err = lines(r.err);
        QVERIFY2(err.size() == 1, r.err.constData());
        QVERIFY2(err.first().startsWith(QStringLiteral("stickslip-explorer: ")), r.err.constData());
        QVERIFY(r.out.isEmpty());
        // Nothing written: the directory holds no file at all.
        QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::NoDotAndDotDot).isEmpty());
    }

    // Without a display, or with DISPLAY naming an X server that is not there, one line and exit
    // status 2 (not Qt's several lines about the xcb plugin and an abort), quickly; export still
    // works in the same environment.
    void noDisplay_data() {
        QTest::addColumn<QStringList>("set");     // NAME=VALUE
        QTest::addColumn<QStringList>("args");
        const QString n = QString::number(unusedDisplayNumber());
        QTest::newRow("no DISPLAY") << QStringList() << QStringList();
        QTest::newRow("DISPLAY of no server") << QStringList{QStringLiteral("DISPLAY=:") + n} << QStringList();
        QTest::newRow("DISPLAY of no server, screen")
            << QStringList{QStringLiteral("DISPLAY=:") + n + QStringLiteral(".0")} << QStringList();
        QTest::newRow("DISPLAY unix:N of no server")
            << QStringList{QStringLiteral("DISPLAY=unix:") + n} << QStringList();
        QTest::newRow("QT_QPA_PLATFORM=xcb, DISPLAY of no server")
            << QStringList{QStringLiteral("DISPLAY=:") + n, QStringLiteral("QT_QPA_PLATFORM=xcb")}
            << QStringList();
        // TCP on the loopback address only: port 6000 + N, where no X server listens.
        QTest::newRow("DISPLAY over TCP of no server")
            << QStringList{QStringLiteral("DISPLAY=127.0.0.1:") + n} << QStringList();
        QTest::newRow("-platform xcb without DISPLAY")
            << QStringList() << QStringList{QStringLiteral("-platform"), QStringLiteral("xcb")};
        QTest::newRow("-display of no server")
            << QStringList() << QStringList{QStringLiteral("-display"), QStringLiteral(":") + n};
    }

    void noDisplay() {
        QFETCH(QStringList, set);
        QFETCH(QStringList, args);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        for (const QString& s : set) env.insert(s.section(QLatin1Char('='), 0, 0), s.section(QLatin1Char('='), 1));
        QElapsedTimer clock;
        clock.start();
        const Run r = run(args, env);
        QCOMPARE(r.status, QProcess::NormalExit);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(clock.elapsed() < 10000, qPrintable(QString::number(clock.elapsed())));
        const QStringList err = lines(r.err);
        QVERIFY2(err.size() == 1, r.err.constData());
        QVERIFY2(err.first().startsWith(QStringLiteral("stickslip-explorer: no display available")),
                 r.err.constData());
        QVERIFY(err.first().contains(QStringLiteral("--export")));
        QVERIFY(r.out.isEmpty());
        // Export still works in the same environment.
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("x.png"));
        const Run e = run({QStringLiteral("--export"), file, QStringLiteral("--view"), QStringLiteral("time")}, env);
        QVERIFY2(e.exitCode == 0, e.err.constData());
        QVERIFY(QFileInfo::exists(file));
        QVERIFY2(e.err.isEmpty(), e.err.constData());
    }

#if defined(__linux__)
    // Something answers on the display's socket but is no X server (it closes every connection,
    // as a server that refuses us would): the cheap probe passes, Qt's xcb plugin then fails,
    // and still the explorer says so in its one line instead of Qt's several.
    void displayThatRefuses() {
        const int n = unusedDisplayNumber();
        // Linux's abstract socket namespace: nothing is created in /tmp/.X11-unix.
        const std::string path = "/tmp/.X11-unix/X" + std::to_string(n);
        const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
        QVERIFY(fd >= 0);
        sockaddr_un address{};
        address.sun_family = AF_UNIX;
        std::memcpy(address.sun_path + 1, path.data(), path.size());
        const socklen_t length = socklen_t(offsetof(sockaddr_un, sun_path) + 1 + path.size());
        QVERIFY(::bind(fd, reinterpret_cast<const sockaddr*>(&address), length) == 0);
        QVERIFY(::listen(fd, 8) == 0);
        std::atomic<bool> stop{false};
        std::atomic<int> accepted{0};
        std::thread refuser([&] {
            while (!stop) {
                pollfd p{fd, POLLIN, 0};
                if (::poll(&p, 1, 50) > 0) {
                    const int c = ::accept4(fd, nullptr, nullptr, SOCK_CLOEXEC);
                    if (c >= 0) {
                        ++accepted;
                        ::close(c);
                    }
                }
            }
        });
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        env.insert(QStringLiteral("DISPLAY"), QStringLiteral(":%1").arg(n));
        const Run r = run({}, env);
        stop = true;
        refuser.join();
        ::close(fd);
        QVERIFY(accepted > 0);  // the probe, and Qt, did connect
        QCOMPARE(r.status, QProcess::NormalExit);
        QCOMPARE(r.exitCode, 2);
        const QStringList err = lines(r.err);
        QVERIFY2(err.size() == 1, r.err.constData());
        QVERIFY2(err.first().startsWith(QStringLiteral("stickslip-explorer: no display available")),
                 r.err.constData());
        QVERIFY(r.out.isEmpty());
    }
#endif

    void helpAndVersion() {
        Run r = run({QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--export"));
        QVERIFY(r.out.contains("--list-views"));
        QVERIFY(r.out.contains("--presentation"));
        QVERIFY(!r.out.contains("--screenshot"));  // hidden
        QVERIFY2(r.out.startsWith("Usage: stickslip-explorer "), qPrintable(QStringLiteral("expected the program's name in the usage line, got: ") + QString::fromUtf8(r.out.left(60))));
        // Ranges with an en dash, as the man page prints them; every figure the option writes.
        const QString help = QString::fromUtf8(r.out);
        QVERIFY2(help.contains(QStringLiteral("Figs. 1\u20139")), qPrintable(help));
        const QRegularExpression asciiRange(QStringLiteral("\\b\\d+-\\d+\\b"));
        QVERIFY2(!asciiRange.match(help).hasMatch(),
                 qPrintable(QStringLiteral("an ASCII hyphen in a range: ") + asciiRange.match(help).captured()));
        r = run({QStringLiteral("--version")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.startsWith("stickslip-explorer "));
    }
};

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    // The first argument not starting with '-' is the executable under test; the rest go to QtTest.
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (explorerPath.isEmpty() && argv[i][0] != '-') explorerPath = QString::fromLocal8Bit(argv[i]);
        else rest.push_back(argv[i]);
    }
#ifdef STICKSLIP_EXPLORER_PATH
    if (explorerPath.isEmpty()) explorerPath = QStringLiteral(STICKSLIP_EXPLORER_PATH);
#endif
    TstExplorerCli test;
    return QTest::qExec(&test, int(rest.size()), rest.data());
}

#include "tst_explorer_cli.moc"
