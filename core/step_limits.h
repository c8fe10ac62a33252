// What a fixed step can and cannot do for given parameters: the stability limit of classical RK4
// on the linear part of eq. (2), and whether the step resolves the Karnopp band |v| <= alpha.
#pragma once

#include "core/parameters.h"

#include <string>
#include <vector>

namespace stickslip {

// The largest h with |R(h λ)| <= 1 for every eigenvalue λ of the closed loop with viscous damping
// (eq. 2 with K_d + b) that does not grow (Re λ <= 0, λ != 0); R(z) = 1 + z + z²/2 + z³/6 + z⁴/24
// is RK4's stability function. +inf when no eigenvalue limits the step.
double rk4StableStep(const Parameters& p);

// The largest velocity change of one RK4 step at the band's edge, (F_s + F_slip(alpha)) h / m,
// against the band's width 2 alpha. Above kBandJumpRatio the step jumps over the band and the
// events carry spurious reversals (alpha = 1e-4 m/s at h = 1e-3 s shows the first).
constexpr double kBandJumpRatio = 10.0;
double bandJumpRatio(const Parameters& p, double step);
// The step that resolves the band (ratio 1): 2 alpha m / (F_s + F_slip(alpha)).
double bandResolvingStep(const Parameters& p);

// Cautions for a run that validate() accepts (empty when none): today, an RK4 step on the Karnopp
// band that is too large to resolve it. One line each, naming the step, the band and the remedy.
std::vector<std::string> stepWarnings(const Parameters& p, const SimulationOptions& o);

}  // namespace stickslip
