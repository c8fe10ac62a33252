// Event-located simulation of the switched system: the ideal stick-slip formulation (modes stick,
// slip+, slip-) and the Karnopp band with its crossings located inside the step (modes slip+,
// slip- outside the band; stuck, driven+ and driven- inside it).
//
// Every mode switch happens where a guard g(z) = w·z + w0, linear in the state, crosses zero in
// the mode's direction: v = 0 (ideal slip ends), |v| = alpha (band entry and exit), u = ±F_s
// (break-free, and re-sticking inside the band). Between switches the mode's ODE is smooth, so
// the propagators (Dormand–Prince 5(4) with dense output, or the exact matrix exponential for the
// piecewise-linear laws) never step across a discontinuity. Roots are located by safeguarded Newton
// iteration on the propagator's continuous solution to ~1e-14 s. The ideal stick mode has a
// closed form: x and v constant, y linear, break-free at the paper's t_sf.
#pragma once

#include "core/simulation.h"

namespace stickslip::detail {

Trajectory simulateHybrid(const Parameters& p, const State& z0, const SimulationOptions& o,
                          Integrator integrator, const CancelToken& cancel,
                          const EventObserver& observer, const SampleSink& sink);

}  // namespace stickslip::detail
