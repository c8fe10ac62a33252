// Friction: the slipping laws (eq. 7 with the three forms of Fig. 3), the sticking force (eq. 4),
// the set U of eq. (11) and dissipativity (eq. 6).
#pragma once

#include "core/parameters.h"

#include <algorithm>
#include <cmath>

namespace stickslip {

// F_d^(+)(v) for v >= 0: the slip law on the positive side, continued to v = 0 (its limit v -> 0+).
//   Coulomb:     F_s + b v
//   Stiction:    F_k + b v
//   Exponential: F_k + (F_s - F_k) exp(-v / v_0) + b v
inline double slipForcePositive(const Parameters& p, double v) {
    switch (p.law) {
    case SlipLaw::Coulomb: return p.Fs + p.b * v;
    case SlipLaw::Stiction: return p.Fk + p.b * v;
    case SlipLaw::Exponential: return p.Fk + (p.Fs - p.Fk) * std::exp(-v / p.v0) + p.b * v;
    }
    return 0.0;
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
