// The paper-faithful integrator: classical RK4 with a fixed step on the Karnopp band (eqs. 2-7).
#pragma once

#include "core/simulation.h"

namespace stickslip::detail {

// Preconditions: validated; p.formulation == KarnoppBand. One sample per step (t_k = k h, the last
// step shortened to land on t_end). Events at step boundaries:
//   stick     — the first step with |v| <= alpha and |u| <= F_s,
//   breakfree — the first step after a stick that leaves it,
//   reversal  — v changes sign without a stick since the previous sign change.
//
// The exponential law's exp(-|v|/v_0) at a stage is the previous stage's times a short series of
// the increment: F_d then differs from slipForcePositive() by a few 1e-15 relative.
Trajectory simulateKarnoppRK4(const Parameters& p, const State& z0, const SimulationOptions& o,
                              const CancelToken& cancel, const EventObserver& observer,
                              const SampleSink& sink);

}  // namespace stickslip::detail
