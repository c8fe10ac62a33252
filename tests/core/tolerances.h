// Every tolerance of the core tests in one place, with fuzzy comparisons whose failure messages say
// what was expected.
#pragma once

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tolerance {

// Table 5 (exponential law): fit coefficients and the fit's fixed point against the paper.
constexpr double table5A0 = 0.005;
constexpr double table5A1 = 0.01;
constexpr double table5A2 = 0.02;
// Table 4 (stiction): the fit's fixed point within the paper's eps plus this (the paper does not
// state the range it fitted over).
constexpr double table4Extra = 0.003;
// Table 3 (Coulomb): the slope a1, and an upper bound on the (numerical-noise) fixed point.
constexpr double table3A1 = 0.01;
constexpr double table3FixedPointBound = 0.01;  // m
// Exact propagator against Dormand–Prince at tight tolerances.
constexpr double exactVsDopri = 1e-9;
// Closed forms (stick phase, Coulomb half-cycles) reproduced by the event-located integrators.
constexpr double closedForm = 1e-9;
// The ideal Coulomb map is linear through the origin: its intercept is rounding noise.
constexpr double idealCoulombIntercept = 1e-9;

// Analyses (core/cycle.h, core/sweep.h, core/atlas.h).
// The cycle report against a long run's stick entries: on the event-located engines the two
// agree to the convergence tolerance; on the fixed-step engine to its stick-entry noise.
constexpr double cycleSmoothAmplitude = 1e-6;   // m
constexpr double cycleSmoothTime = 1e-6;        // s (period, dwell, slip)
constexpr double cycleRk4Amplitude = 2e-3;      // m
constexpr double cycleRk4Time = 5e-3;           // s (a few steps)
// The multiplier against the iteration map's own slope at its fixed point.
constexpr double cycleMultiplier = 1e-3;
// Continuation against the brute-force map at the same value.
constexpr double sweepSmooth = 1e-6;            // m (ideal formulation, exact propagator)
constexpr double sweepRk4 = 3e-3;               // m (the fixed-step map's noise)
// The orbit diagram's iterates after transients against the stable branch.
constexpr double orbitSmooth = 1e-4;            // m
constexpr double orbitRk4 = 5e-3;               // m

}  // namespace tolerance

// STICKSLIP_TEST_SCALE in (0, 1] (default 1) shrinks large and randomised tests.
inline double testScale() {
    const char* text = std::getenv("STICKSLIP_TEST_SCALE");
    if (!text) return 1.0;
    const double s = std::atof(text);
    return s > 0 && s <= 1 ? s : 1.0;
}
inline int scaled(int n, int least = 1) { return std::max(least, static_cast<int>(n * testScale() + 0.5)); }

// Fails with "<what>: got G, expected E ± T" when |got - expected| > tol.
#define EXPECT_NEAR_MSG(what, got, expected, tol)                                              \
    do {                                                                                       \
        const double got_ = (got), expected_ = (expected), tol_ = (tol);                       \
        if (!(std::abs(got_ - expected_) <= tol_)) {                                           \
            char message_[512];                                                                \
            std::snprintf(message_, sizeof message_, "%s: got %.10g, expected %.10g ± %.3g",   \
                          std::string(what).c_str(), got_, expected_, tol_);                   \
            QFAIL(message_);                                                                   \
        }                                                                                      \
    } while (false)

#define EXPECT_TRUE_MSG(cond, what)                                                            \
    do {                                                                                       \
        if (!(cond)) QFAIL(std::string(what).c_str());                                         \
    } while (false)
