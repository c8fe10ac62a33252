#include "core/friction.h"

#include <limits>

namespace stickslip {

SetUVerdict setUVerdict(const Parameters& p) {
    // Eq. (11) asks for F_slip(v) < F_s on a whole interval (0, v*). Approach 0+ on a geometric
    // grid: every one of the smallest velocities must be strictly below F_s (a law that starts at
    // or above F_s, like Coulomb, fails at once).
    const double scale = p.law == SlipLaw::Exponential ? p.v0 : 1.0;
    for (int k = 40; k >= 20; --k) {
        const double v = scale * std::ldexp(1.0, -k);
        if (!(slipForcePositive(p, v) < p.Fs)) return {};
    }
    // v*: scan upwards for the first return to F_s (a rising viscous term brings it back).
    SetUVerdict verdict{true, std::numeric_limits<double>::infinity()};
    double lo = scale * std::ldexp(1.0, -20);
    for (double v = lo; v < 1e6 * scale; v *= 1.05) {
        if (slipForcePositive(p, v) >= p.Fs) {
            double a = lo, b = v;  // F(a) < F_s <= F(b): bisect
            for (int i = 0; i < 100 && b - a > 1e-15 * b; ++i) {
                const double mid = 0.5 * (a + b);
                (slipForcePositive(p, mid) < p.Fs ? a : b) = mid;
            }
            verdict.vStar = b;
            break;
        }
        lo = v;
    }
    return verdict;
}

bool isDissipative(const Parameters& p, double vMax) {
    for (int i = -1000; i <= 1000; ++i) {
        const double v = vMax * i / 1000.0;
        if (v * slipForce(p, v) < 0) return false;
    }
    return true;
}

}  // namespace stickslip
