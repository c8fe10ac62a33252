// The result of one simulation: samples, events and the reason it stopped.
#pragma once

#include "core/parameters.h"

#include <cstdint>
#include <string>
#include <vector>

namespace stickslip {

// Mode of motion at a sample. In the Karnopp band, Stick means |v| <= alpha and |u| <= F_s; a
// state inside the band driven out by |u| > F_s counts as slip in the direction of u.
enum class Mode : std::uint8_t { Stick, SlipPositive, SlipNegative };

enum class EventKind : std::uint8_t {
    Stick,      // the mass starts sticking (ideal: v reaches 0 with |u| <= F_s;
                // Karnopp band: first state with |v| <= alpha and |u| <= F_s)
    BreakFree,  // the integral term breaks a stuck mass free (|u| reaches F_s)
    Reversal,   // v changes sign without sticking
};

struct Event {
    double t = 0.0;
    EventKind kind = EventKind::Stick;
    State z = State::Zero();
};

enum class StopReason {
    EndTime,     // reached t_end
    Settled,     // stuck for good in an equilibrium set (E_PD or E_PID); held to t_end
    Diverged,    // a state component beyond SimulationOptions::divergenceBound
    EventLimit,  // more than SimulationOptions::maxEvents events (chattering)
    Cancelled,   // the cancel token was set
    Observer,    // the event observer asked to stop (iteration map)
    NonFinite,   // a NaN or infinity appeared in the state or the right-hand side
    StepUnderflow,  // the adaptive step fell below 1e-14 t (or too many rejected tries)
};

// True for the reasons that mean the run did not finish as the physics would (divergence,
// chattering, a numerical failure); false for end time, settled, cancelled and observer.
bool isFailure(StopReason);

// Structure of arrays, one entry per sample (one per RK4 step, or per output sample of the
// event-located integrators, plus every event). u is the control force, friction is F_d.
struct Trajectory {
    std::vector<double> t, y, x, v, friction, u;
    std::vector<Mode> mode;
    std::vector<Event> events;
    StopReason stopReason = StopReason::EndTime;
    Integrator integrator = Integrator::RK4;  // the integrator actually used
    long steps = 0;                           // integrator steps taken
    double tStop = 0.0;                       // s, the time at which the run ended
    // Numerical cautions carried with the result (e.g. an RK4 step too large to resolve the
    // Karnopp band); the command line prints them on standard error, the window beside the stop.
    std::vector<std::string> warnings;

    std::size_t size() const { return t.size(); }
    State state(std::size_t i) const { return State(y[i], x[i], v[i]); }
    void reserve(std::size_t n);
    void append(double ti, const State& z, double f, double ui, Mode m) {
        t.push_back(ti); y.push_back(z[0]); x.push_back(z[1]); v.push_back(z[2]);
        friction.push_back(f); u.push_back(ui); mode.push_back(m);
    }
};

std::string_view name(Mode);       // "stick", "slip+", "slip-"
std::string_view name(EventKind);  // "stick", "breakfree", "reversal"
std::string_view name(StopReason); // "end time", "settled", "diverged", "event limit", ...
// A sentence for the user, e.g. "diverged: |x| exceeded 1e+06 at t = 3.2 s".
std::string describeStop(const Trajectory&);

}  // namespace stickslip
