// The parameter table: complete (every Parameters field has a row), each row sets its own field,
// defaults are Table 2, ranges hold the defaults, applicability as the paper's models say.
#include "core/parameter_table.h"

#include <QRegularExpression>
#include <QSet>
#include <QTest>

#include <cstring>
#include <limits>
#include <type_traits>

using namespace stickslip;

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// A Parameters whose every byte is `pattern`: every field differs from Table 2 without naming
// the fields (the enums get out-of-range values, which only operator== looks at).
Parameters filled(unsigned char pattern) {
    static_assert(std::is_trivially_copyable_v<Parameters>);
    Parameters p;
    std::memset(static_cast<void*>(&p), pattern, sizeof p);
    return p;
}

}  // namespace

class TestParameterTable : public QObject {
    Q_OBJECT
private slots:
    // Copying every row (number and choice) from a fully perturbed Parameters onto Table 2 must
    // give back the perturbed one: a field without a row keeps its default, and operator== (which
    // cannot forget a field, see core/parameters.cpp) tells.
    void everyParametersFieldHasARow() {
        const Parameters source = filled(0x5A);
        Parameters copy;
        SimulationOptions unusedA, unusedB;
        for (const ParameterRow& row : parameterRows())
            if (row.parameter) row.set(copy, unusedA, row.value(source, unusedB));
        for (const ChoiceRow& row : choiceRows())
            if (!row.ofSimulation) row.assign(copy, unusedA, row.get(source, unusedB));
        QVERIFY2(copy == source,
                 "expected every field of Parameters to be set by some row of the parameter "
                 "table (a field was added without a row?)");
    }

    // Each row changes exactly what operator== sees, and nothing else breaks equality.
    void eachRowSetsAField_data() {
        QTest::addColumn<QString>("key");
        for (const ParameterRow& row : parameterRows()) QTest::newRow(row.key.data()) << qs(row.key);
    }
    void eachRowSetsAField() {
        QFETCH(QString, key);
        const ParameterRow* row = findParameterRow(key.toStdString());
        QVERIFY(row);
        QVERIFY2((row->parameter != nullptr) != (row->simulation != nullptr),
                 "expected exactly one field pointer per row");
        Parameters p;
        SimulationOptions o;
        row->set(p, o, row->value(p, o) * 1.5 + 0.25);
        const bool changed = row->parameter ? p != Parameters{} : o != SimulationOptions{};
        QVERIFY2(changed, qPrintable(QStringLiteral("expected setting %1 to change the struct").arg(key)));
        QVERIFY2(row->parameter ? o == SimulationOptions{} : p == Parameters{},
                 qPrintable(QStringLiteral("expected %1 to change only its own struct").arg(key)));
        row->set(p, o, row->defaultValue());
        QVERIFY2(p == Parameters{} && o == SimulationOptions{},
                 qPrintable(QStringLiteral("expected %1 back at its default to restore equality").arg(key)));
    }

    void choiceRowsSetTheirSetting() {
        for (const ChoiceRow& row : choiceRows()) {
            QVERIFY2(row.choices.size() >= 2, row.key.data());
            for (const Choice& c : row.choices) {
                Parameters p;
                SimulationOptions o;
                row.assign(p, o, c.value);
                QCOMPARE(row.get(p, o), c.value);
                QVERIFY(row.find(c.name) == &c);
                QVERIFY(row.current(p, o) == &c);
                const bool isDefault = row.get(Parameters{}, SimulationOptions{}) == c.value;
                const bool same = p == Parameters{} && o == SimulationOptions{};
                QVERIFY2(same == isDefault,
                         qPrintable(QStringLiteral("expected %1 = %2 to change the model iff it is "
                                                   "not the default")
                                        .arg(qs(row.key), qs(c.name))));
            }
            QVERIFY(!row.find("no-such-choice"));
        }
    }

    // Table 2 of the paper: m = 1 kg, F_s = 4 N, F_k = 2 N, K_p = K_d = 10, K_i = 100,
    // alpha = 0.001 m/s (b = 0 and v0 = 0.1 m/s are the model notes' defaults).
    void defaultsAreTable2_data() {
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("expected");
        QTest::newRow("m") << "m" << 1.0;
        QTest::newRow("Fs") << "Fs" << 4.0;
        QTest::newRow("Fk") << "Fk" << 2.0;
        QTest::newRow("b") << "b" << 0.0;
        QTest::newRow("v0") << "v0" << 0.1;
        QTest::newRow("alpha") << "alpha" << 1e-3;
        QTest::newRow("Kp") << "Kp" << 10.0;
        QTest::newRow("Ki") << "Ki" << 100.0;
        QTest::newRow("Kd") << "Kd" << 10.0;
    }
    void defaultsAreTable2() {
        QFETCH(QString, key);
        QFETCH(double, expected);
        const ParameterRow* row = findParameterRow(key.toStdString());
        QVERIFY(row);
        QCOMPARE(row->defaultValue(), expected);
    }

    void rowsAreWellFormed() {
        QSet<QString> keys, options;
        const QRegularExpression equation(QStringLiteral("eqs?\\. \\(?\\d+"));
        for (const ParameterRow& row : parameterRows()) {
            const QString key = qs(row.key);
            QVERIFY2(!keys.contains(key), qPrintable("duplicate key " + key));
            QVERIFY2(!options.contains(qs(row.option)), qPrintable("duplicate option " + key));
            keys << key;
            options << qs(row.option);
            QVERIFY2(row.min < row.max, qPrintable(key + ": expected min < max"));
            QVERIFY2(row.defaultValue() >= row.min && row.defaultValue() <= row.max,
                     qPrintable(key + ": expected the default inside the range"));
            if (row.scale == Scale::Logarithmic)
                QVERIFY2(row.min > 0, qPrintable(key + ": a logarithmic range must start above 0"));
            QVERIFY2(!row.symbol.empty() && !row.richSymbol.empty() && !row.label.empty() &&
                         !row.description.empty(),
                     qPrintable(key + ": expected symbol, rich symbol, label and description"));
            QVERIFY2(equation.match(qs(row.tooltip)).hasMatch(),
                     qPrintable(key + ": expected the tooltip to name an equation, got: " +
                                qs(row.tooltip)));
            QVERIFY(findParameterRowByOption(row.option) == &row);
        }
        for (const ChoiceRow& row : choiceRows()) {
            QVERIFY2(!keys.contains(qs(row.key)), row.key.data());
            QVERIFY2(!options.contains(qs(row.option)), row.option.data());
            keys << qs(row.key);
            options << qs(row.option);
            QVERIFY(findChoiceRowByOption(row.option) == &row);
        }
    }

    // F_k not for Coulomb, v0 only exponential, K_i only PID, alpha only the Karnopp band.
    void applicability_data() {
        QTest::addColumn<QString>("key");
        QTest::addColumn<int>("law");
        QTest::addColumn<int>("control");
        QTest::addColumn<int>("formulation");
        QTest::addColumn<bool>("applies");
        const int coulomb = int(SlipLaw::Coulomb), stiction = int(SlipLaw::Stiction),
                  exponential = int(SlipLaw::Exponential);
        const int pid = int(Control::PID), pd = int(Control::PD);
        const int band = int(Formulation::KarnoppBand), ideal = int(Formulation::Ideal);
        QTest::newRow("Fk coulomb") << "Fk" << coulomb << pid << band << false;
        QTest::newRow("Fk stiction") << "Fk" << stiction << pid << band << true;
        QTest::newRow("v0 stiction") << "v0" << stiction << pid << band << false;
        QTest::newRow("v0 exponential") << "v0" << exponential << pid << band << true;
        QTest::newRow("Ki PD") << "Ki" << stiction << pd << band << false;
        QTest::newRow("Ki PID") << "Ki" << stiction << pid << band << true;
        QTest::newRow("alpha ideal") << "alpha" << stiction << pid << ideal << false;
        QTest::newRow("alpha band") << "alpha" << stiction << pid << band << true;
        QTest::newRow("Fs everywhere") << "Fs" << coulomb << pd << ideal << true;
        QTest::newRow("Kd everywhere") << "Kd" << exponential << pd << ideal << true;
    }
    void applicability() {
        QFETCH(QString, key);
        QFETCH(int, law);
        QFETCH(int, control);
        QFETCH(int, formulation);
        QFETCH(bool, applies);
        Parameters p;
        p.law = SlipLaw(law);
        p.control = Control(control);
        p.formulation = Formulation(formulation);
        const ParameterRow* row = findParameterRow(key.toStdString());
        QVERIFY(row);
        QCOMPARE(row->applies(p), applies);
        // The summary lists exactly the rows that apply.
        bool listed = false;
        for (const SummaryItem& item : parameterSummary(p)) listed = listed || item.row == row;
        QCOMPARE(listed, applies && row->parameter != nullptr);
    }

    // core validate()'s names map to the options that set them.
    void optionsForValidationNames() {
        QCOMPARE(QString::fromStdString(optionForParameter("Fk")), QStringLiteral("fk"));
        QCOMPARE(QString::fromStdString(optionForParameter("Kp")), QStringLiteral("kp"));
        QCOMPARE(QString::fromStdString(optionForParameter("t-end")), QStringLiteral("t-end"));
        QCOMPARE(QString::fromStdString(optionForParameter("step")), QStringLiteral("step"));
        QCOMPARE(QString::fromStdString(optionForParameter("integrator")), QStringLiteral("integrator"));
        QCOMPARE(QString::fromStdString(optionForParameter("rtol")), QString());
        // Every number row's validation name is its key: a non-finite value names the row.
        for (const ParameterRow& row : parameterRows()) {
            if (!row.parameter) continue;
            Parameters p;
            p.*row.parameter = std::numeric_limits<double>::infinity();
            const auto e = validate(p);
            QVERIFY2(e && e->parameter == row.key,
                     qPrintable(QStringLiteral("expected validate() to name %1").arg(qs(row.key))));
        }
    }
};

QTEST_GUILESS_MAIN(TestParameterTable)
#include "tst_parameter_table.moc"
