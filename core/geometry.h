// The paper's geometry of the phase space: equilibrium sets (eqs. 8, 9), the sticking band S with
// its halves S1, S2 (eq. 10), the regions P and N, and the closed-form break-free time t_sf.
#pragma once

#include "core/parameters.h"

#include <limits>

namespace stickslip {

struct Interval {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool contains(double s) const { return lo <= s && s <= hi; }
};

// E_PD = {v = 0, x_L <= x <= x_H}, x_H = -x_L = F_s / K_p (eq. 8). Unbounded when K_p = 0.
Interval equilibriumSetPD(const Parameters& p);
// E_PID = {x = 0, v = 0, y_L <= y <= y_H}, y_H = -y_L = F_s / K_i (eq. 9). Unbounded when K_i = 0.
Interval equilibriumSetPID(const Parameters& p);

// The sticking band in the v = 0 plane (eq. 10): y_L <= y + (K_p/K_i) x <= y_H, i.e. |u| <= F_s.
// bandCoordinate(y, x) = y + (K_p/K_i) x; the band is bandCoordinate in equilibriumSetPID.
double bandCoordinate(const Parameters& p, double y, double x);
bool inStickingBand(const Parameters& p, double y, double x);

enum class Region {
    S1,              // sticking band, v = 0, x > 0
    S2,              // sticking band, v = 0, x < 0
    EquilibriumPID,  // E_PID: x = 0, v = 0 inside the band
    P,               // P1 (v = 0 at or below the band's lower border) or P2 (v > 0)
    N,               // N1 (v = 0 at or above the upper border) or N2 (v < 0)
};
Region classify(const Parameters& p, const State& z);

// Time spent stuck from z0 in S (v = 0) until the integral term breaks the mass free (the paper's
// t_sf - t_po): (y_H - (y + K_p/K_i x))/x for x > 0, (y_L - (y + K_p/K_i x))/x for x < 0;
// +inf on E_PID (x = 0) or under PD control.
double breakFreeTime(const Parameters& p, const State& z0);

// Stuck in either formulation: |u| <= F_s and v = 0 (ideal) or |v| <= alpha (Karnopp band, eq. 3:
// the band holds the velocity, F_d = u, so the mass creeps at that v).
bool isStuck(const Parameters& p, const State& z);

// The stuck motion has a closed form: v constant, x(t) = x + v t, y(t) = y + x t + v t^2 / 2, so
// u(t) = u(0) - (K_i x + K_p v) t - (K_i v / 2) t^2 (eqs. 2, 5). stickEndTime is the first t > 0
// with |u(t)| = F_s: the ideal model's t_sf (breakFreeTime) for v = 0, and the end of the band's
// creep otherwise. +inf when u never reaches +-F_s: stuck for good (E_PD with v = 0, E_PID).
double stickEndTime(const Parameters& p, const State& stuck);
// The stuck state t seconds on (the closed form above).
State stuckStateAt(const State& stuck, double t);

}  // namespace stickslip
