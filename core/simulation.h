// simulate(): integrates eqs. (2)-(7) from an initial state, in either formulation.
//
// Numerical contract
// - Karnopp band + RK4: classical fourth-order Runge–Kutta with the fixed step `step` on the
//   discontinuous right-hand side of eqs. (2), (3); one sample per step. Events are detected at step
//   boundaries (a stick entry is the first step with |v| <= alpha and |u| <= F_s).
// - DormandPrince: adaptive Dormand–Prince 5(4) (relTol, absTol on each component) with the
//   4th-order dense output; the mode switches (ideal: v = 0, |u| = F_s; Karnopp band: |v| = alpha,
//   |u| = F_s) are located inside the step on the dense output to ~1e-13 s and the integration
//   restarts there, so nothing is smeared across a discontinuity. Samples every `step` seconds and at
//   every event.
// - Exact (Coulomb and stiction laws): every mode is z' = A z + c with constant A, c; states are
//   advanced by the matrix exponential of the augmented 4x4 system, and the switching times (linear
//   functions of z crossing zero) are bracketed on a fine grid and refined by Newton/bisection on the
//   closed form. Agrees with DormandPrince at tight tolerances to 1e-9.
// - Every run ends with a StopReason; divergence and chattering are bounded by the options.
#pragma once

#include "core/cancel.h"
#include "core/parameters.h"
#include "core/trajectory.h"

#include <functional>

namespace stickslip {

// Called on every event as it happens; return false to stop the run (StopReason::Observer).
using EventObserver = std::function<bool(const Event&)>;

// Receives each sample as it is computed (t in s, state, F_d and u in N, mode).
using SampleSink = std::function<void(double t, const State& z, double friction, double u, Mode mode)>;

// Preconditions: validate(p, options) holds (throws std::invalid_argument otherwise).
// With a sink (and options.recordSamples), samples stream to it instead of being stored in the
// Trajectory: a long run then needs no memory for its samples (the command line's CSV output).
Trajectory simulate(const Parameters& p, const State& z0, const SimulationOptions& options,
                    const CancelToken& cancel = {}, const EventObserver& observer = {},
                    const SampleSink& sink = {});

// Right-hand side of eq. (2) with the Karnopp friction of eq. (3), and F_d at z.
State karnoppDerivative(const Parameters& p, const State& z);

}  // namespace stickslip
