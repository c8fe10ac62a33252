// The friction law as a curve to draw (Fig. 3) with its verdicts: the slip force F_slip(v) of
// eq. (7) sampled over [0, V], the set-U test of eq. (11) with v*, and dissipativity (eq. 6).
#pragma once

#include "core/friction.h"
#include "core/parameters.h"

#include <vector>

namespace stickslip {

struct FrictionCurve {
    // The velocity range shown, V (m/s): max(0.5 m/s, 1.15 × the largest |v| of the motion,
    // 5 v_0 for the exponential law, 1.3 v* when v* is finite and below 4 V), at most 1000 m/s.
    double velocityRange = 0.5;
    // F_slip on the positive side (the law is odd in v): v[i] = V i / n, force[i] = F_slip(v[i]),
    // with force[0] the limit v -> 0+.
    std::vector<double> v, force;
    double forceMax = 0.0;     // max(F_s, max |force|), N
    SetUVerdict setU;          // eq. (11)
    bool dissipative = false;  // eq. (6), checked up to max(V, 10 m/s)
    // Whether v* is finite, positive and within the range (so it can be marked).
    bool vStarShown() const;
};

// `largestSpeed`: the largest |v| of the trajectories shown (m/s; 0 when none).
FrictionCurve frictionCurve(const Parameters& p, double largestSpeed, int samples = 600);

}  // namespace stickslip
