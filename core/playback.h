// The state of a recorded trajectory at a playback time t, for the animated views: the marker on
// the orbits, the mechanism (the paper's Fig. 1) and the live signals of the loop (Fig. 2).
// Reading a Trajectory only: nothing here integrates.
#pragma once

#include "core/parameters.h"
#include "core/trajectory.h"

#include <cstddef>
#include <optional>

namespace stickslip {

// The trajectory at time t, interpolated linearly between the two samples around t (t clamped
// to [t.front(), t.back()]). The mode is the earlier sample's (a stick lasts until the sample
// that leaves it), `index` that sample's index.
struct PlaybackSample {
    double t = 0.0;
    State z = State::Zero();  // (y, x, v)
    double u = 0.0;           // N, control force (eq. 1)
    double friction = 0.0;    // N, F_d (eq. 3)
    Mode mode = Mode::Stick;
    std::size_t index = 0;
};
// nullopt for an empty trajectory.
std::optional<PlaybackSample> sampleAt(const Trajectory& trajectory, double t);

// The signals of the PID loop (eq. 1, x_d = 0) at a sample, as the block diagram names them.
struct LoopSignals {
    double error = 0.0;        // m, e = x_d - x = -x
    double integral = 0.0;     // m·s, ∫ e dt = -y (eq. 2: y = -∫ e dt)
    double errorRate = 0.0;    // m/s, de/dt = -v
    double proportional = 0.0; // N, K_p e
    double integralTerm = 0.0; // N, K_i ∫ e dt (0 under PD control)
    double derivative = 0.0;   // N, K_d de/dt
    double u = 0.0;            // N, the control force: the sum of the three terms
    double friction = 0.0;     // N, F_d
    double net = 0.0;          // N, u - F_d = m v' (eq. 2)
    double v = 0.0;            // m/s
    double x = 0.0;            // m
};
LoopSignals loopSignals(const Parameters& parameters, const PlaybackSample& sample);

// The current stick of the iteration map at time t: the last stick entry with x > 0 (in S1) at
// or before t, and the x of the next one (the map's image x_{i+1}) when the run has it.
struct CurrentStick {
    double t = 0.0;   // s, when the mass stuck
    double x = 0.0;   // m, x_i
    std::optional<double> next;  // m, x_{i+1}
};
std::optional<CurrentStick> currentStick(const Trajectory& trajectory, double t);

}  // namespace stickslip
