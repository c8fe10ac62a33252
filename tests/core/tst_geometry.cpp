// The paper's static statements: slip laws (eqs. 6, 7, 11), the sticking force (eq. 4),
// equilibrium sets (eqs. 8, 9), the sticking band (eq. 10), regions P/N, and the linear loop.
#include "tolerances.h"

#include "core/cobweb.h"
#include "core/friction.h"
#include "core/geometry.h"
#include "core/linear_analysis.h"
#include "core/simulation.h"

#include <QTest>

using namespace stickslip;

class TestGeometry : public QObject {
    Q_OBJECT
private slots:
    // A cobweb that starts off the computed points iterates the quadratic fit, and only near the
    // range it was fitted on: a growing fit (here x -> 0.02 + 1.05 x + 0.5 x^2 on [0.1, 0.5]) once
    // reached 1.8e183 m in 60 steps and took the map's axes with it.
    void cobwebOnTheFitStaysNearItsRange() {
        MapResult map;
        map.options.from = 0.1;
        map.options.to = 0.5;
        map.fit.a0 = 0.02;
        map.fit.a1 = 1.05;
        map.fit.a2 = 0.5;
        map.fit.valid = true;
        const Cobweb web = cobweb(map, 0.52);
        QVERIFY2(!web.onPoints, "no points: the cobweb iterates the fit");
        QVERIFY2(web.steps >= 1 && web.steps < CobwebOptions{}.maxSteps,
                 qPrintable(QStringLiteral("expected a few steps, then a stop; got %1").arg(web.steps)));
        const double reach = CobwebOptions{}.fitReach * (map.options.to - map.options.from);
        for (const auto& [xi, next] : web.path)
            QVERIFY2(xi >= map.options.from - reach && xi <= map.options.to + reach &&
                         next >= map.options.from - reach && next <= map.options.to + reach,
                     qPrintable(QStringLiteral("cobweb vertex (%1, %2) beyond [%3, %4]")
                                    .arg(xi).arg(next).arg(map.options.from - reach).arg(map.options.to + reach)));
        // A contracting fit is followed to its fixed point as before.
        map.fit.a0 = 0.15;
        map.fit.a1 = 0.5;
        map.fit.a2 = 0.0;
        const Cobweb settles = cobweb(map, 0.6);
        QVERIFY(settles.steps > 5);
        QVERIFY2(std::abs(settles.path.back().second - 0.3) < 1e-3,
                 qPrintable(QStringLiteral("expected the fit's fixed point 0.3, got %1").arg(settles.path.back().second)));
    }

    void slipLawsAtTable2() {
        Parameters p;
        p.b = 1.0;
        p.law = SlipLaw::Coulomb;
        EXPECT_NEAR_MSG("Coulomb F(0.5)", slipForce(p, 0.5), 4.0 + 0.5, 1e-15);
        p.law = SlipLaw::Stiction;
        EXPECT_NEAR_MSG("stiction F(0.5)", slipForce(p, 0.5), 2.0 + 0.5, 1e-15);
        EXPECT_NEAR_MSG("stiction F(-0.5) (odd)", slipForce(p, -0.5), -2.5, 1e-15);
        p.law = SlipLaw::Exponential;
        EXPECT_NEAR_MSG("exponential F(v0)", slipForce(p, 0.1), 2.0 + 2.0 * std::exp(-1.0) + 0.1, 1e-15);
        EXPECT_NEAR_MSG("exponential F(0+) = F_s", slipForcePositive(p, 0.0), 4.0, 1e-15);
    }

    void stickForceSaturates() {  // eq. (4)
        EXPECT_NEAR_MSG("F_stick(1)", stickForce(1.0, 4.0), 1.0, 0);
        EXPECT_NEAR_MSG("F_stick(9)", stickForce(9.0, 4.0), 4.0, 0);
        EXPECT_NEAR_MSG("F_stick(-9)", stickForce(-9.0, 4.0), -4.0, 0);
    }

    void lawsAreDissipative_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("b");
        for (int law = 0; law < 3; ++law)
            for (double b : {0.0, 2.0})
                QTest::newRow((std::string(name(SlipLaw(law))) + " b=" + std::to_string(int(b))).c_str())
                    << law << b;
    }
    void lawsAreDissipative() {  // eq. (6)
        QFETCH(int, law);
        QFETCH(double, b);
        Parameters p;
        p.law = SlipLaw(law);
        p.b = b;
        QVERIFY(isDissipative(p));
    }

    void setUClassification() {  // eq. (11)
        Parameters p;
        p.law = SlipLaw::Coulomb;
        QVERIFY2(!setUVerdict(p).inU, "Coulomb is not in U");
        p.law = SlipLaw::Stiction;
        QVERIFY2(setUVerdict(p).inU, "stiction (F_k < F_s) is in U");
        p.Fk = p.Fs;
        QVERIFY2(!setUVerdict(p).inU, "stiction with F_k = F_s is Coulomb-like, not in U");
        p.law = SlipLaw::Exponential;
        p.Fk = 2.0;
        p.b = 1.0;
        const SetUVerdict e = setUVerdict(p);
        QVERIFY2(e.inU, "exponential with b < (F_s - F_k)/v0 is in U");
        // v*: where 2 + 2 exp(-v/0.1) + v = 4 again.
        EXPECT_NEAR_MSG("v* (m/s)", 2.0 + 2.0 * std::exp(-e.vStar / 0.1) + e.vStar, 4.0, 1e-9);
        p.b = 25.0;  // slope at 0+ is b - (F_s - F_k)/v0 = 5 > 0
        QVERIFY2(!setUVerdict(p).inU, "exponential with strong viscous damping is not in U");
    }

    void equilibriumSets() {
        Parameters p;
        EXPECT_NEAR_MSG("x_H = F_s/K_p (eq. 8)", equilibriumSetPD(p).hi, 0.4, 1e-15);
        EXPECT_NEAR_MSG("x_L", equilibriumSetPD(p).lo, -0.4, 1e-15);
        EXPECT_NEAR_MSG("y_H = F_s/K_i (eq. 9)", equilibriumSetPID(p).hi, 0.04, 1e-15);
        EXPECT_NEAR_MSG("y_L", equilibriumSetPID(p).lo, -0.04, 1e-15);
    }

    void stickingBandAndRegions() {  // eq. (10)
        Parameters p;
        QVERIFY(inStickingBand(p, 0.0, 0.3));   // y + 0.1 x = 0.03 <= 0.04
        QVERIFY(!inStickingBand(p, 0.02, 0.3)); // 0.05
        QCOMPARE(classify(p, State(0.0, 0.3, 0.0)), Region::S1);
        QCOMPARE(classify(p, State(0.0, -0.3, 0.0)), Region::S2);
        QCOMPARE(classify(p, State(0.01, 0.0, 0.0)), Region::EquilibriumPID);
        QCOMPARE(classify(p, State(0.02, 0.3, 0.0)), Region::N);   // N1: above the band
        QCOMPARE(classify(p, State(-0.02, -0.3, 0.0)), Region::P); // P1
        QCOMPARE(classify(p, State(0.0, 0.0, 0.1)), Region::P);
        QCOMPARE(classify(p, State(0.0, 0.0, -0.1)), Region::N);
        QVERIFY(std::isinf(breakFreeTime(p, State(0.01, 0.0, 0.0))));
    }

    // t_sf against the engines: the ideal stick phase ends (BreakFree) at t_sf, where |u| = F_s;
    // RK4 on the Karnopp band, started at v = 0 (held exactly while stuck), breaks free in the
    // step that contains t_sf. Neither reads breakFreeTime() to decide when.
    void breakFreeTimeEndsTheSimulatedStick_data() {
        QTest::addColumn<double>("y0");
        QTest::addColumn<double>("x0");
        QTest::newRow("S1, low in the band") << -0.05 << 0.2;
        QTest::newRow("S1, near its edge") << 0.035 << 0.03;
        QTest::newRow("S2, high in the band") << 0.05 << -0.25;
        QTest::newRow("S2, centre line") << 0.01 << -0.1;
    }
    void breakFreeTimeEndsTheSimulatedStick() {
        QFETCH(double, y0);
        QFETCH(double, x0);
        Parameters p;
        const State z0(y0, x0, 0.0);
        QCOMPARE(classify(p, z0), x0 > 0 ? Region::S1 : Region::S2);
        const double tsf = breakFreeTime(p, z0);
        QVERIFY2(tsf > 0 && tsf < 2.0, "breaks free within the run");

        p.formulation = Formulation::Ideal;
        SimulationOptions o;
        o.tEnd = tsf + 0.1;
        const Trajectory ideal = simulate(p, z0, o);
        QVERIFY2(!ideal.events.empty(), "the ideal run breaks free");
        const Event& e = ideal.events.front();
        QCOMPARE(QString::fromStdString(std::string(name(e.kind))), QString("breakfree"));
        EXPECT_NEAR_MSG("ideal break-free time (s)", e.t, tsf, tolerance::closedForm);
        EXPECT_NEAR_MSG("|u| at the ideal break-free (N)", std::abs(p.controlForce(e.z)), p.Fs,
                        tolerance::closedForm * p.Ki * std::abs(x0));
        EXPECT_NEAR_MSG("y at the ideal break-free (m s)", e.z[0], y0 + x0 * tsf,
                        tolerance::closedForm);

        p.formulation = Formulation::KarnoppBand;
        o.integrator = Integrator::RK4;
        o.step = 1e-5;
        const Trajectory rk4 = simulate(p, z0, o);
        QVERIFY2(!rk4.events.empty(), "the RK4 run breaks free");
        const Event& r = rk4.events.front();
        QCOMPARE(QString::fromStdString(std::string(name(r.kind))), QString("breakfree"));
        EXPECT_TRUE_MSG(r.t - o.step < tsf + tolerance::closedForm &&
                            tsf <= r.t + tolerance::closedForm,
                        "RK4 (h = 1e-5) breaks free at t = " + std::to_string(r.t) +
                            " s, expected the step that contains t_sf = " + std::to_string(tsf) +
                            " s");
    }

    // Eq. (7) continued past v = 0: positive(v) for v < 0 is F(0) + F'(0+) v, finite however small
    // v_0 is, and meets the law's branch with its value and slope at 0.
    void slipLawContinuesLinearlyBelowZero_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("v0");
        QTest::newRow("coulomb") << int(SlipLaw::Coulomb) << 0.1;
        QTest::newRow("stiction") << int(SlipLaw::Stiction) << 0.1;
        QTest::newRow("exponential v0=0.1") << int(SlipLaw::Exponential) << 0.1;
        QTest::newRow("exponential v0=1e-5") << int(SlipLaw::Exponential) << 1e-5;
    }
    void slipLawContinuesLinearlyBelowZero() {
        QFETCH(int, law);
        QFETCH(double, v0);
        Parameters p;
        p.law = SlipLaw(law);
        p.b = 1.5;
        p.v0 = v0;
        const double F0 = slipForcePositive(p, 0.0);
        const double eps = 1e-6 * v0;  // one-sided difference: F'(0+) to ~1e-6 relative
        const double slope = (slipForcePositive(p, eps) - F0) / eps;
        const double expectedSlope =
            p.law == SlipLaw::Exponential ? p.b - (p.Fs - p.Fk) / p.v0 : p.b;
        EXPECT_NEAR_MSG("F'(0+) (N s/m)", slope, expectedSlope, 1e-5 * std::abs(expectedSlope));
        for (double v : {-1e-3, -0.5, -10.0, -1e3}) {
            const double F = slipForcePositive(p, v);
            EXPECT_TRUE_MSG(std::isfinite(F), "F(" + std::to_string(v) + ") is finite");
            EXPECT_NEAR_MSG("F(" + std::to_string(v) + ") on the tangent at 0 (N)", F,
                            F0 + expectedSlope * v, 1e-12 * (std::abs(F0) + std::abs(expectedSlope * v)));
        }
        // The odd extension is unchanged: slipForce(-v) = -F(v) for v > 0.
        EXPECT_NEAR_MSG("F_slip(-0.2) (N)", slipForce(p, -0.2), -slipForcePositive(p, 0.2), 0);
    }

    void routhHurwitz_data() {
        QTest::addColumn<double>("Kd");
        QTest::addColumn<double>("Ki");
        QTest::addColumn<int>("expected");
        QTest::newRow("Table 2: Kd Kp = m Ki (marginal)") << 10.0 << 100.0 << int(Stability::Marginal);
        QTest::newRow("Kd Kp > m Ki") << 20.0 << 100.0 << int(Stability::Stable);
        QTest::newRow("Kd Kp < m Ki") << 5.0 << 100.0 << int(Stability::Unstable);
    }
    void routhHurwitz() {
        QFETCH(double, Kd);
        QFETCH(double, Ki);
        QFETCH(int, expected);
        Parameters p;
        p.Kd = Kd;
        p.Ki = Ki;
        const LinearAnalysis a = analyseLinear(p);
        QCOMPARE(int(a.stability), expected);
        QCOMPARE(a.eigenvalues.size(), std::size_t(3));
        const double maxRe = std::max({a.eigenvalues[0].real(), a.eigenvalues[1].real(),
                                       a.eigenvalues[2].real()});
        if (expected == int(Stability::Stable)) QVERIFY(maxRe < 0);
        if (expected == int(Stability::Unstable)) QVERIFY(maxRe > 0);
        if (expected == int(Stability::Marginal)) EXPECT_NEAR_MSG("max Re(lambda)", maxRe, 0.0, 1e-9);
        // Table 2: s^3 + 10 s^2 + 10 s + 100 = (s + 10)(s^2 + 10).
        if (Kd == 10.0) EXPECT_NEAR_MSG("real eigenvalue", a.eigenvalues[0].real(), -10.0, 1e-9);
    }

    void validationNamesTheParameter_data() {
        QTest::addColumn<QString>("parameter");
        QTest::addColumn<double>("value");
        QTest::newRow("m = 0") << "m" << 0.0;
        QTest::newRow("Fs < 0") << "Fs" << -1.0;
        QTest::newRow("Fk > Fs") << "Fk" << 5.0;
        QTest::newRow("v0 = 0") << "v0" << 0.0;
        QTest::newRow("alpha = 0") << "alpha" << 0.0;
        QTest::newRow("Kp < 0") << "Kp" << -1.0;
        QTest::newRow("b NaN") << "b" << std::nan("");
    }
    void validationNamesTheParameter() {
        QFETCH(QString, parameter);
        QFETCH(double, value);
        Parameters p;
        p.law = SlipLaw::Exponential;
        const std::string name = parameter.toStdString();
        if (name == "m") p.m = value;
        if (name == "Fs") p.Fs = value;
        if (name == "Fk") p.Fk = value;
        if (name == "v0") p.v0 = value;
        if (name == "alpha") p.alpha = value;
        if (name == "Kp") p.Kp = value;
        if (name == "b") p.b = value;
        const auto e = validate(p);
        QVERIFY2(e.has_value(), "rejected");
        QCOMPARE(QString::fromStdString(e->parameter), parameter);
        QVERIFY2(e->message.find(name) == 0, e->message.c_str());
        QVERIFY2(validate(Parameters{}) == std::nullopt, "Table 2 is valid");
    }

    void optionValidation() {
        Parameters p;
        SimulationOptions o;
        o.step = 0;
        QCOMPARE(QString::fromStdString(validate(p, o)->parameter), QString("step"));
        o = {};
        o.tEnd = -1;
        QCOMPARE(QString::fromStdString(validate(p, o)->parameter), QString("t-end"));
        o = {};
        o.integrator = Integrator::Exact;
        p.law = SlipLaw::Exponential;
        QCOMPARE(QString::fromStdString(validate(p, o)->parameter), QString("integrator"));
    }
};

QTEST_GUILESS_MAIN(TestGeometry)
#include "tst_geometry.moc"
