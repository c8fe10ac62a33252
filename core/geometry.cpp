#include "core/geometry.h"

#include <cmath>

namespace stickslip {

Interval equilibriumSetPD(const Parameters& p) {
    if (p.Kp <= 0) return {};
    return {-p.Fs / p.Kp, p.Fs / p.Kp};  // eq. (8)
}

Interval equilibriumSetPID(const Parameters& p) {
    const double Ki = p.integralGain();
    if (Ki <= 0) return {};
    return {-p.Fs / Ki, p.Fs / Ki};  // eq. (9)
}

double bandCoordinate(const Parameters& p, double y, double x) {
    return y + (p.Kp / p.integralGain()) * x;  // eq. (10)
}

bool inStickingBand(const Parameters& p, double y, double x) {
    // |u| <= F_s at v = 0, written without dividing by K_i (also right under PD).
    return std::abs(p.integralGain() * y + p.Kp * x) <= p.Fs;
}

Region classify(const Parameters& p, const State& z) {
    const double y = z[0], x = z[1], v = z[2];
    if (v > 0) return Region::P;
    if (v < 0) return Region::N;
    const double s = p.integralGain() * y + p.Kp * x;  // = -u at v = 0
    if (s <= -p.Fs) return Region::P;                  // P1: below the band, pushed to v > 0
    if (s >= p.Fs) return Region::N;                   // N1
    if (x > 0) return Region::S1;
    if (x < 0) return Region::S2;
    return Region::EquilibriumPID;
}

double breakFreeTime(const Parameters& p, const State& z0) {
    const double Ki = p.integralGain();
    const double x = z0[1];
    if (Ki <= 0 || x == 0) return std::numeric_limits<double>::infinity();
    const Interval e = equilibriumSetPID(p);
    const double s = bandCoordinate(p, z0[0], x);
    return ((x > 0 ? e.hi : e.lo) - s) / x;  // the paper's t_sf - t_po
}

}  // namespace stickslip
