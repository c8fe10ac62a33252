// Linear analysis of the frictionless loop: the matrix of eq. (2), its eigenvalues and the
// Routh–Hurwitz condition.
#pragma once

#include "core/parameters.h"

#include <complex>
#include <string>
#include <vector>

namespace stickslip {

enum class Stability { Stable, Marginal, Unstable };

struct LinearAnalysis {
    // Characteristic polynomial m s^3 + K_d s^2 + K_p s + K_i (PID) or m s^2 + K_d s + K_p (PD),
    // with K_d replaced by K_d + b when viscous damping is included.
    std::vector<std::complex<double>> eigenvalues;  // sorted by real part, then imaginary
    Stability stability = Stability::Stable;
    // Routh–Hurwitz margin: K_d K_p - m K_i under PID (> 0 is stable), min(K_p, K_d) under PD.
    double routhHurwitzMargin = 0.0;
    std::string verdict;  // one readable line, e.g. "stable: K_d K_p = 200 > m K_i = 100"
};

// The 3x3 matrix of eq. (2) (for PD the y row and column still appear, with K_i = 0).
// includeViscous adds b to K_d (the linear part of the friction law).
Eigen::Matrix3d closedLoopMatrix(const Parameters& p, bool includeViscous = false);
LinearAnalysis analyseLinear(const Parameters& p, bool includeViscous = false);
std::string_view name(Stability);

}  // namespace stickslip
