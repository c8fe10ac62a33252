// Event-located simulation of the switched system: the ideal stick-slip formulation (modes stick,
// slip+, slip-) and the Karnopp band with its crossings located inside the step (modes slip+,
// slip- outside the band; stuck, driven+ and driven- inside it; and the sliding motion on the
// band's edge |v| = alpha, where F_s < |u| < F_slip(alpha) holds the velocity with F_d = u).
//
// Every mode switch happens where a guard g(z) = w·z + w0, linear in the state, crosses zero in
// the mode's direction: v = 0 (ideal slip ends; inside the band it records a reversal),
// |v| = alpha (band entry and exit), u = ±F_s (break-free, and re-sticking inside the band or on
// its edge), u = ±F_slip(alpha) (the edge's sliding motion ends). Between switches the mode's ODE
// is smooth, so the propagators (Dormand–Prince 5(4) with dense output, or the exact matrix
// exponential for the piecewise-linear laws) never step across a discontinuity. Roots are located
// by safeguarded Newton iteration on the propagator's continuous solution to ~1e-14 s. A guard is
// tested at each step's end and, where its rate turns from approaching to receding inside the
// step, at the extremum (a tangency or a double crossing within one step). A guard that starts at
// zero fires at once when the flow leaves through it, at first order or (found after one step) at
// higher order. Break-free on the band's edge the mass is moving towards goes straight to slipping.
// The ideal stick mode has a closed form: x and v constant, y linear, break-free at the paper's
// t_sf. Runs end with a stop reason; a NaN or infinity, and a step that cannot meet the tolerance,
// have reasons of their own.
#pragma once

#include "core/simulation.h"

namespace stickslip::detail {

Trajectory simulateHybrid(const Parameters& p, const State& z0, const SimulationOptions& o,
                          Integrator integrator, const CancelToken& cancel,
                          const EventObserver& observer, const SampleSink& sink);

}  // namespace stickslip::detail
