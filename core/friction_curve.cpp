#include "core/friction_curve.h"

#include <algorithm>
#include <cmath>

namespace stickslip {

bool FrictionCurve::vStarShown() const {
    return setU.inU && std::isfinite(setU.vStar) && setU.vStar > 0.0 && setU.vStar <= velocityRange;
}

FrictionCurve frictionCurve(const Parameters& p, double largestSpeed, int samples) {
    FrictionCurve c;
    c.setU = setUVerdict(p);
    double V = std::max(0.5, 1.15 * (std::isfinite(largestSpeed) ? std::abs(largestSpeed) : 0.0));
    if (p.law == SlipLaw::Exponential) V = std::max(V, 5.0 * p.v0);
    if (c.setU.inU && std::isfinite(c.setU.vStar) && c.setU.vStar > 0.0 && c.setU.vStar < 4.0 * V)
        V = std::max(V, 1.3 * c.setU.vStar);
    V = std::min(V, 1e3);
    c.velocityRange = V;
    c.dissipative = isDissipative(p, std::max(V, 10.0));
    samples = std::max(samples, 2);
    c.v.reserve(std::size_t(samples) + 1);
    c.force.reserve(std::size_t(samples) + 1);
    c.forceMax = p.Fs;
    for (int i = 0; i <= samples; ++i) {
        const double v = V * double(i) / samples;
        const double f = slipForcePositive(p, v);  // eq. (7), v = 0: the limit v -> 0+
        c.v.push_back(v);
        c.force.push_back(f);
        if (std::isfinite(f)) c.forceMax = std::max(c.forceMax, std::abs(f));
    }
    return c;
}

}  // namespace stickslip
