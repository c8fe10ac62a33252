// Every tolerance of the core tests in one place, with fuzzy comparisons whose failure messages say
// what was expected.
#pragma once

#include <QTest>

#include <cmath>
#include <cstdio>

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
// The batched RK4 map (core/rk4_batch.h) against the scalar engine's (m).
constexpr double rk4Batch = 1e-9;
// A fixed point of the RK4 map against the change of sign of map(x) - x it was refined to (the
// refinement stops at a bracket of 1e-10 m; the scalar engine agrees with the lanes to 1e-9 m only
// in x_{i+1}, so the sign is looked for a little further out).
constexpr double rk4FixedPointBracket = 1e-9;

// RK4 on the Karnopp band: events are decided at step boundaries. A run at a fine step resolves
// the crossing; the coarse run's stick comes at most rk4StickLateSteps steps after it (a stage
// that straddles the band edge feels the band's force early), give or take rk4EventDrift (s), at
// the same x to rk4StickX (m); a reversal lies within the step that ends at its event.
constexpr int rk4StickLateSteps = 2;
constexpr double rk4EventDrift = 2e-4;
constexpr double rk4StickX = 2e-3;
// The exponential law in the RK4 loop (a series of the stage increments) against slipForce(),
// relative.
constexpr double rk4SlipLaw = 1e-13;
// The event-located Karnopp engine against RK4 at h = 1e-5 s (tst_engine). RK4 sees events at
// step ends (1e-5 s) and holds the velocity it had at that step while stuck, up to |v'| h = 6e-5
// m/s off the edge, so its mass creeps at a slightly different speed: over a 0.5 s stick x differs
// by ~3e-5 m and u by ~1e-3 N. A reversal inside the band, driven by |u| - F_s of ~0.5 N, turns
// that 6e-5 m/s into ~1.2e-4 s; a break-free follows u, whose rate K_i |x| is small near the
// origin (3 N/s at x = 0.03 m), so its time moves by ~1e-3 N / 3 N/s.
constexpr double engineEventTime = 3e-4;      // s, stick entries and reversals
constexpr double engineBreakFreeTime = 1e-3;  // s
constexpr double engineStickPosition = 1e-4;  // m
// A decision (stick or pass, slip or edge) within this relative distance of its threshold may
// legitimately go either way between two integrators.
constexpr double engineDecisionMargin = 1e-3;

}  // namespace tolerance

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
