// The paper-faithful integrator: classical RK4 with a fixed step on the Karnopp band (eqs. 2-7).
#pragma once

#include "core/simulation.h"

namespace stickslip::detail {

// Preconditions: validated; p.formulation == KarnoppBand. One sample per step (t_k = k h, the last
// step shortened to land on t_end). Modes and events are decided at step boundaries, so an event
// time is the first sample after the crossing (the crossing lies within the step before it).
//
// Mode at a sample: slip+ / slip- for |v| > alpha by the sign of v; inside the band stick when
// |u| <= F_s, otherwise slip in the direction of u (the band state driven out by |u| > F_s).
//
// Events. The run keeps dir, the direction of the current motion phase: +1 or -1 while moving,
// 0 while stuck. Initially dir = 0 if the first sample is stuck, otherwise the direction of its
// slip mode (sign v outside the band, sign u for a band state driven by |u| > F_s).
//   stick     — a sample in mode stick after one that is not; dir = 0.
//   breakfree — a sample not in mode stick after one that is; dir = the direction of the new slip
//               mode (sign u: the direction the mass breaks free towards).
//   reversal  — v changes sign (against its sign at the last sample with v != 0) and the new
//               sample is not stuck: emitted iff
//               dir == -sign(new v) (the mass was moving the other way and never stuck, as after a
//               break-free in the direction it was creeping); then dir = sign(new v).
// A break-free and a reversal in the same step are decided in that order.
//
// The exponential law's exp(-|v|/v_0) at a stage is the previous stage's times a short series of
// the increment: F_d then differs from slipForcePositive() by a few 1e-15 relative.
Trajectory simulateKarnoppRK4(const Parameters& p, const State& z0, const SimulationOptions& o,
                              const CancelToken& cancel, const EventObserver& observer,
                              const SampleSink& sink);

}  // namespace stickslip::detail
