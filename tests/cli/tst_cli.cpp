// The stickslip command line, run as a real process: exit statuses, error lines, CSV and JSON
// contents, and the paper's tables.
#include "cli_tolerances.h"

#include "core/paper_tables.h"
#include "core/presets.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include <sys/stat.h>

namespace {

struct Run {
    int exitCode = -1;
    bool finished = false;
    QByteArray out;
    QByteArray err;
};

Run runStickslip(const QStringList& args, int timeoutMs = cli_test::kProcessTimeoutMs) {
    QProcess process;
    process.start(QStringLiteral(STICKSLIP_EXE), args);
    Run run;
    if (!process.waitForStarted()) return run;
    process.closeWriteChannel();
    run.finished = process.waitForFinished(timeoutMs) && process.exitStatus() == QProcess::NormalExit;
    if (!run.finished) process.kill(), process.waitForFinished();
    run.exitCode = process.exitCode();
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

// "@OUT@" and "@EVENTS@" stand for files in the test's temporary directory.
QStringList withPaths(QStringList args, const QTemporaryDir& dir) {
    for (QString& arg : args) {
        arg.replace(QLatin1String("@OUT@"), dir.filePath(QStringLiteral("out.csv")));
        arg.replace(QLatin1String("@EVENTS@"), dir.filePath(QStringLiteral("events.csv")));
    }
    return args;
}

QStringList directoryEntries(const QTemporaryDir& dir) {
    return QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

QList<QByteArray> lines(const QByteArray& text) {
    QList<QByteArray> all = text.split('\n');
    if (!all.isEmpty() && all.last().isEmpty()) all.removeLast();
    return all;
}

QByteArray readFile(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QJsonObject parseObject(const QByteArray& text) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError) qWarning() << "JSON:" << error.errorString();
    return doc.object();
}

const QStringList kModelParameterKeys = {
    "model", "control", "formulation", "integrator", "step", "m",  "fs",
    "fk",    "b",       "v0",          "kp",         "ki",   "kd", "alpha"};

}  // namespace

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void helpExitsZeroWithUsage_data();
    void helpExitsZeroWithUsage();
    void versionPrintsOneLine();

    void badInputFailsWithOneLineAndNoOutput_data();
    void badInputFailsWithOneLineAndNoOutput();

    void simulateWritesOneRowPerRk4Step_data();
    void simulateWritesOneRowPerRk4Step();
    void simulateWritesStandardOutput_data();
    void simulateWritesStandardOutput();
    void simulateModesAreNamedByTheCore();
    void simulateEventsCsvHasHeaderAndKinds();
    void simulateOtherFormulationsAndIntegratorsRun_data();
    void simulateOtherFormulationsAndIntegratorsRun();
    void simulatePresetSetsInitialStateAndOptionsOverride();
    void simulateDivergenceIsReportedButExitsZero();
    void simulateReplacesAnExistingFileWhole();
    void simulateWritesThroughASymbolicLink();
    void simulateWritesToADeviceInPlace();
    void simulateWriteFailureExitsOneWithOneLine();

    void mapJsonHasAllKeysAndTable4FixedPoint();
    void mapJsonHonoursRange();
    void mapTextShowsFitAndFixedPoints();

    void tablesMentionEveryPaperCase();
    void tablesJsonHasEveryCaseAndBothFormulations();
};

void TestCli::helpExitsZeroWithUsage_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("--help") << QStringList{"--help"};
    QTest::newRow("-h") << QStringList{"-h"};
    QTest::newRow("simulate --help") << QStringList{"simulate", "--help"};
    QTest::newRow("map -h after options") << QStringList{"map", "--m", "2", "-h"};
}

void TestCli::helpExitsZeroWithUsage() {
    QFETCH(QStringList, args);
    const Run run = runStickslip(args);
    QVERIFY(run.finished);
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.err.isEmpty());
    for (const char* word : {"Usage:", "simulate", "map", "tables", "--preset", "--integrator",
                             "Exit status"})
        QVERIFY2(run.out.contains(word), word);
    for (const stickslip::Preset& preset : stickslip::presets())
        QVERIFY2(run.out.contains(QByteArray::fromStdString(preset.name)), preset.name.c_str());
}

void TestCli::versionPrintsOneLine() {
    const Run run = runStickslip({"--version"});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(lines(run.out).size(), 1);
    QVERIFY(run.out.startsWith("stickslip "));
}

void TestCli::badInputFailsWithOneLineAndNoOutput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("mentions");  // a word the message must contain

    const QStringList sim = {"simulate", "--csv", "@OUT@", "--t-end", "0.1"};
    const QStringList simEvents = {"simulate", "--csv", "@OUT@", "--events", "@EVENTS@",
                                   "--t-end", "0.1"};
    QTest::newRow("missing command") << QStringList{} << "command";
    QTest::newRow("unknown command") << QStringList{"simulat"} << "simulat";
    QTest::newRow("option without command") << QStringList{"--m", "1"} << "command";
    QTest::newRow("unknown option") << (sim + QStringList{"--mass", "1"}) << "--mass";
    QTest::newRow("unknown option for map") << QStringList{"map", "--t-end", "1"} << "--t-end";
    QTest::newRow("model option for tables") << QStringList{"tables", "--m", "2"} << "--m";
    QTest::newRow("single-dash option") << (sim + QStringList{"-m", "1"}) << "-m";
    QTest::newRow("positional argument") << (sim + QStringList{"extra"}) << "extra";
    QTest::newRow("missing value") << (sim + QStringList{"--m"}) << "--m";
    QTest::newRow("value given to a flag") << QStringList{"map", "--json=yes"} << "--json";
    QTest::newRow("not a number") << (sim + QStringList{"--m", "abc"}) << "--m";
    QTest::newRow("trailing garbage 1.0x") << (sim + QStringList{"--m", "1.0x"}) << "1.0x";
    QTest::newRow("trailing space") << (sim + QStringList{"--fs", "4 "}) << "--fs";
    QTest::newRow("empty value") << (sim + QStringList{"--kp="}) << "--kp";
    QTest::newRow("nan") << (sim + QStringList{"--fs", "nan"}) << "nan";
    QTest::newRow("inf") << (sim + QStringList{"--kp", "inf"}) << "inf";
    QTest::newRow("-inf") << (sim + QStringList{"--kd=-inf"}) << "inf";
    QTest::newRow("number too large") << (sim + QStringList{"--b", "1e999"}) << "--b";
    QTest::newRow("mass out of range") << (sim + QStringList{"--m", "0"}) << "m = 0";
    QTest::newRow("Fk above Fs out of range") << (sim + QStringList{"--fk", "5"}) << "Fk = 5";
    QTest::newRow("negative b out of range") << (sim + QStringList{"--b", "-1"}) << "b = -1";
    QTest::newRow("negative gain out of range") << (sim + QStringList{"--ki", "-100"}) << "Ki";
    QTest::newRow("zero alpha out of range") << (sim + QStringList{"--alpha", "0"}) << "alpha";
    QTest::newRow("zero v0 with exponential law")
        << (sim + QStringList{"--model", "exponential", "--v0", "0"}) << "v0";
    QTest::newRow("zero step out of range") << (sim + QStringList{"--step", "0"}) << "step";
    QTest::newRow("negative t-end out of range") << (sim + QStringList{"--t-end", "-1"}) << "t-end";
    // An option is given once (a repeated one is refused), so this row names its own --t-end.
    QTest::newRow("too many samples") << QStringList{"simulate", "--csv", "@OUT@", "--step", "1e-9", "--t-end", "100"}
                                      << "step";
    QTest::newRow("unknown model") << (sim + QStringList{"--model", "gauss"}) << "gauss";
    QTest::newRow("unknown control") << (sim + QStringList{"--control", "pi"}) << "--control";
    QTest::newRow("unknown formulation") << (sim + QStringList{"--formulation", "band"}) << "band";
    QTest::newRow("unknown integrator") << (sim + QStringList{"--integrator", "euler"}) << "euler";
    QTest::newRow("exact integrator with exponential law")
        << (sim + QStringList{"--model", "exponential", "--formulation", "ideal", "--integrator",
                              "exact"})
        << "exact";
    QTest::newRow("rk4 with ideal formulation")
        << (sim + QStringList{"--formulation", "ideal", "--integrator", "rk4"}) << "rk4";
    QTest::newRow("unknown preset") << (sim + QStringList{"--preset", "table9"}) << "table9";
    QTest::newRow("ic with two numbers") << (sim + QStringList{"--ic", "0,0.2"}) << "--ic";
    QTest::newRow("ic with four numbers") << (sim + QStringList{"--ic", "0,0.2,0,1"}) << "--ic";
    QTest::newRow("ic with empty part") << (sim + QStringList{"--ic", "0,,0"}) << "--ic";
    QTest::newRow("ic with garbage") << (sim + QStringList{"--ic", "0,0.2x,0"}) << "--ic";
    QTest::newRow("ic with nan") << (sim + QStringList{"--ic", "nan,0,0"}) << "--ic";
    QTest::newRow("csv in a missing directory")
        << QStringList{"simulate", "--t-end", "0.1", "--csv", "/nonexistent/dir/f.csv"}
        << "/nonexistent/dir/f.csv";
    QTest::newRow("events in a missing directory")
        << (sim + QStringList{"--events", "/nonexistent/dir/e.csv"}) << "/nonexistent/dir/e.csv";
    QTest::newRow("csv is a directory")
        << QStringList{"simulate", "--t-end", "0.1", "--csv", "/tmp"} << "directory";
    QTest::newRow("events with an empty file name") << (sim + QStringList{"--events="}) << "''";
    QTest::newRow("csv and events the same file") << (sim + QStringList{"--events", "@OUT@"})
                                                  << "same file";
    QTest::newRow("csv and events both standard output")
        << QStringList{"simulate", "--t-end", "0.1", "--events", "-"} << "standard output";
    QTest::newRow("events bad value after valid files")
        << (simEvents + QStringList{"--kd", "x"}) << "--kd";
    QTest::newRow("map from equal to to") << QStringList{"map", "--from", "0.3", "--to", "0.3"}
                                          << "--from";
    QTest::newRow("map from above to") << QStringList{"map", "--from", "0.4", "--to", "0.2"}
                                       << "--to";
    QTest::newRow("map from not positive") << QStringList{"map", "--from", "0", "--to", "0.2"}
                                           << "--from";
    QTest::newRow("map two points") << QStringList{"map", "--points", "2"} << "--points";
    QTest::newRow("map fractional points") << QStringList{"map", "--points", "3.5"} << "--points";
    QTest::newRow("map with PD control") << QStringList{"map", "--control", "pd"} << "PID";
    QTest::newRow("map bad number") << QStringList{"map", "--to", "0.4.5"} << "--to";
}

void TestCli::badInputFailsWithOneLineAndNoOutput() {
    QFETCH(QStringList, args);
    QFETCH(QString, mentions);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Run run = runStickslip(withPaths(args, dir));
    QVERIFY(run.finished);
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.out.isEmpty(), run.out.left(200).constData());
    const QList<QByteArray> errorLines = lines(run.err);
    QVERIFY2(errorLines.size() == 1, run.err.constData());
    QVERIFY2(run.err.startsWith("stickslip: "), run.err.constData());
    QVERIFY2(run.err.contains(mentions.toUtf8()), run.err.constData());
    QVERIFY2(directoryEntries(dir).isEmpty(), qPrintable(directoryEntries(dir).join(", ")));
}

void TestCli::simulateWritesOneRowPerRk4Step_data() {
    QTest::addColumn<QString>("step");
    QTest::addColumn<QString>("tEnd");
    QTest::addColumn<int>("rows");  // samples, t_end / h + 1
    QTest::newRow("h=0.01 t_end=1") << "0.01" << "1" << 101;
    QTest::newRow("h=0.001 t_end=2") << "0.001" << "2" << 2001;
    QTest::newRow("h=1e-4 t_end=0.5") << "1e-4" << "0.5" << 5001;
    QTest::newRow("h=0.05 t_end=20") << "0.05" << "20" << 401;
}

void TestCli::simulateWritesOneRowPerRk4Step() {
    QFETCH(QString, step);
    QFETCH(QString, tEnd);
    QFETCH(int, rows);
    QTemporaryDir dir;
    const QString csv = dir.filePath("out.csv");
    const Run run = runStickslip({"simulate", "--integrator", "rk4", "--step", step, "--t-end",
                                  tEnd, "--csv", csv});
    QCOMPARE(run.exitCode, 0);
    // A step of 0.01 s or more cannot resolve the band alpha = 1e-3 m/s: exactly one warning line
    // that says so; finer steps run silently.
    if (step.toDouble() >= 0.01) {
        QVERIFY2(run.err.startsWith("stickslip: warning: the RK4 step") &&
                     run.err.count('\n') == 1 && run.err.contains("integrator dopri5"),
                 run.err.constData());
    } else {
        QVERIFY2(run.err.isEmpty(), run.err.constData());
    }
    QVERIFY(run.out.isEmpty());
    QCOMPARE(directoryEntries(dir), QStringList{"out.csv"});
    const QList<QByteArray> all = lines(readFile(csv));
    QCOMPARE(all.value(0), QByteArray("t,y,x,v,friction,mode"));
    QCOMPARE(all.size() - 1, rows);
    QVERIFY(all.value(1).startsWith("0,0,0.2,0,"));  // t = 0 and the default --ic 0,0.2,0
    const QList<QByteArray> last = all.last().split(',');
    QCOMPARE(last.size(), 6);
    QCOMPARE(last.value(0).toDouble(), tEnd.toDouble());
    for (int i = 1; i < all.size(); ++i) QCOMPARE(all[i].count(','), 5);
}

void TestCli::simulateWritesStandardOutput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("no --csv") << QStringList{"simulate", "--t-end", "1"};
    QTest::newRow("--csv -") << QStringList{"simulate", "--t-end", "1", "--csv", "-"};
}

void TestCli::simulateWritesStandardOutput() {
    QFETCH(QStringList, args);
    const Run run = runStickslip(args);
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.err.isEmpty());
    const QList<QByteArray> all = lines(run.out);
    QCOMPARE(all.value(0), QByteArray("t,y,x,v,friction,mode"));
    QCOMPARE(all.size() - 1, 1001);  // default step 1e-3 with RK4 (Karnopp band)
}

void TestCli::simulateModesAreNamedByTheCore() {
    const Run run = runStickslip({"simulate", "--t-end", "20"});
    QCOMPARE(run.exitCode, 0);
    QSet<QByteArray> modes;
    const QList<QByteArray> all = lines(run.out);
    for (int i = 1; i < all.size(); ++i) modes.insert(all[i].mid(all[i].lastIndexOf(',') + 1));
    const QSet<QByteArray> allowed = {"stick", "slip+", "slip-"};
    QVERIFY2(modes.subtract(allowed).isEmpty(), modes.values().join(' ').constData());
    // Stiction under PID (Table 2) sticks and slips both ways within 20 s.
    for (const QByteArray& mode : allowed) QVERIFY2(all.join('\n').contains("," + mode), mode);
}

void TestCli::simulateEventsCsvHasHeaderAndKinds() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("out.csv");
    const QString events = dir.filePath("events.csv");
    const Run run = runStickslip({"simulate", "--csv", csv, "--events", events});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.err.isEmpty());
    const QList<QByteArray> all = lines(readFile(events));
    QCOMPARE(all.value(0), QByteArray("t,kind,y,x,v"));
    QVERIFY(all.size() > 3);
    QSet<QByteArray> kinds;
    for (int i = 1; i < all.size(); ++i) {
        const QList<QByteArray> fields = all[i].split(',');
        QCOMPARE(fields.size(), 5);
        bool ok = false;
        fields[0].toDouble(&ok);
        QVERIFY(ok);
        kinds.insert(fields[1]);
    }
    QVERIFY(kinds.contains("stick"));
    QVERIFY(kinds.contains("breakfree"));
    QVERIFY(kinds.subtract({"stick", "breakfree", "reversal"}).isEmpty());
}

void TestCli::simulateOtherFormulationsAndIntegratorsRun_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("ideal stiction exact") << QStringList{"--formulation", "ideal"};
    QTest::newRow("ideal exponential dopri5")
        << QStringList{"--formulation", "ideal", "--model", "exponential"};
    QTest::newRow("karnopp stiction dopri5") << QStringList{"--integrator", "dopri5"};
    QTest::newRow("karnopp coulomb dopri5")
        << QStringList{"--model", "coulomb", "--b", "1", "--integrator", "dopri5"};
    QTest::newRow("pd control") << QStringList{"--control", "pd", "--ic", "0,1,0"};
}

void TestCli::simulateOtherFormulationsAndIntegratorsRun() {
    QFETCH(QStringList, args);
    const Run run = runStickslip(QStringList{"simulate", "--t-end", "5"} + args);
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.err.isEmpty(), run.err.constData());
    const QList<QByteArray> all = lines(run.out);
    QCOMPARE(all.value(0), QByteArray("t,y,x,v,friction,mode"));
    QVERIFY(all.size() - 1 >= 5001);  // samples every 1e-3 s, plus events for dopri5 and exact
    double previous = -1.0;
    for (int i = 1; i < all.size(); ++i) {
        const double t = all[i].left(all[i].indexOf(',')).toDouble();
        QVERIFY2(t >= previous, all[i].constData());
        previous = t;
    }
    QCOMPARE(previous, 5.0);
}

void TestCli::simulatePresetSetsInitialStateAndOptionsOverride() {
    const stickslip::Preset* preset = stickslip::findPreset("fig4-pd");
    QVERIFY(preset);
    const Run run = runStickslip({"simulate", "--preset", "fig4-pd", "--t-end", "0.5", "--step",
                                  "0.01"});
    QCOMPARE(run.exitCode, 0);
    const QList<QByteArray> all = lines(run.out);
    QCOMPARE(all.size() - 1, 51);  // explicit --step and --t-end override the preset
    const QList<QByteArray> first = all.value(1).split(',');
    QCOMPARE(first.value(2).toDouble(), preset->initialState[1]);
    // The preset's Kd = 1 is in force unless given: a different --kd changes the trajectory.
    const Run other = runStickslip({"simulate", "--preset", "fig4-pd", "--kd", "10", "--t-end",
                                    "0.5", "--step", "0.01"});
    QCOMPARE(other.exitCode, 0);
    QVERIFY(other.out != run.out);
}

void TestCli::simulateDivergenceIsReportedButExitsZero() {
    // K_d K_p < m K_i: the frictionless loop is unstable and the oscillation grows past the bound.
    QTemporaryDir dir;
    const QString csv = dir.filePath("out.csv");
    const Run run = runStickslip({"simulate", "--ki", "1000", "--kd", "1", "--t-end", "200",
                                  "--step", "0.001", "--csv", csv});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(lines(run.err).size(), 1);
    QVERIFY2(run.err.startsWith("stickslip: diverged"), run.err.constData());
    QVERIFY(lines(readFile(csv)).size() > 2);
}

void TestCli::simulateReplacesAnExistingFileWhole() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("out.csv");
    QVERIFY(runStickslip({"simulate", "--t-end", "2", "--csv", csv}).exitCode == 0);
    const Run run = runStickslip({"simulate", "--t-end", "1", "--csv", csv});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(lines(readFile(csv)).size(), 1002);
    // A failed run leaves the previous file as it was.
    QCOMPARE(runStickslip({"simulate", "--t-end", "1", "--m", "-1", "--csv", csv}).exitCode, 2);
    QCOMPARE(lines(readFile(csv)).size(), 1002);
    QCOMPARE(directoryEntries(dir), QStringList{"out.csv"});
}

void TestCli::simulateWritesThroughASymbolicLink() {
    QTemporaryDir dir;
    const QString target = dir.filePath("target.csv");
    const QString link = dir.filePath("link.csv");
    QVERIFY(QFile::link(target, link));
    QCOMPARE(runStickslip({"simulate", "--t-end", "1", "--csv", link}).exitCode, 0);
    QVERIFY(QFileInfo(link).isSymLink());
    QCOMPARE(lines(readFile(target)).size(), 1002);
}

void TestCli::simulateWritesToADeviceInPlace() {
    // /dev/null must stay the device: no temporary file renamed over it.
    const Run run = runStickslip({"simulate", "--t-end", "1", "--csv", "/dev/null"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.isEmpty());
    struct stat status {};
    QCOMPARE(::stat("/dev/null", &status), 0);
    QVERIFY(S_ISCHR(status.st_mode));
}

void TestCli::simulateWriteFailureExitsOneWithOneLine() {
    if (!QFileInfo::exists("/dev/full")) QSKIP("no /dev/full on this system");
    const Run run = runStickslip({"simulate", "--t-end", "20", "--csv", "/dev/full"});
    QCOMPARE(run.exitCode, 1);
    QCOMPARE(lines(run.err).size(), 1);
    QVERIFY2(run.err.startsWith("stickslip: cannot write '/dev/full'"), run.err.constData());
}

void TestCli::mapJsonHasAllKeysAndTable4FixedPoint() {
    const Run run = runStickslip({"map", "--json"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.err.isEmpty(), run.err.constData());
    const QJsonObject root = parseObject(run.out);
    const QStringList keys = {"parameters", "points", "fit", "fit_fixed_point", "fixed_points", "wide_fixed_points",
                              "motion_fixed_points"};
    const QStringList rootKeys = root.keys();
    QCOMPARE(QSet<QString>(rootKeys.begin(), rootKeys.end()), QSet<QString>(keys.begin(), keys.end()));

    const QJsonObject parameters = root["parameters"].toObject();
    for (const QString& key : kModelParameterKeys) QVERIFY2(parameters.contains(key), qPrintable(key));
    QCOMPARE(parameters["model"].toString(), QString("stiction"));
    QCOMPARE(parameters["integrator"].toString(), QString("rk4"));
    QCOMPARE(parameters["b"].toDouble(), 0.0);

    const QJsonArray points = root["points"].toArray();
    QCOMPARE(points.size(), 36);
    QCOMPARE(points.first().toObject()["x"].toDouble(), 0.1);   // F_s / (4 K_p)
    QCOMPARE(points.last().toObject()["x"].toDouble(), 0.45);   // 9 F_s / (8 K_p)
    for (const QJsonValue& value : points) {
        const QJsonObject point = value.toObject();
        QVERIFY(point["x"].isDouble());
        QVERIFY(point["next"].isDouble() || (point["next"].isNull() && point.contains("returned")));
    }
    const QJsonObject fit = root["fit"].toObject();
    for (const char* key : {"a0", "a1", "a2", "max_residual"}) QVERIFY2(fit[key].isDouble(), key);

    const QJsonObject fixed = root["fit_fixed_point"].toObject();
    QVERIFY(fixed["x"].isDouble() && fixed["epsilon"].isDouble());
    const double x = fixed["x"].toDouble();
    QVERIFY2(std::abs(x - cli_test::kTable4B0FixedPoint) <=
                 cli_test::kTable4B0Epsilon + cli_test::kFixedPointSlack,
             qPrintable(QString("fit fixed point %1 m, paper 0.219 ± 0.006 m").arg(x)));

    const QJsonArray fixedPoints = root["fixed_points"].toArray();
    QVERIFY(!fixedPoints.isEmpty());
    for (const QJsonValue& value : fixedPoints) {
        const QJsonObject fp = value.toObject();
        QVERIFY(fp["x"].isDouble() && fp["slope"].isDouble() && fp["stable"].isBool());
    }
}

void TestCli::mapJsonHonoursRange() {
    const Run run = runStickslip({"map", "--json", "--from", "0.15", "--to", "0.3", "--points",
                                  "5", "--formulation", "ideal"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject root = parseObject(run.out);
    const QJsonArray points = root["points"].toArray();
    QCOMPARE(points.size(), 5);
    QCOMPARE(points.first().toObject()["x"].toDouble(), 0.15);
    QCOMPARE(points.last().toObject()["x"].toDouble(), 0.3);
    QCOMPARE(root["parameters"].toObject()["formulation"].toString(), QString("ideal"));
    QCOMPARE(root["parameters"].toObject()["integrator"].toString(), QString("exact"));
}

void TestCli::mapTextShowsFitAndFixedPoints() {
    const Run run = runStickslip({"map", "--points", "8", "--preset", "table4-b2"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.err.isEmpty());
    for (const char* text : {"x_i (m)", "x_{i+1} (m)", "a0 =", "Fixed point of the fit", " ± ",
                             "Fixed points of the map", "slope"})
        QVERIFY2(run.out.contains(text), text);
    QVERIFY(run.out.contains("b = 2 N"));
}

void TestCli::tablesMentionEveryPaperCase() {
    const Run run = runStickslip({"tables"}, cli_test::kTablesTimeoutMs);
    QVERIFY(run.finished);
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.err.isEmpty(), run.err.constData());
    for (const char* table : {"Table 1", "Table 3", "Table 4", "Table 5"})
        QVERIFY2(run.out.contains(table), table);
    for (const stickslip::PaperCase& c : stickslip::paperCases())
        QVERIFY2(run.out.contains(QByteArray::fromStdString(c.id)), c.id.c_str());
    for (const char* word : {"paper", "Karnopp band", "ideal", "a0 (m)", "± ε (m)"})
        QVERIFY2(run.out.contains(word), word);
}

void TestCli::tablesJsonHasEveryCaseAndBothFormulations() {
    const Run run = runStickslip({"tables", "--json"}, cli_test::kTablesTimeoutMs);
    QVERIFY(run.finished);
    QCOMPARE(run.exitCode, 0);
    const QJsonObject root = parseObject(run.out);
    QCOMPARE(root["table1"].toArray().size(), 3);
    const QJsonArray cases = root["cases"].toArray();
    QCOMPARE(cases.size(), static_cast<int>(stickslip::paperCases().size()));
    for (int i = 0; i < cases.size(); ++i) {
        const QJsonObject c = cases[i].toObject();
        const stickslip::PaperCase& paper = stickslip::paperCases()[static_cast<std::size_t>(i)];
        QCOMPARE(c["id"].toString().toStdString(), paper.id);
        QCOMPARE(c["paper"].toObject()["x"].toDouble(), paper.x);
        for (const char* formulation : {"karnopp", "ideal"}) {
            const QJsonObject r = c[formulation].toObject();
            for (const char* key : {"parameters", "points", "fit", "fit_fixed_point", "fixed_points"})
                QVERIFY2(r.contains(key), key);
            QCOMPARE(r["points"].toArray().size(), 36);
        }
        QCOMPARE(c["karnopp"].toObject()["parameters"].toObject()["formulation"].toString(),
                 QString("karnopp"));
        QCOMPARE(c["ideal"].toObject()["parameters"].toObject()["formulation"].toString(),
                 QString("ideal"));
    }
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
