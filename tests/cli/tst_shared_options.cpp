// The model options of stickslip and stickslip-explorer: one parser (app/common/model_options.h).
// Both executables are run with the same bad values and must say the same one line, exit 2; the
// parser itself is checked for presets, overrides and what a map takes from them.
#include "model_options.h"
#include "usage_error.h"

#include "core/parameter_table.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace stickslip;

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

struct Outcome {
    int exitCode = -1;
    QString message;  // stderr without "<program>: " and the newline
    int lines = 0;
};

Outcome run(const QString& program, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    p.start(program, args);
    Outcome o;
    if (!p.waitForFinished(60000)) return o;
    o.exitCode = p.exitCode();
    const QString err = QString::fromUtf8(p.readAllStandardError());
    o.lines = int(err.count(QLatin1Char('\n')));
    QString line = err.trimmed();
    const int colon = line.indexOf(QStringLiteral(": "));
    o.message = colon >= 0 ? line.mid(colon + 2) : line;
    return o;
}

cli::ModelSetup read(const std::vector<cli::Option>& options) { return cli::readModelOptions(options); }

}  // namespace

class TestSharedOptions : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void sameMessageFromBothCommandLines_data() {
        QTest::addColumn<QStringList>("args");
        // Every number row of the table, four ways to be no number.
        for (const ParameterRow& row : parameterRows()) {
            const QString option = QStringLiteral("--") + qs(row.option);
            for (const char* bad : {"abc", "1.0x", "nan", "1e999"})
                QTest::newRow(qPrintable(option + QLatin1Char(' ') + QLatin1String(bad)))
                    << QStringList{option, QString::fromLatin1(bad)};
        }
        // Every choice row, an unknown value.
        for (const ChoiceRow& row : choiceRows()) {
            const QString option = QStringLiteral("--") + qs(row.option);
            QTest::newRow(qPrintable(option + QStringLiteral(" bogus")))
                << QStringList{option, QStringLiteral("bogus")};
        }
        // Values core rejects.
        QTest::newRow("--m 0") << QStringList{"--m", "0"};
        QTest::newRow("--fk 5") << QStringList{"--fk", "5"};
        QTest::newRow("--b -1") << QStringList{"--b", "-1"};
        QTest::newRow("--ki -100") << QStringList{"--ki", "-100"};
        QTest::newRow("--alpha 0") << QStringList{"--alpha", "0"};
        QTest::newRow("--v0 0 exponential") << QStringList{"--model", "exponential", "--v0", "0"};
        QTest::newRow("--step 0") << QStringList{"--step", "0"};
        QTest::newRow("--t-end -1") << QStringList{"--t-end", "-1"};
        QTest::newRow("too many samples") << QStringList{"--step", "1e-6", "--t-end", "100"};
        QTest::newRow("rk4 ideal") << QStringList{"--formulation", "ideal", "--integrator", "rk4"};
        QTest::newRow("exact exponential")
            << QStringList{"--model", "exponential", "--formulation", "ideal", "--integrator", "exact"};
        QTest::newRow("--preset nope") << QStringList{"--preset", "nope"};
        QTest::newRow("--ic 0,0.2") << QStringList{"--ic", "0,0.2"};
        QTest::newRow("--ic a,b,c") << QStringList{"--ic", "a,b,c"};
        QTest::newRow("preset then bad fk") << QStringList{"--preset", "table4-b2", "--fk", "9"};
    }
    void sameMessageFromBothCommandLines() {
        QFETCH(QStringList, args);
        const Outcome cli = run(QStringLiteral(STICKSLIP_EXE),
                                QStringList{"simulate", "--csv", dir_.filePath("out.csv")} + args);
        const Outcome window =
            run(QStringLiteral(STICKSLIP_EXPLORER_EXE),
                QStringList{"--export", dir_.filePath("out.png"), "--view", "phase-xv"} + args);
        QCOMPARE(cli.exitCode, 2);
        QCOMPARE(window.exitCode, 2);
        QCOMPARE(cli.lines, 1);
        QCOMPARE(window.lines, 1);
        QVERIFY2(!cli.message.isEmpty(), "expected a message");
        QCOMPARE(window.message, cli.message);
    }

    void presetThenOptions() {
        const cli::ModelSetup s = read({{"kp", "3"}, {"preset", "fig4-pd"}, {"t-end", "2"}});
        QVERIFY(s.preset && s.preset->name == "fig4-pd");
        QCOMPARE(s.parameters.control, Control::PD);  // from the preset
        QCOMPARE(s.parameters.Kd, 0.5);                // from the preset
        QCOMPARE(s.parameters.Kp, 3.0);                // the option wins, wherever --preset is
        QCOMPARE(s.simulation.tEnd, 2.0);
        QVERIFY(s.initialState && *s.initialState == State(0.0, 3.0, 0.0));
    }

    // A map starts from its own simulation defaults and takes only what was given.
    void mapTakesOnlyGivenSimulation() {
        SimulationOptions map;
        map.step = 0.123;
        map.tEnd = 77.0;
        read({{"t-end", "5"}}).applyGivenSimulation(map);
        QCOMPARE(map.step, 0.123);
        QCOMPARE(map.tEnd, 5.0);  // given: taken (the map command does not accept it at all)
        SimulationOptions other;
        other.step = 0.123;
        read({{"step", "0.002"}, {"integrator", "dopri5"}}).applyGivenSimulation(other);
        QCOMPARE(other.step, 0.002);
        QCOMPARE(other.integrator, Integrator::DormandPrince);
        SimulationOptions untouched;
        untouched.step = 0.123;
        read({{"m", "2"}}).applyGivenSimulation(untouched);
        QCOMPARE(untouched.step, 0.123);
    }

    void validationNamesTheOption() {
        Parameters p;
        p.Fk = 5.0;
        try {
            cli::requireValid(p);
            QFAIL("expected a UsageError for F_k > F_s");
        } catch (const cli::UsageError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).startsWith(QStringLiteral("--fk: Fk = 5")), e.what());
        }
    }

private:
    QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestSharedOptions)
#include "tst_shared_options.moc"
