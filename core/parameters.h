// Parameters of the 1-DOF stick-slip servo of the paper (eqs. 1-7), with Table 2 as defaults.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>

namespace stickslip {

// Phase-space state z = (y, x, v): y = ∫x dt (m·s), x position (m), v velocity (m/s). Eq. (2).
using State = Eigen::Vector3d;

// The three classes of slipping-friction law (paper Fig. 3, model-notes table), each + b·v.
enum class SlipLaw { Coulomb, Stiction, Exponential };
// PD: K_i is ignored (the y coordinate is not part of the dynamics). PID: eq. (1).
enum class Control { PD, PID };
// KarnoppBand: eqs. (3)-(7) with the band |v| <= alpha. Ideal: the alpha -> 0 limit with
// explicit stick, slip+ and slip- modes.
enum class Formulation { KarnoppBand, Ideal };
// Automatic picks RK4 for the Karnopp band, Exact for the ideal Coulomb/stiction laws and
// DormandPrince for the ideal exponential law.
enum class Integrator { Automatic, RK4, DormandPrince, Exact };

struct Parameters {
    // Plant (Table 2).
    double m = 1.0;       // kg, mass of the block
    double Fs = 4.0;      // N, static friction level F_s
    double Fk = 2.0;      // N, kinetic friction level F_k (stiction and exponential laws)
    double b = 0.0;       // N·s/m, viscous damping coefficient
    double v0 = 0.1;      // m/s, velocity constant of the exponential law
    double alpha = 1e-3;  // m/s, Karnopp's artificial-zero band half-width
    // Controller (Table 2).
    double Kp = 10.0;     // N/m
    double Ki = 100.0;    // N/(m·s)
    double Kd = 10.0;     // N·s/m
    Control control = Control::PID;
    SlipLaw law = SlipLaw::Stiction;
    Formulation formulation = Formulation::KarnoppBand;

    // K_i as it acts in the dynamics: 0 under PD control.
    double integralGain() const { return control == Control::PID ? Ki : 0.0; }
    // Control force u = -K_i y - K_p x - K_d v (eqs. 1 and 5: F_r = u).
    double controlForce(const State& z) const {
        return -integralGain() * z[0] - Kp * z[1] - Kd * z[2];
    }
};

// Every field compared (exactly: a change detector must see any change). The project is C++17, so
// these are written out; a structured binding over all fields inside each makes the build fail
// when a field is added and the comparison is not extended (sizeof would not: a new bool can
// hide in padding).
bool operator==(const Parameters& a, const Parameters& b);
inline bool operator!=(const Parameters& a, const Parameters& b) { return !(a == b); }

struct SimulationOptions {
    Integrator integrator = Integrator::Automatic;
    double step = 1e-3;        // s: RK4 step; output sample spacing of DormandPrince and Exact
    double tEnd = 20.0;        // s
    double relTol = 1e-10;     // DormandPrince local error tolerances
    double absTol = 1e-12;
    double divergenceBound = 1e6;   // |y|, |x| or |v| beyond this stops with Diverged
    long maxEvents = 200000;        // more events than this stops with EventLimit (chattering)
    bool recordSamples = true;      // false: events only (used by the iteration map)
};

bool operator==(const SimulationOptions& a, const SimulationOptions& b);
inline bool operator!=(const SimulationOptions& a, const SimulationOptions& b) { return !(a == b); }

struct ValidationError {
    std::string parameter;  // e.g. "Fk"
    std::string message;    // one line, names parameter, value and the allowed range
};

// Checks the parameters alone; nullopt when they are acceptable.
std::optional<ValidationError> validate(const Parameters& p);
// Checks options and their combination with the parameters (e.g. Exact needs a
// piecewise-linear law); nullopt when acceptable.
std::optional<ValidationError> validate(const Parameters& p, const SimulationOptions& o);

// The integrator that Automatic resolves to for these parameters (others are returned as is).
Integrator resolveIntegrator(const Parameters& p, Integrator requested);

// Names used on the command line, in files and in the GUI ("coulomb", "pid", "karnopp", "rk4").
std::string_view name(SlipLaw);
std::string_view name(Control);
std::string_view name(Formulation);
std::string_view name(Integrator);
// Readable titles ("Stiction + viscous", "Karnopp band", "Dormand–Prince 5(4)").
std::string_view title(SlipLaw);
std::string_view title(Formulation);
std::string_view title(Integrator);
std::optional<SlipLaw> parseSlipLaw(std::string_view);
std::optional<Control> parseControl(std::string_view);
std::optional<Formulation> parseFormulation(std::string_view);
std::optional<Integrator> parseIntegrator(std::string_view);

}  // namespace stickslip
