// Friction: the slipping laws (eq. 7 with the three forms of Fig. 3), the sticking force (eq. 4),
// the set U of eq. (11) and dissipativity (eq. 6).
#pragma once

#include "core/parameters.h"

#include <algorithm>
#include <cmath>

namespace stickslip {

// The slip laws F_d^(+)(v) of eq. (7), one function object per law (model-notes table), each
// with `positive(v)`: the law's v >= 0 branch,
//   Coulomb:     F_s + b v
//   Stiction:    F_k + b v
//   Exponential: F_k + (F_s - F_k) exp(-v / v_0) + b v
// continued to v = 0 by its limit v -> 0+. The negative side is -positive(-v) (the laws are odd).
//
// For v < 0, positive(v) is the C1-linear continuation of the branch, F(0) + F'(0+) v. An
// integrator stage that overshoots v = 0 (the adaptive engine's, within a slip mode) then sees a
// finite force with the right slope instead of the exponential's exp(+|v|/v_0), which overflows
// for small v_0. The Coulomb and stiction branches are linear already, so their continuation is
// the same formula. The values at v >= 0 are the law itself.
//
// Integrators take a law as a template parameter so that their inner loop is compiled once per
// law with the law inlined; withSlipLaw() picks the function object for p.law.
struct CoulombLaw {
    double Fs, b;  // N, N·s/m
    explicit CoulombLaw(const Parameters& p) : Fs(p.Fs), b(p.b) {}
    double positive(double v) const { return Fs + b * v; }
};

struct StictionLaw {
    double Fk, b;  // N, N·s/m
    explicit StictionLaw(const Parameters& p) : Fk(p.Fk), b(p.b) {}
    double positive(double v) const { return Fk + b * v; }
};

struct ExponentialLaw {
    double Fk, dF, invV0, b;  // N, N (F_s - F_k), s/m (1/v_0), N·s/m
    explicit ExponentialLaw(const Parameters& p)
        : Fk(p.Fk), dF(p.Fs - p.Fk), invV0(1.0 / p.v0), b(p.b) {}
    // The branch for v >= 0 with e = exp(-v / v_0) already known (integrators that reuse it).
    double positiveWithExp(double v, double e) const { return (Fk + b * v) + dF * e; }
    double positive(double v) const {
        if (v < 0) return (Fk + dF) + (b - dF * invV0) * v;  // F(0) + F'(0+) v
        return positiveWithExp(v, std::exp(-v * invV0));
    }
};

// Calls f with the function object of p.law and returns its result.
template <class F>
decltype(auto) withSlipLaw(const Parameters& p, F&& f) {
    switch (p.law) {
    case SlipLaw::Coulomb: return f(CoulombLaw(p));
    case SlipLaw::Stiction: return f(StictionLaw(p));
    case SlipLaw::Exponential: break;
    }
    return f(ExponentialLaw(p));
}

// F_d^(+)(v) of the law p.law: the v >= 0 branch, continued C1-linearly for v < 0 (see above).
inline double slipForcePositive(const Parameters& p, double v) {
    return withSlipLaw(p, [v](const auto& law) { return law.positive(v); });
}

// F_slip(v), eq. (7) with eps = 0: odd in v, the side chosen by the sign of v; 0 at v = 0.
inline double slipForce(const Parameters& p, double v) {
    if (v > 0) return slipForcePositive(p, v);
    if (v < 0) return -slipForcePositive(p, -v);
    return 0.0;
}

// F_stick(F_r), eq. (4): the reaction force saturated at the static level, clamp(F_r, -F_s, F_s).
inline double stickForce(double Fr, double Fs) { return std::clamp(Fr, -Fs, Fs); }

// F_d of the Karnopp band, eq. (3): F_slip(v) outside |v| <= alpha, F_stick(u) inside.
inline double karnoppFriction(const Parameters& p, double v, double u) {
    return std::abs(v) > p.alpha ? slipForce(p, v) : stickForce(u, p.Fs);
}

// Eq. (11): F_slip in U when there is v* > 0 with F_slip(v) < F_s on (0, v*). Decided numerically
// on a geometric grid approaching 0+.
struct SetUVerdict {
    bool inU = false;
    // Where F_slip first climbs back to F_s (the largest v* of eq. 11), in m/s; +inf when it never
    // does within the scanned range; 0 when not in U.
    double vStar = 0.0;
};
SetUVerdict setUVerdict(const Parameters& p);

// Eq. (6): v·F_slip(v) >= 0, checked on a grid of velocities up to vMax (m/s).
bool isDissipative(const Parameters& p, double vMax = 10.0);

}  // namespace stickslip
