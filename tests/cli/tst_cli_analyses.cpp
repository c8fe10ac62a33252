// The analysis commands of stickslip (cycle, sweep, atlas), run as real processes: bad input is
// one line on standard error, exit status 2 and nothing on standard output; good runs print JSON
// and CSV with the core's figures.
#include "cli_tolerances.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <cmath>

namespace {

struct Run {
    int exitCode = -1;
    bool finished = false;
    QByteArray out, err;
};

Run runStickslip(const QStringList& args) {
    QProcess process;
    process.start(QStringLiteral(STICKSLIP_EXE), args);
    Run run;
    if (!process.waitForStarted()) return run;
    process.closeWriteChannel();
    run.finished = process.waitForFinished(cli_test::kProcessTimeoutMs) && process.exitStatus() == QProcess::NormalExit;
    if (!run.finished) process.kill(), process.waitForFinished();
    run.exitCode = process.exitCode();
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

QJsonObject parseObject(const QByteArray& text) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError) qWarning() << "JSON:" << error.errorString();
    return doc.object();
}

}  // namespace

class TestCliAnalyses : public QObject {
    Q_OBJECT

private slots:
    void badInput_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("mentions");
        // cycle
        QTest::newRow("cycle: bad --ic") << QStringList{"cycle", "--ic", "0,0.2"} << "--ic";
        QTest::newRow("cycle: unknown option") << QStringList{"cycle", "--param", "b"} << "--param";
        QTest::newRow("cycle: bad model value") << QStringList{"cycle", "--fk", "9"} << "--fk";
        QTest::newRow("cycle: json takes no value") << QStringList{"cycle", "--json=1"} << "--json";
        // sweep
        QTest::newRow("sweep: unknown parameter") << QStringList{"sweep", "--param", "foo", "--from", "0", "--to", "1"} << "foo";
        QTest::newRow("sweep: not a model number") << QStringList{"sweep", "--param", "step", "--from", "0", "--to", "1"} << "step";
        QTest::newRow("sweep: no parameter") << QStringList{"sweep", "--from", "0", "--to", "1"} << "--param";
        QTest::newRow("sweep: empty range") << QStringList{"sweep", "--param", "b", "--from", "1", "--to", "1"} << "empty";
        QTest::newRow("sweep: no range") << QStringList{"sweep", "--param", "b"} << "--from";
        QTest::newRow("sweep: log through 0") << QStringList{"sweep", "--param", "b", "--from", "0", "--to", "1", "--log"} << "--log";
        QTest::newRow("sweep: too few points") << QStringList{"sweep", "--param", "b", "--from", "0", "--to", "1", "--points", "1"} << "--points";
        QTest::newRow("sweep: too many points") << QStringList{"sweep", "--param", "b", "--from", "0", "--to", "1", "--points", "20000"} << "--points";
        QTest::newRow("sweep: PD control") << QStringList{"sweep", "--param", "b", "--from", "0", "--to", "1", "--control", "pd"} << "PID";
        QTest::newRow("sweep: bad number") << QStringList{"sweep", "--param", "b", "--from", "x", "--to", "1"} << "--from";
        // atlas
        QTest::newRow("atlas: unknown parameter") << QStringList{"atlas", "--x", "gain"} << "gain";
        QTest::newRow("atlas: same axes") << QStringList{"atlas", "--x", "Ki", "--y", "ki"} << "different";
        QTest::newRow("atlas: empty range") << QStringList{"atlas", "--x-range", "5,5"} << "--x-range";
        QTest::newRow("atlas: reversed range") << QStringList{"atlas", "--y-range", "400,10"} << "--y-range";
        QTest::newRow("atlas: bad range") << QStringList{"atlas", "--x-range", "1;5"} << "--x-range";
        QTest::newRow("atlas: too many cells") << QStringList{"atlas", "--nx", "1000", "--ny", "1000"} << "too many";
        QTest::newRow("atlas: no cells") << QStringList{"atlas", "--nx", "0"} << "--nx";
        QTest::newRow("atlas: json and csv") << QStringList{"atlas", "--json", "--csv"} << "--csv";
        QTest::newRow("atlas: log through 0") << QStringList{"atlas", "--x", "b", "--x-range", "0,1", "--x-log"} << "--x-log";
    }
    void badInput() {
        QFETCH(QStringList, args);
        QFETCH(QString, mentions);
        const Run run = runStickslip(args);
        QVERIFY2(run.finished, "the process did not finish");
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.out.isEmpty(), run.out.constData());
        QVERIFY2(run.err.endsWith('\n') && run.err.count('\n') == 1,
                 ("expected exactly one line on standard error, got: " + run.err).constData());
        QVERIFY2(run.err.startsWith("stickslip: "), run.err.constData());
        QVERIFY2(run.err.contains(mentions.toUtf8()),
                 ("expected the line to mention '" + mentions.toUtf8() + "': " + run.err).constData());
    }

    // Table 4 (b = 0) cycles; the Karnopp band's cycle converges to the ideal one: physical.
    void cycleJson() {
        const Run run = runStickslip({"cycle", "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseObject(run.out);
        QCOMPARE(o["verdict"].toString(), QString("limit cycle"));
        const QJsonObject cycle = o["cycle"].toObject();
        QVERIFY(std::abs(cycle["amplitude"].toDouble() - cli_test::kTable4B0FixedPoint) <=
                cli_test::kTable4B0Epsilon + cli_test::kFixedPointSlack);
        QVERIFY(cycle["period"].toDouble() > 0);
        QVERIFY(std::abs(cycle["multiplier"].toDouble()) < 1.0);
        QCOMPARE(o["origin"].toObject()["verdict"].toString(), QString("physical"));
        QVERIFY(o["origin"].toObject()["sweep"].toArray().size() >= 2);
    }

    void cycleText() {
        const Run coulomb = runStickslip({"cycle", "--model", "coulomb", "--b", "2"});
        QCOMPARE(coulomb.exitCode, 0);
        QVERIFY2(coulomb.out.contains("the band's"), coulomb.out.constData());
        const Run unstable = runStickslip({"cycle", "--ki", "300", "--formulation", "ideal"});
        QCOMPARE(unstable.exitCode, 0);
        QVERIFY2(unstable.out.contains("Verdict: unstable"), unstable.out.constData());
    }

    void sweepJson() {
        const Run run = runStickslip({"sweep", "--param", "b", "--from", "0", "--to", "2", "--points", "5",
                                      "--formulation", "ideal", "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseObject(run.out);
        QCOMPARE(o["values"].toArray().size(), 5);
        const QJsonArray branches = o["branches"].toArray();
        QCOMPARE(branches.size(), 1);
        QCOMPARE(branches[0].toArray().size(), 5);
        for (const QJsonValue& v : branches[0].toArray()) QVERIFY(v.toObject()["stable"].toBool());
        QCOMPARE(o["orbit"].toArray().size(), 5);
        QCOMPARE(o["sweep"].toObject()["param"].toString(), QString("b"));
        QCOMPARE(o["folds"].toArray().size(), 0);  // one stable branch throughout
    }

    // The sweep that printed "none" at K_p = 10 .. 14 beside an orbit column showing
    // the cycle: every value with a returning orbit has its fixed point, K_p = 10 the paper's
    // cycle (x = 0.219 m, Table 4, b = 0); --json has the folds.
    void sweepKeepsEveryBranch() {
        const Run run = runStickslip({"sweep", "--integrator", "dopri5", "--param", "Kp", "--from", "5", "--to", "20",
                                      "--points", "16"});
        QCOMPARE(run.exitCode, 0);
        for (const QByteArray& line : run.out.split('\n')) {
            const QList<QByteArray> words = line.simplified().split(' ');
            if (words.size() < 2) continue;
            bool ok = false;
            const double kp = words[0].toDouble(&ok);
            if (!ok || kp < 10 || kp > 20) continue;
            QVERIFY2(!line.contains("none"), line.constData());
            if (kp == 10) QVERIFY2(line.contains("0.2258 (0.835, stable)"), line.constData());
        }
        const Run json = runStickslip({"sweep", "--integrator", "dopri5", "--param", "Kp", "--from", "5", "--to", "20",
                                       "--points", "16", "--json"});
        QCOMPARE(json.exitCode, 0);
        const QJsonObject o = parseObject(json.out);
        QVERIFY(o.contains("folds"));
        QVERIFY(o["folds"].isArray());
        QCOMPARE(o["values"].toArray().size(), 16);
    }

    void atlasCsv() {
        const Run run = runStickslip({"atlas", "--x", "kp", "--x-range", "5,10", "--nx", "2", "--y", "ki",
                                      "--y-range", "100,300", "--ny", "2", "--csv"});
        QCOMPARE(run.exitCode, 0);
        const QList<QByteArray> rows = run.out.trimmed().split('\n');
        QCOMPARE(rows.size(), 5);
        QCOMPARE(rows[0], QByteArray("ix,iy,kp,ki,kind,amplitude,period,band,motion,attractors,fixed_points,"
                                     "smallest_cycle,largest_cycle"));
        QVERIFY2(rows[2].startsWith("1,0,10,100,limit cycle,"), rows[2].constData());
        QVERIFY2(rows[4].startsWith("1,1,10,300,unstable,"), rows[4].constData());
    }

    // Issue cases: the map finds fixed points outside the paper's window; the report is the
    // motion's; no alpha crashes it; a multistable cell is a class of its own.
    void mapFindsFixedPointsBelowThePapersWindow() {
        const Run run = runStickslip({"map", "--model", "exponential", "--kp", "26.2", "--integrator", "dopri5", "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseObject(run.out);
        bool found = false;
        for (const QJsonValue& v : o["wide_fixed_points"].toObject()["fixed_points"].toArray()) {
            const QJsonObject fp = v.toObject();
            if (fp["stable"].toBool() && std::abs(fp["x"].toDouble() - 0.0342) < 5e-4) found = true;
        }
        QVERIFY2(found, "expected the stable fixed point 0.0342 m below the paper's window [0.038, 0.17] m");
    }

    void cycleIsTheMotion() {
        const Run run = runStickslip({"cycle", "--integrator", "dopri5", "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseObject(run.out);
        QCOMPARE(o["verdict"].toString(), QString("limit cycle"));
        const QJsonObject cycle = o["cycle"].toObject();
        QVERIFY2(std::abs(cycle["amplitude"].toDouble() - 0.23071) < 2e-5, "expected the motion's 0.23071 m");
        QVERIFY(std::abs(cycle["stick_x_negative"].toDouble() + cycle["stick_x_positive"].toDouble()) < 1e-6);
        QVERIFY(o["attractors"].isObject());
        QCOMPARE(o["origin"].toObject()["verdict"].toString(), QString("physical"));
    }

    void cycleTinyAlpha() {
        for (const char* alpha : {"1e-7", "1e-9"}) {
            const Run run = runStickslip({"cycle", "--alpha", alpha});
            QCOMPARE(run.exitCode, 0);
            QVERIFY2(run.out.contains("Verdict:"), run.out.constData());
        }
    }

    // A very small fixed step is a shorter budget, not an error (t-end / step at most 2e7).
    void cycleSmallStep() {
        const Run run = runStickslip({"cycle", "--step", "1e-6"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.contains("Verdict:"), run.err.constData());
        QVERIFY2(!run.err.contains("out of range"), run.err.constData());
    }

    void atlasMultistableCell() {
        const Run run = runStickslip({"atlas", "--formulation", "ideal", "--b", "0", "--x", "kp", "--x-range", "40,41",
                                      "--nx", "1", "--y", "ki", "--y-range", "10,11", "--ny", "1", "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseObject(run.out);
        const QJsonObject cell = o["cells"].toArray()[0].toObject();
        QCOMPARE(cell["kind"].toString(), QString("multistable"));
        QCOMPARE(cell["motion"].toString(), QString("settles"));
        QVERIFY(cell["attractors"].toInt() >= 2);
        QVERIFY(o["initial_state"].isArray());
    }

    void atlasJson() {
        const Run run = runStickslip({"atlas", "--nx", "4", "--ny", "3", "--formulation", "ideal", "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseObject(run.out);
        QCOMPARE(o["cells"].toArray().size(), 12);
        QCOMPARE(o["x"].toObject()["param"].toString(), QString("kp"));
        const QJsonArray rh = o["routh_hurwitz"].toArray();
        QCOMPARE(rh.size(), 1);
        for (const QJsonValue& pt : rh[0].toArray()) {
            const QJsonArray xy = pt.toArray();
            QVERIFY(std::abs(xy[1].toDouble() - 10.0 * xy[0].toDouble()) <= 1e-9 * xy[1].toDouble());
        }
    }
};

QTEST_GUILESS_MAIN(TestCliAnalyses)
#include "tst_cli_analyses.moc"
