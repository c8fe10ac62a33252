#include "core/simulation.h"

#include "core/friction.h"
#include "core/hybrid.h"
#include "core/rk4_karnopp.h"
#include "core/step_limits.h"

#include <stdexcept>

namespace stickslip {

State karnoppDerivative(const Parameters& p, const State& z) {
    const double u = p.controlForce(z);
    return State(z[1], z[2], (u - karnoppFriction(p, z[2], u)) / p.m);  // eqs. (2), (3)
}

Trajectory simulate(const Parameters& p, const State& z0, const SimulationOptions& options,
                    const CancelToken& cancel, const EventObserver& observer,
                    const SampleSink& sink) {
    if (auto error = validate(p, options)) throw std::invalid_argument(error->message);
    if (!z0.allFinite()) throw std::invalid_argument("the initial state is not finite");
    const Integrator integrator = resolveIntegrator(p, options.integrator);
    Trajectory tr = integrator == Integrator::RK4  // validate() admits it for the Karnopp band only
                        ? detail::simulateKarnoppRK4(p, z0, options, cancel, observer, sink)
                        : detail::simulateHybrid(p, z0, options, integrator, cancel, observer, sink);
    if (tr.tStop == 0.0 && !tr.t.empty()) tr.tStop = tr.t.back();
    tr.warnings = stepWarnings(p, options);
    return tr;
}

}  // namespace stickslip
