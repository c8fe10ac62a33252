// The command line's number handling: the fast 10-digit CSV formatting against printf("%.10g"),
// the round-trip JSON formatting, and the strict parsing of option values.
#include "cli_tolerances.h"

#include "option_values.h"
#include "number_format.h"

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

using namespace stickslip::cli;

namespace {

std::string g10(double v) {
    char buffer[kMaxNumberChars + 16];
    return std::string(buffer, formatShortG10(buffer, v));
}

std::string printfG10(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    return buffer;
}

}  // namespace

class TestNumberFormat : public QObject {
    Q_OBJECT

private slots:
    void tenDigitsMatchPrintf_data();
    void tenDigitsMatchPrintf();
    void tenDigitsOnRandomValuesStayWithinHalfAUnit();
    void roundTripReadsBackExactly_data();
    void roundTripReadsBackExactly();
    void strictNumbers_data();
    void strictNumbers();
};

void TestNumberFormat::tenDigitsMatchPrintf_data() {
    QTest::addColumn<double>("value");
    const double inf = std::numeric_limits<double>::infinity();
    const std::pair<const char*, double> rows[] = {
        {"zero", 0.0},
        {"negative zero", -0.0},
        {"one", 1.0},
        {"minus two", -2.0},
        {"0.1", 0.1},
        {"0.3 from 0.1+0.2", 0.1 + 0.2},
        {"sample time 19.9999", 199999 * 1e-4},
        {"rounds up to 10", 9.99999999995},
        {"stays below 10", 9.9999999994},
        {"1e9 fixed", 1e9},
        {"9999999999 fixed", 9999999999.0},
        {"1e10 scientific", 1e10},
        {"0.0001 fixed", 1e-4},
        {"0.00009 scientific", 9e-5},
        {"1.234e-05", 1.234e-5},
        {"large 1e25", 1e25},
        {"huge 1e300 (library path)", 1e300},
        {"tiny 1e-300 (library path)", 1e-300},
        {"subnormal", 5e-324},
        {"largest double", std::numeric_limits<double>::max()},
        {"pi", 3.14159265358979323846},
        {"-e", -2.71828182845904523536},
        {"infinity", inf},
        {"minus infinity", -inf},
    };
    for (const auto& [name, value] : rows) QTest::newRow(name) << value;
}

void TestNumberFormat::tenDigitsMatchPrintf() {
    QFETCH(double, value);
    QCOMPARE(g10(value), printfG10(value));
}

void TestNumberFormat::tenDigitsOnRandomValuesStayWithinHalfAUnit() {
    std::mt19937_64 random(20240601);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-20, 20);
    int differentFromPrintf = 0;
    for (int i = 0; i < 200000; ++i) {
        const double v = unit(random) * std::pow(10.0, exponent(random));
        const std::string text = g10(v);
        if (text != printfG10(v)) ++differentFromPrintf;
        const double back = std::strtod(text.c_str(), nullptr);
        QVERIFY2(std::abs(back - v) <= cli_test::kTenDigitRelativeError * std::abs(v),
                 (text + " for " + std::to_string(v)).c_str());
    }
    // Only values within ~1e-6 of a rounding tie in the 10th digit may differ from printf.
    QVERIFY2(differentFromPrintf < 20, std::to_string(differentFromPrintf).c_str());
}

void TestNumberFormat::roundTripReadsBackExactly_data() {
    QTest::addColumn<double>("value");
    QTest::newRow("0.1") << 0.1;
    QTest::newRow("0.1+0.2") << 0.1 + 0.2;
    QTest::newRow("1/3") << 1.0 / 3.0;
    QTest::newRow("-1e-300") << -1e-300;
    QTest::newRow("max") << std::numeric_limits<double>::max();
}

void TestNumberFormat::roundTripReadsBackExactly() {
    QFETCH(double, value);
    const std::string text = roundTrip(value);
    QCOMPARE(std::strtod(text.c_str(), nullptr), value);
}

void TestNumberFormat::strictNumbers_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("accepted");
    QTest::addColumn<double>("value");
    QTest::newRow("integer") << "4" << true << 4.0;
    QTest::newRow("decimal") << "0.001" << true << 0.001;
    QTest::newRow("exponent") << "1e-4" << true << 1e-4;
    QTest::newRow("leading plus") << "+2.5" << true << 2.5;
    QTest::newRow("negative") << "-0.2" << true << -0.2;
    QTest::newRow("trailing garbage") << "1.0x" << false << 0.0;
    QTest::newRow("two points") << "1.0.0" << false << 0.0;
    QTest::newRow("leading space") << " 1" << false << 0.0;
    QTest::newRow("trailing space") << "1 " << false << 0.0;
    QTest::newRow("empty") << "" << false << 0.0;
    QTest::newRow("plus minus") << "+-1" << false << 0.0;
    QTest::newRow("double plus") << "++1" << false << 0.0;
    QTest::newRow("nan") << "nan" << false << 0.0;
    QTest::newRow("inf") << "inf" << false << 0.0;
    QTest::newRow("-infinity") << "-infinity" << false << 0.0;
    QTest::newRow("overflow") << "1e999" << false << 0.0;
    QTest::newRow("hex") << "0x10" << false << 0.0;
}

void TestNumberFormat::strictNumbers() {
    QFETCH(QString, text);
    QFETCH(bool, accepted);
    QFETCH(double, value);
    const std::string utf8 = text.toStdString();
    const std::optional<double> parsed = toFiniteDouble(utf8);
    QCOMPARE(parsed.has_value(), accepted);
    if (accepted) QCOMPARE(*parsed, value);
}

QTEST_GUILESS_MAIN(TestNumberFormat)
#include "tst_cli_number_format.moc"
