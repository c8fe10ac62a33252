#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

bool isStuck(const Parameters& p, const State& z) {
    const double band = p.formulation == Formulation::KarnoppBand ? p.alpha : 0.0;
    return std::abs(z[2]) <= band && std::abs(p.controlForce(z)) <= p.Fs;
}

namespace {

// The smallest t > 0 with a t^2 + b t + c = 0 (c = u(0) - target), +inf when there is none.
double firstPositiveRoot(double a, double b, double c) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (a == 0.0) {
        if (b == 0.0) return inf;
        const double t = -c / b;
        return t > 0 ? t : inf;
    }
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return inf;
    // Without cancellation: q = -(b + sign(b) sqrt(disc)) / 2, roots q/a and c/q.
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double best = inf;
    for (const double t : {q / a, q != 0.0 ? c / q : inf})
        if (t > 0 && t < best) best = t;
    return best;
}

}  // namespace

double stickEndTime(const Parameters& p, const State& z) {
    const double Ki = p.integralGain();
    const double x = z[1], v = z[2];
    const double u0 = p.controlForce(z);
    // u(t) - (+-F_s) = a t^2 + b t + (u0 -+ F_s)
    const double a = -0.5 * Ki * v, b = -(Ki * x + p.Kp * v);
    return std::min(firstPositiveRoot(a, b, u0 - p.Fs), firstPositiveRoot(a, b, u0 + p.Fs));
}

State stuckStateAt(const State& z, double t) {
    const double x = z[1], v = z[2];
    return State(z[0] + x * t + 0.5 * v * t * t, x + v * t, v);
}

}  // namespace stickslip
